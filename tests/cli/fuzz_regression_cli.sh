#!/usr/bin/env bash
# usage: fuzz_regression_cli.sh HEXCUT DATA_DIR FUZZ_DIR
#
# Every input the fuzz targets ever found (FUZZ_DIR/regression/<target>/*) through the command
# line, written back as its target read it (replay below). Each must end within 5 s in exit 2
# or 3 with one stderr line and no output (most findings are bad files), or in exit 0 with
# nothing on stderr and the output written (a finding that was a good file, such as undefined
# behaviour on valid data).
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
  if { [ $rc -eq 2 ] || [ $rc -eq 3 ]; } && [ "$lines" -eq 1 ] && [ ! -e "$tmp/out.vtk" ]; then ok "$name: rc $rc, $(head -c 100 "$tmp/err")"
  elif [ $rc -eq 0 ] && [ "$lines" -eq 0 ] && [ -e "$tmp/out.vtk" ]; then ok "$name: rc 0, a valid cut"
  else bad "$name" "rc $rc (124: over 5 s), $lines stderr lines$([ -e "$tmp/out.vtk" ] && echo ', output written')"; fi
  rm -f "$tmp/out.vtk"
  n=$((n + 1))
}
# replay TARGET: each finding written back as the target read it (fuzz_mesh's and fuzz_tool's
# first byte picked the format: mesh odd MSH, else bit 1 INP, else 'X' VTU, else VTK; tool STL,
# OFF, OBJ, PLY; fuzz_inp's part after a "**>>" line is part.inp beside the deck; fuzz_vtu's and
# fuzz_exodus's input is the file), and run as the mesh (with a good tool) or the tool (with a
# good mesh)
replay() {
  local target=$1 f sel ext x d
  for f in "$fuzz"/regression/$target/*; do
    [ -f "$f" ] || continue
    d="$tmp/$target.$(basename "$f")"
    mkdir -p "$d"
    sel=$(od -An -tu1 -N1 "$f" | tr -d ' ')
    case $target in
      tool) ext=(stl off obj ply); x="$d/in.${ext[$((sel & 3))]}"; tail -c +2 "$f" > "$x" ;;
      mesh)
        if (( sel & 1 )); then ext=msh; elif (( sel & 2 )); then ext=inp; elif [ "$sel" -eq 88 ]; then ext=vtu; else ext=vtk; fi
        x="$d/in.$ext"; tail -c +2 "$f" > "$x" ;;
      vtu) x="$d/in.vtu"; cp "$f" "$x" ;;
      exodus) x="$d/in.exo"; cp "$f" "$x" ;;
      inp)
        x="$d/in.inp"
        /usr/bin/python3 -c '
import sys
deck, sep, part = open(sys.argv[1], "rb").read().partition(b"\n**>>\n")
open(sys.argv[2], "wb").write(deck)
if sep: open(sys.argv[3], "wb").write(part)' "$f" "$x" "$d/part.inp" ;;
    esac
    if [ "$target" = tool ]; then run "tool $(basename "$f")" "$data/plate.vtk" "$x"
    else run "$target $(basename "$f")" "$x" "$data/cylinder.stl"; fi
  done
}
for t in tool mesh vtu inp exodus; do replay $t; done
echo "$n inputs"
exit $fail
