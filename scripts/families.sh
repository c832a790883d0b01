#!/usr/bin/env bash
# usage: scripts/families.sh SEED COUNT [OUT_DIR]
# Generates COUNT random cases of the evaluator's families with SEED (../shared/eval/gen_family.py,
# into build/families/s<SEED>, kept between runs, never in the repo), cuts each with
# build/examples/hexcut, judges them with ../shared/eval/run_cases.sh and prints a pass table
# per family (scripts/family_table.py). Exit 0 iff every case passed.
set -euo pipefail
cd "$(dirname "$0")/.."
SEED=${1:?usage: scripts/families.sh SEED COUNT [OUT_DIR]}
COUNT=${2:?usage: scripts/families.sh SEED COUNT [OUT_DIR]}
EVAL=../shared/eval
[ -d "$EVAL" ] || { echo "families.sh: $EVAL not found" >&2; exit 2; }
source scripts/common.sh
sh "$EVAL/setup.sh" >/dev/null
CASES=${HEXCUT_BUILD_DIR}/families/s$SEED
OUT=${3:-${HEXCUT_BUILD_DIR}/families/s$SEED.out}
mkdir -p "$(dirname "$CASES")"
if [ ! -f "$CASES/.count_$COUNT" ]; then
  rm -rf "$CASES"
  /usr/bin/python3 "$EVAL/gen_family.py" "$CASES" --seed "$SEED" --count "$COUNT" > "$CASES.gen.log"
  touch "$CASES/.count_$COUNT"
fi
case $HEXCUT_BUILD_DIR in /*) bin=$HEXCUT_BUILD_DIR ;; *) bin=$PWD/$HEXCUT_BUILD_DIR ;; esac
rm -rf "$OUT"
rc=0
HEXCUT=${HEXCUT:-$bin/examples/hexcut} "$EVAL/run_cases.sh" "$CASES" "$OUT" | tee "$OUT.log" || rc=$?
/usr/bin/python3 scripts/family_table.py "$OUT.log" "$OUT"
exit $rc
