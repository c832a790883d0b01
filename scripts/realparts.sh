#!/usr/bin/env bash
# usage: scripts/realparts.sh [CORPUS_DIR] [OUT_DIR]
#
# Runs $HEXCUT (default build/examples/hexcut) on every real-parts case in CORPUS_DIR (default
# /work/realparts/corpus, made by benchmarks/realparts/make_corpus.py; any folder of case dirs
# holding case.json works), one case at a time, each with a time limit (HEXCUT_TIMEOUT, default
# 60 s), judges it (benchmarks/realparts/verdict.py: the evaluator's evaluate.py where the case
# has an OCC truth, benchmarks/realparts/judge.py against the tool surface otherwise) and prints
# the table and "N passed, M failed". OUT_DIR (default /work/realparts/out) gets per case the
# output NAME.vtk, the report NAME.json, NAME.stderr, NAME.progress (the stages hexcut reached, with
# times: it runs on a pseudo-terminal) and NAME.result.json; table.txt and table.md.
# Exit 0 iff every case passed (REALPARTS_ALLOW_FAIL=1: exit 0 whenever the run completed).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
CORPUS=${1:-/work/realparts/corpus}
OUT=${2:-/work/realparts/out}
HEXCUT=${HEXCUT:-$root/build/examples/hexcut}
TMO=${HEXCUT_TIMEOUT:-60}
PY=${PY:-/usr/bin/python3}
# REALPARTS_TTY=0: plain stderr, no stage progress (default: a pseudo-terminal via script(1) if present)
TTY=${REALPARTS_TTY:-1}
command -v script > /dev/null || TTY=0
[ -x "$HEXCUT" ] || { echo "realparts: no hexcut binary at $HEXCUT (set HEXCUT)" >&2; exit 2; }
[ -d "$CORPUS" ] || { echo "realparts: no corpus at $CORPUS (benchmarks/realparts/README.md says how to make it)" >&2; exit 2; }
mkdir -p "$OUT"
n=0
for cj in $(find -L "$CORPUS" -mindepth 2 -maxdepth 2 -name case.json | sort); do
  C=$(dirname "$cj"); NAME=$(basename "$C")
  rm -f "$OUT/$NAME".{vtk,json,stderr,stdout,result.json,tty,progress}
  t0=$(date +%s.%N)
  run=(timeout --kill-after=5 "$TMO" "$HEXCUT" "$C/mesh.vtk" "$C/tool.stl" -o "$OUT/$NAME.vtk" --report "$OUT/$NAME.json")
  if [ "$TTY" = 1 ]; then
    # on a terminal hexcut prints each stage with its time: where a run that times out (and so
    # writes no report) spent its time. The stage lines go to NAME.progress, the rest to NAME.stderr.
    script -qfec "${run[*]} > $OUT/$NAME.stdout" /dev/null > "$OUT/$NAME.tty" 2>&1
    rc=$?
    tr -d '\r' < "$OUT/$NAME.tty" | grep -E '^hexcut: [0-9.]+ s: ' > "$OUT/$NAME.progress"
    tr -d '\r' < "$OUT/$NAME.tty" | grep -vE '^hexcut: [0-9.]+ s: ' > "$OUT/$NAME.stderr"
  else
    "${run[@]}" > "$OUT/$NAME.stdout" 2> "$OUT/$NAME.stderr"
    rc=$?
  fi
  t1=$(date +%s.%N)
  T=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  "$PY" "$root/benchmarks/realparts/verdict.py" case "$C" "$OUT" "$rc" "$T" || echo "realparts: judging $NAME failed"
  n=$((n + 1))
done
[ "$n" -gt 0 ] || { echo "realparts: no case.json under $CORPUS" >&2; exit 2; }
echo
"$PY" "$root/benchmarks/realparts/verdict.py" table "$OUT" --markdown > "$OUT/table.md"
"$PY" "$root/benchmarks/realparts/verdict.py" table "$OUT" | tee "$OUT/table.txt"
failed=$(awk '/ passed, [0-9]+ failed$/ { print $3 }' "$OUT/table.txt")
[ "${failed:-1}" = 0 ] || [ "${REALPARTS_ALLOW_FAIL:-0}" = 1 ]
