#!/usr/bin/env bash
# usage: fuzz_regression_cli.sh HEXCUT DATA_DIR FUZZ_DIR
#
# Every input the fuzz targets ever found (FUZZ_DIR/regression/<target>/*) through the command
# line: the first byte picked the format (mesh: even VTK, odd MSH; tool: STL, OFF, OBJ, PLY),
# the rest is the file. Each must give exit 2 and one stderr line within 5 s, and no output.
# Prints one line per input; exits 0 iff all are as listed.
set -uo pipefail
cut=${1:?usage: fuzz_regression_cli.sh HEXCUT DATA_DIR FUZZ_DIR}
data=${2:?usage}
fuzz=${3:?usage}
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" fuzzreg
n=0
run() {  # name mesh tool
  local name=$1 rc lines
  timeout 5 "$cut" "$2" "$3" -o "$tmp/out.vtk" -q > /dev/null 2> "$tmp/err"; rc=$?
  lines=$(grep -c . "$tmp/err")
  if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ ! -e "$tmp/out.vtk" ]; then ok "$name: rc 2, $(head -c 100 "$tmp/err")"
  else bad "$name" "rc $rc (124: over 5 s), $lines stderr lines$([ -e "$tmp/out.vtk" ] && echo ', output written')"; fi
  rm -f "$tmp/out.vtk"
  n=$((n + 1))
}
# replay TARGET: each finding written back with the extension its first byte picked, and run
# as the mesh (with a good tool) or the tool (with a good mesh)
replay() {
  local target=$1 f sel ext x
  for f in "$fuzz"/regression/$target/*; do
    [ -f "$f" ] || continue
    sel=$(od -An -tu1 -N1 "$f" | tr -d ' ')
    if [ "$target" = tool ]; then ext=(stl off obj ply); ext=${ext[$((sel & 3))]}; else ext=(vtk msh); ext=${ext[$((sel & 1))]}; fi
    x="$tmp/$(basename "$f").$ext"
    tail -c +2 "$f" > "$x"
    if [ "$target" = tool ]; then run "tool $(basename "$f")" "$data/plate.vtk" "$x"
    else run "mesh $(basename "$f")" "$x" "$data/cylinder.stl"; fi
  done
}
replay tool
replay mesh
echo "$n inputs"
exit $fail
