#!/usr/bin/env bash
# usage: vtu_cli.sh HEXCUT DATA_DIR
#
# VTK XML (.vtu) out and in: the demo plate cut by the demo cylinder into out.vtu holds the same
# mesh as out.vtk (points, hexes, the provenance arrays) plus the cut's sets as hexcut_nset: /
# hexcut_elset: / hexcut_sideset: arrays; cut_surface's side count equals the INP deck's
# *SURFACE. The .vtu reads back into hexcut (cut by a tool that misses it) and, when python3-meshio is
# there, into meshio. A compressed VTU is refused with exit 2 and one line, and no output file.
set -uo pipefail
cut=${1:?usage: vtu_cli.sh HEXCUT DATA_DIR}
data=$(cd "${2:?usage: vtu_cli.sh HEXCUT DATA_DIR}" && pwd)
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" vtu
cd "$tmp"
for f in vtu vtk inp; do
  err=$("$cut" "$data/plate.vtk" "$data/cylinder.stl" -o out.$f -q 2>&1); rc=$?
  [[ $rc -eq 0 && -s out.$f ]] && ok "cut writes out.$f" || { bad "cut writes out.$f" "rc $rc: $err"; exit 1; }
done
head -c 300 out.vtu | grep -q '<VTKFile type="UnstructuredGrid"' && ok "out.vtu is VTK XML" || bad "out.vtu is VTK XML" "$(head -c 200 out.vtu)"
grep -aq 'Name="hexcut_sideset:cut_surface"' out.vtu && ok "cut_surface side set array" || bad "cut_surface side set array" "missing"
grep -aq 'Name="hexcut_nset:cut_surface"' out.vtu && ok "cut_surface node set array" || bad "cut_surface node set array" "missing"
grep -aq 'Name="hexcut_elset:pillow_layer"' out.vtu && ok "pillow_layer element set array" || bad "pillow_layer element set array" "missing"
grep -aq 'Name="hexcut_sj"' out.vtu && ok "provenance arrays" || bad "provenance arrays" "no hexcut_sj"
# the .vtu reads back: a tool that misses leaves the mesh as it was
cat > far.stl <<'STL'
solid far
facet normal 0 0 -1
outer loop
vertex 5 5 5
vertex 5 6 5
vertex 6 5 5
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 5 5 5
vertex 6 5 5
vertex 5 5 6
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 5 5 5
vertex 5 5 6
vertex 5 6 5
endloop
endfacet
facet normal 1 1 1
outer loop
vertex 6 5 5
vertex 5 6 5
vertex 5 5 6
endloop
endfacet
endsolid far
STL
err=$("$cut" out.vtu far.stl -o again.vtu -q 2>&1); rc=$?
[[ $rc -eq 0 && -s again.vtu ]] && ok "out.vtu reads back (a missing tool: rc 0)" || bad "out.vtu reads back" "rc $rc: $err"
if /usr/bin/python3 -c "import meshio" 2>/dev/null; then
  /usr/bin/python3 - <<'PY' && ok "meshio reads out.vtu: same mesh as out.vtk, cut_surface as many sides as the deck's" || bad "meshio reads out.vtu" "see above"
import meshio, re, sys
u = meshio.read("out.vtu")
k = meshio.read("out.vtk")
nu, nk = len(u.points), len(k.points)
hu, hk = len(u.cells_dict["hexahedron"]), len(k.cells_dict["hexahedron"])
d = abs(u.points - k.points).max()
mask = u.cell_data_dict["hexcut_sideset:cut_surface"]["hexahedron"]
sides = int(sum(bin(int(m)).count("1") for m in mask))
deck = open("out.inp").read()
block = re.search(r"\*SURFACE, NAME=cut_surface, TYPE=ELEMENT\n(.*?)(?=\n\*|\Z)", deck, re.S).group(1)
inp_sides = len([l for l in block.splitlines() if l.strip()])
a = meshio.read("again.vtu")
same = len(a.points) == nu and abs(a.points - u.points).max() == 0 and len(a.cells_dict["hexahedron"]) == hu
print("meshio: vtu", nu, "points", hu, "hexes; vtk", nk, hk, "; max |dx|", d, "; cut_surface sides vtu", sides, "inp", inp_sides)
sys.exit(0 if (same and nu == nk and hu == hk and d == 0 and sides == inp_sides and sides > 0) else 1)
PY
else
  echo "skip meshio (python3-meshio not installed)"
fi
# compressed VTU: exit 2, one line, no output
sed 's/byte_order=/compressor="vtkZLibDataCompressor" byte_order=/' out.vtu > z.vtu
err=$("$cut" z.vtu "$data/cylinder.stl" -o z_out.vtk 2>&1); rc=$?
[[ $rc -eq 2 && $(printf '%s\n' "$err" | wc -l) -eq 1 && ! -e z_out.vtk && $err == *"compressed VTU"* ]] \
  && ok "a compressed VTU: exit 2, one line" || bad "a compressed VTU: exit 2, one line" "rc $rc: $err"
exit $fail
