#!/usr/bin/env bash
# usage: nages_cases.sh [HEXCUT [CASES_DIR]]
# For every CASES_DIR/*/ with mesh.vtk, tool.stl and truth/features.json: runs
#   HEXCUT CASE/mesh.vtk CASE/tool.stl --nages OUT.vtk
#   python3 scripts/check_nages.py CASE OUT.vtk
# prints one line per case and exits 0 iff every case passes (77 = no case found: skipped).
# Defaults: HEXCUT = build/examples/hexcut, CASES_DIR = ../shared/cases (repository-relative).
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
hexcut=${1:-$root/build/examples/hexcut}
cases=${2:-$root/../shared/cases}
py=${PYTHON:-python3}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hexcut_nages.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

n=0 failed=0
for c in "$cases"/*/; do
  c=${c%/}
  [ -f "$c/mesh.vtk" ] && [ -f "$c/tool.stl" ] && [ -f "$c/truth/features.json" ] || continue
  name=$(basename "$c")
  n=$((n + 1))
  out=$tmp/$name.nages.vtk
  t0=$(date +%s.%N)
  "$hexcut" "$c/mesh.vtk" "$c/tool.stl" --nages "$out" >"$tmp/$name.out" 2>&1
  rc=$?
  t=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  if [ $rc -ne 0 ]; then
    printf '%-16s FAIL  hexcut exit %d (%ss): %s\n' "$name" $rc "$t" "$(tail -n 1 "$tmp/$name.out")"
    failed=$((failed + 1)); continue
  fi
  if "$py" "$root/scripts/check_nages.py" "$c" "$out" >"$tmp/$name.check" 2>&1; then
    verdict=PASS
  else
    verdict=FAIL; failed=$((failed + 1))
  fi
  # the four worst distances on one line
  worst=$(grep -v '^PASS\|^FAIL' "$tmp/$name.check" | awk '{ printf "%s %s  ", $1, $2 }')
  printf '%-16s %s  %ss  %s\n' "$name" "$verdict" "$t" "$worst"
  [ $verdict = PASS ] || sed 's/^/    /' "$tmp/$name.check"
done
if [ $n -eq 0 ]; then
  echo "nages_cases: no case under $cases, skipped"
  exit 77
fi
echo "$((n - failed)) of $n cases: NAGES within tolerance"
[ $failed -eq 0 ]
