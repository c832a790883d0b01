#!/usr/bin/env bash
# usage: realparts_ctest.sh HEXCUT EVAL_DIR WORK_DIR
#
# The real-parts classes in small synthetic cases that need no download (tests/cli/realparts_cases.py:
# an O-grid cylinder with valence 3/5 edges and a curved side, two blocks with a non-conforming
# interface, poor input hexes away from the cut, a comb with teeth smaller than a cell, a U tool that
# leaves the mesh and re-enters it, a C pocket several cells deep), each cut by HEXCUT with a 60 s
# limit and judged by scripts/realparts.sh (benchmarks/realparts/judge.py against the tool surface).
# It prints the table. It asserts the validity contract, not fidelity: no case exits 0 with an
# invalid mesh, none crashes, hangs or exits 1/2. REALPARTS_STRICT=1 also requires every case to
# pass (valid and faithful: surface and curves <= 0.1 h), or to exit 3 within 30 s naming the
# feature. Exit 77 (skipped) when Debian's python lacks numpy/vtk or EVAL_DIR has no hexlib.py.
set -uo pipefail
cut=${1:?usage: realparts_ctest.sh HEXCUT EVAL_DIR WORK_DIR}
eval_dir=${2:?}
work=${3:?}
root=$(cd "$(dirname "$0")/../.." && pwd)
/usr/bin/python3 -c "import numpy, vtk" 2>/dev/null || { echo "realparts: numpy/vtk missing for /usr/bin/python3"; exit 77; }
[ -f "$eval_dir/hexlib.py" ] || { echo "realparts: no evaluator at $eval_dir"; exit 77; }
rm -rf "$work"
mkdir -p "$work"
/usr/bin/python3 "$root/tests/cli/realparts_cases.py" "$work/cases" || { echo "realparts: case generator failed"; exit 1; }
HEXCUT_EVAL_DIR=$eval_dir HEXCUT=$cut HEXCUT_TIMEOUT=${HEXCUT_TIMEOUT:-60} REALPARTS_ALLOW_FAIL=1 \
  bash "$root/scripts/realparts.sh" "$work/cases" "$work/out" || { echo "realparts: the run did not complete"; exit 1; }
bad=$(/usr/bin/python3 - "$work/out" <<'PY'
import json, os, sys
d = sys.argv[1]
strict = os.environ.get("REALPARTS_STRICT") == "1"
ok = {"PASS", "PASS-EXIT3"} if strict else {"PASS", "PASS-EXIT3", "EXIT3", "UNFAITHFUL"}
bad = []
for f in sorted(os.listdir(d)):
    if f.endswith(".result.json"):
        r = json.load(open(os.path.join(d, f)))
        if r["verdict"] not in ok:
            bad.append("%s: %s (%s)" % (r["name"], r["verdict"], "; ".join(r["why"])))
print("\n".join(bad))
PY
)
n=$(ls "$work/out"/*.result.json 2>/dev/null | wc -l)
if [ "$n" != 6 ]; then echo "realparts: $n of 6 cases judged"; exit 1; fi
if [ -n "$bad" ]; then
  echo "realparts: contract broken${REALPARTS_STRICT:+ (strict)}:"
  echo "$bad"
  exit 1
fi
echo "realparts: validity contract held on all 6 cases${REALPARTS_STRICT:+ (strict: every case passed)}"
exit 0
