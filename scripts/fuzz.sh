#!/usr/bin/env bash
# usage: scripts/fuzz.sh [SECONDS [TARGET...]]   (default 60 s for each of: mesh tool vtu inp exodus)
#
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs each for
# SECONDS from a copy of its seed corpus (tests/fuzz/corpus/<target>). Crashing, leaking or
# hanging inputs land in build-fuzz/artifacts/<target>/; copy each into
# tests/fuzz/regression/<target>/ once fixed, so the ctest keeps it. Exits 1 on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
targets=${*:-mesh tool vtu inp exodus}
source scripts/common.sh
HEXCUT_APT_PACKAGES="$HEXCUT_APT_PACKAGES clang-14 libclang-rt-14-dev"  # libFuzzer, ASan, UBSan
hexcut_deps
cxx=$(command -v clang++-14 || command -v clang++ || true)
[ -n "$cxx" ] || { echo "fuzz.sh: clang++ not found"; exit 2; }
b=build-fuzz
mkdir -p $b
cmake -S . -B $b -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXCUT_BUILD_FUZZERS=ON \
  -DHEXCUT_BUILD_EXAMPLES=OFF -DHEXCUT_BUILD_BENCHMARKS=OFF > $b/configure.log 2>&1 || { cat $b/configure.log; exit 2; }
cmake --build $b --target $(printf 'hexcut_fuzz_%s ' $targets) -j"$(nproc)" > $b/build.log 2>&1 || { tail -30 $b/build.log; exit 2; }
found=0
rm -rf $b/artifacts
for t in $targets; do
  mkdir -p $b/corpus/$t $b/artifacts/$t
  cp -n tests/fuzz/corpus/$t/* $b/corpus/$t/ 2>/dev/null || true
  echo "== fuzz_$t: $secs s"
  # -timeout: an input slower than 5 s is a hang; -rss_limit_mb / -malloc_limit_mb: one that
  # asks for 2 GB is a bug
  if ! $b/tests/fuzz/hexcut_fuzz_$t $b/corpus/$t -max_total_time="$secs" -timeout=5 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix=$b/artifacts/$t/ > $b/fuzz_$t.log 2>&1; then
    found=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|stat::new_units_added" $b/fuzz_$t.log || true
  n=$(ls $b/artifacts/$t | wc -l)
  echo "   corpus $(ls $b/corpus/$t | wc -l) inputs, findings $n"
  [ "$n" -eq 0 ] || { found=1; ls $b/artifacts/$t; grep -m3 -E "ERROR|SUMMARY" $b/fuzz_$t.log || true; }
done
exit $found
