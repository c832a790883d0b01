#!/usr/bin/env bash
# usage: recut_cli.sh HEXCUT CASES_DIR
#
# Issue 27: cutting a cut's own output again with the same tool (a user who runs the same job
# twice, or cuts in two steps). For every case of CASES_DIR (../shared/cases): the first cut
# exits 0; the second, on its output, exits 0 with the report saying "unchanged": the tool's
# faces already lie on mesh faces, which the method excludes from the new faces. A hang guard
# of 60 s per run; the times are printed. Exit 77 (skipped) without CASES_DIR.
set -uo pipefail
cut=${1:?usage: recut_cli.sh HEXCUT CASES_DIR}
cases=${2:?usage: recut_cli.sh HEXCUT CASES_DIR}
[[ -d $cases ]] || { echo "recut_cli: no $cases: skipped"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0 n=0
for c in "$cases"/*/; do
  [[ -f $c/mesh.vtk && -f $c/tool.stl ]] || continue
  name=$(basename "$c")
  n=$((n + 1))
  timeout 60 "$cut" "$c/mesh.vtk" "$c/tool.stl" -o "$tmp/$name.1.vtk" -q 2> "$tmp/err1"; rc1=$?
  t0=$(date +%s.%N)
  timeout 60 "$cut" "$tmp/$name.1.vtk" "$c/tool.stl" -o "$tmp/$name.2.vtk" --report "$tmp/$name.2.json" -q 2> "$tmp/err2"; rc2=$?
  t1=$(date +%s.%N)
  secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  unchanged=$(grep -c '"unchanged": true' "$tmp/$name.2.json" 2> /dev/null)
  if [[ $rc1 -eq 0 && $rc2 -eq 0 && ${unchanged:-0} -ge 1 ]]; then
    printf 'ok      %-16s re-cut exit 0, unchanged, %s s\n' "$name" "$secs"
  else
    printf 'FAIL    %-16s first exit %s, re-cut exit %s (124: over 60 s), unchanged %s: %s\n' "$name" "$rc1" "$rc2" "${unchanged:-0}" \
      "$(head -c 160 "$tmp/err1" "$tmp/err2" | tr '\n' ' ')"
    fail=1
  fi
done
[[ $n -gt 0 ]] || { echo "recut_cli: no case in $cases: skipped"; exit 77; }
exit $fail
