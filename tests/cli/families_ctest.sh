#!/usr/bin/env bash
# usage: families_ctest.sh HEXCUT EVAL_DIR WORK_DIR [SEED]
#
# One case of each of the evaluator's 13 families (gen_family.py --seed SEED --count 13, default
# seed 1001), generated once into WORK_DIR, cut by HEXCUT and judged by run_cases.sh. The test
# asserts the validity-first contract, not the pass rate: every case either passes, or exits 3
# with one line; none exits 0 with an invalid mesh (inverted, inside the tool, open boundary),
# crashes or times out. It prints the per-family table (scripts/family_table.py) and the count.
# Exit 77 (skipped) when the evaluator's Python packages are missing.
set -uo pipefail
cut=${1:?usage: families_ctest.sh HEXCUT EVAL_DIR WORK_DIR [SEED]}
eval_dir=${2:?}
work=${3:?}
seed=${4:-1001}
root=$(cd "$(dirname "$0")/../.." && pwd)
/usr/bin/python3 -c "import gmsh, vtk, numpy, scipy" 2>/dev/null || { echo "families: evaluator packages missing (run $eval_dir/setup.sh)"; exit 77; }
mkdir -p "$work"
cases=$work/s$seed
if [ ! -f "$cases/.complete" ]; then
  rm -rf "$cases"
  /usr/bin/python3 "$eval_dir/gen_family.py" "$cases" --seed "$seed" --count 13 > "$work/s$seed.gen.log" 2>&1 ||
    { echo "families: gen_family.py failed"; tail -5 "$work/s$seed.gen.log"; exit 1; }
  touch "$cases/.complete"
fi
out=$work/s$seed.out
rm -rf "$out"
HEXCUT_TIMEOUT=${HEXCUT_TIMEOUT:-300} HEXCUT="$cut" "$eval_dir/run_cases.sh" "$cases" "$out" > "$out.log" 2>&1
cat "$out.log"
/usr/bin/python3 "$root/scripts/family_table.py" "$out.log" "$out" | tee "$out.table"
# columns: family | cases | passed | exit 3 | failed valid | failed INVALID | other
bad=$(awk -F'|' '/\*\*all\*\*/ {gsub(/ /, "", $7); gsub(/ /, "", $8); print $7 + $8}' "$out.table")
crashed=$(grep -E "^FAIL" "$out.log" | grep -cE "timeout|crashed|exit code (1|2|[4-9]|[1-9][0-9]+):")
if [ "${bad:-1}" != 0 ] || [ "$crashed" != 0 ]; then
  echo "families: $bad case(s) ended with an invalid mesh and exit 0, or otherwise unjudged; $crashed crash(es)/timeout(s)"
  exit 1
fi
echo "families: validity contract held on every case"
exit 0
