# Sourced by scripts/test.sh, scripts/demo.sh and scripts/bench.sh (bash, set -euo pipefail).
# hexcut_deps: apt-installs only the missing build dependencies.
# hexcut_configure [cmake args...]: configures build/ (Release) once, re-runs cheaply after.

HEXCUT_APT_PACKAGES="libopenmesh-dev libeigen3-dev libcgal-dev doctest-dev libgmp-dev libmpfr-dev
  libboost-dev libtbb-dev libbenchmark-dev cmake g++ ccache python3-meshio calculix-ccx
  libexodusii-dev python3-netcdf4 xvfb xauth"
HEXCUT_BUILD_DIR=${HEXCUT_BUILD_DIR:-build}

hexcut_deps() {
  local missing=() p
  for p in $HEXCUT_APT_PACKAGES; do
    # installed, not merely known: a removed package keeps a dpkg entry (and "dpkg -s" succeeds)
    # while its configuration files remain
    [[ $(dpkg-query -W -f='${Status}' "$p" 2>/dev/null) == "install ok installed" ]] || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "hexcut: installing ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" != "0" ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

hexcut_configure() {
  cmake -S . -B "$HEXCUT_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@"
}

hexcut_build() {
  cmake --build "$HEXCUT_BUILD_DIR" -j"$(nproc)" "$@"
}
