#!/usr/bin/env bash
# usage: render_cli.sh HEXCUT DATA_DIR RENDER_PY
#
# scripts/render.py (the README's pictures) renders a cut: the demo plate cut by the demo
# cylinder, written as .vtk and as .vtu, each becomes a PNG of the requested size; a missing
# mesh is refused with exit 2 and no image. Skipped without python3-vtk9 or a display/xvfb-run.
set -uo pipefail
cut=${1:?usage: render_cli.sh HEXCUT DATA_DIR RENDER_PY}
data=$(cd "${2:?usage}" && pwd)
render=$(cd "$(dirname "${3:?usage}")" && pwd)/$(basename "$3")
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" render
cd "$tmp"
if ! /usr/bin/python3 -c "import vtk" 2>/dev/null; then echo "skip render (no python3-vtk9)"; exit 0; fi
if [[ -z ${DISPLAY:-} ]] && ! command -v xvfb-run >/dev/null; then echo "skip render (no display, no xvfb-run)"; exit 0; fi
for f in vtk vtu; do
  "$cut" "$data/plate.vtk" "$data/cylinder.stl" -o out.$f -q || { bad "cut writes out.$f" "rc $?"; continue; }
  err=$(/usr/bin/python3 "$render" out.$f out_$f.png --size 320 240 2>&1); rc=$?
  size=$(/usr/bin/python3 -c "
import struct; b = open('out_$f.png', 'rb').read(24)
print(*struct.unpack('>II', b[16:24]) if b[:8] == b'\x89PNG\r\n\x1a\n' else ('not', 'png'))" 2>/dev/null)
  [[ $rc -eq 0 && "$size" == "320 240" ]] && ok "render.py draws out.$f as a 320 x 240 PNG" || bad "render.py draws out.$f" "rc $rc, size '$size': $err"
done
err=$(/usr/bin/python3 "$render" missing.vtk none.png 2>&1); rc=$?
[[ $rc -eq 2 && ! -e none.png && "$err" == *"no such file"* ]] && ok "a missing mesh: exit 2, no image" || bad "a missing mesh" "rc $rc: $err"
exit $fail
