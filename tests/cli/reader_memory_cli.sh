#!/usr/bin/env bash
# usage: reader_memory_cli.sh HEXCUT_INFO DATA_DIR FUZZ_DIR [LIMIT_KB]
#
# Every reader on its fuzz corpus and regression inputs (FUZZ_DIR/{corpus,regression}/<target>),
# through hexcut-info, under `ulimit -v LIMIT_KB` (default 1.5 GiB of address space) and a 20 s
# timeout: each input must give exit 0 (a valid file) or exit 2 with one stderr line that names
# the file (never "std::bad_alloc" alone, never a signal or a hang). Files are written back as
# the targets read them: mesh and tool inputs lose their selector byte and get the extension it
# picked; an inp input's part after a "**>>" line becomes part.inp beside the deck; vtu and
# exodus inputs are the file. Tools are checked with DATA_DIR/plate.vtk as the mesh.
# Prints one line per failure and a count; exits 0 iff every input is as listed.
set -uo pipefail
info=${1:?usage: reader_memory_cli.sh HEXCUT_INFO DATA_DIR FUZZ_DIR [LIMIT_KB]}
data=${2:?usage}
fuzz=${3:?usage}
limit=${4:-1572864}
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" memory
n=0 n0=0 n2=0
# run NAME FILE_NAMED_IN_THE_MESSAGE ARGS...
run() {
  local name=$1 named=$2 rc lines; shift 2
  ( ulimit -v "$limit"; timeout 20 "$info" "$@" ) > /dev/null 2> "$tmp/err"; rc=$?
  lines=$(grep -c . "$tmp/err")
  n=$((n + 1))
  if [[ $rc -eq 0 ]]; then n0=$((n0 + 1)); return; fi
  if [[ $rc -eq 2 && $lines -eq 1 ]] && grep -qF "hexcut-info: $named" "$tmp/err"; then n2=$((n2 + 1)); return; fi
  bad "$name" "rc $rc (124: over 20 s), $lines stderr lines: $(head -c 160 "$tmp/err")"
}
for target in mesh tool vtu inp exodus; do
  for f in "$fuzz"/corpus/$target/* "$fuzz"/regression/$target/*; do
    [[ -f "$f" ]] || continue
    d=$tmp/$target.$(basename "$f")
    mkdir -p "$d"
    sel=$(od -An -tu1 -N1 "$f" | tr -d ' ')
    case $target in
      mesh)
        if (( sel & 1 )); then ext=msh; elif (( sel & 2 )); then ext=inp; elif [[ $sel -eq 88 ]]; then ext=vtu; else ext=vtk; fi
        x=$d/in.$ext; tail -c +2 "$f" > "$x"; run "mesh $(basename "$f")" "$x" "$x" ;;
      tool)
        exts=(stl off obj ply); x=$d/tool.${exts[$((sel & 3))]}; tail -c +2 "$f" > "$x"
        run "tool $(basename "$f")" "$x" "$data/plate.vtk" "$x" ;;
      vtu) x=$d/in.vtu; cp "$f" "$x"; run "vtu $(basename "$f")" "$x" "$x" ;;
      exodus) x=$d/in.exo; cp "$f" "$x"; run "exodus $(basename "$f")" "$x" "$x" ;;
      inp)
        x=$d/in.inp
        /usr/bin/python3 - "$f" "$x" "$d/part.inp" <<'PY'
import sys
b = open(sys.argv[1], "rb").read()
deck, sep, part = b.partition(b"\n**>>\n")
open(sys.argv[2], "wb").write(deck)
if sep: open(sys.argv[3], "wb").write(part)
PY
        # an error may name the included file instead: both are the input
        run "inp $(basename "$f")" "$d/" "$x" ;;
    esac
  done
done
echo "$n inputs: $n0 read (exit 0), $n2 refused in one line naming the file, $((n - n0 - n2)) otherwise"
[[ $n -gt 0 ]] || { echo "no inputs found under $fuzz"; exit 1; }
exit $fail
