#!/usr/bin/env bash
# usage: inp_cli.sh HEXCUT DATA_DIR
#
# An Abaqus / CalculiX deck in and out: the demo plate is cut by the demo cylinder into out.inp,
# which must hold the C3D8 elements, the cut's sets (NSET and SURFACE cut_surface, a
# cut_face_K surface, cut_curve_K node sets, ELSET pillow_layer) and read back into hexcut; a
# deck carrying its own sets (C3D8R, a left ELSET, a bottom SURFACE) keeps them through a second
# cut and its element type. meshio (Debian's python3-meshio), when there, reads the deck and
# finds the sets. A deck of tets is refused with exit 2 and one line, and no output file.
set -uo pipefail
cut=${1:?usage: inp_cli.sh HEXCUT DATA_DIR}
data=$(cd "${2:?usage: inp_cli.sh HEXCUT DATA_DIR}" && pwd)
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" inp
cd "$tmp"
err=$("$cut" "$data/plate.vtk" "$data/cylinder.stl" -o out.inp -q 2>&1); rc=$?
[[ $rc -eq 0 && -s out.inp ]] && ok "cut writes out.inp" || { bad "cut writes out.inp" "rc $rc: $err"; exit 1; }
for kw in "*ELEMENT, TYPE=C3D8, ELSET=EALL" "*NSET, NSET=cut_surface" "*SURFACE, NAME=cut_surface, TYPE=ELEMENT" \
          "*ELSET, ELSET=pillow_layer"; do
  grep -qxF "$kw" out.inp && ok "out.inp has '$kw'" || bad "out.inp has '$kw'" "missing"
done
grep -q '^\*SURFACE, NAME=cut_face_[0-9]*, TYPE=ELEMENT$' out.inp && ok "a cut_face_K surface" || bad "a cut_face_K surface" "missing"
grep -q '^\*NSET, NSET=cut_curve_[0-9]*$' out.inp && ok "cut_curve_K node sets" || bad "cut_curve_K node sets" "missing"
# the deck reads back (hexcut-info is hexcut's own reader)
info=$(dirname "$cut")/hexcut-info
if [[ -x $info ]]; then
  "$info" out.inp > info.txt 2>&1 && ok "hexcut-info reads out.inp" || bad "hexcut-info reads out.inp" "$(head -1 info.txt)"
fi
# a deck of our own with sets, cut again: the sets and the element type survive
python3 - <<'PY'
import re
t = open("out.inp").read()
t = t.replace("TYPE=C3D8, ELSET=EALL", "TYPE=C3D8R, ELSET=EALL")
nodes = {}
blk = t.split("*NODE\n")[1].split("*")[0]
for line in blk.strip().split("\n"):
    w = [x.strip() for x in line.split(",")]; nodes[int(w[0])] = [float(x) for x in w[1:]]
els = []
blk = t.split("ELSET=EALL\n")[1].split("*")[0]
for line in blk.strip().split("\n"):
    w = [int(x) for x in line.split(",")]; els.append(w)
left = [e[0] for e in els if sum(nodes[n][0] for n in e[1:]) / 8 < 0.5]
lo = min(p[2] for p in nodes.values())
bottom = [e[0] for e in els if max(abs(nodes[n][2] - lo) for n in e[1:5]) < 1e-9]
t = re.sub(r"\*(NSET|ELSET|SURFACE).*", "", t, flags=re.S)  # drop the cut's sets, add ours
t += "*ELSET, ELSET=left\n" + "\n".join(str(e) for e in left) + "\n"
t += "*SURFACE, NAME=bottom, TYPE=ELEMENT\n" + "".join("%d, S1\n" % e for e in bottom)
open("own.inp", "w").write(t)
open("counts.txt", "w").write("%d %d\n" % (len(left), len(bottom)))
PY
# a second hole, away from the first, so that some of both sets go and the rest stays
python3 - <<'PY'
import struct, math
n, r, cx, cy = 32, 0.12, 0.22, 0.78
v = [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n)) for i in range(n)]
tris = []
for i in range(n):
    a, b = v[i], v[(i + 1) % n]
    tris += [((a[0], a[1], -1), (b[0], b[1], -1), (b[0], b[1], 2)), ((a[0], a[1], -1), (b[0], b[1], 2), (a[0], a[1], 2)),
             ((cx, cy, -1), (b[0], b[1], -1), (a[0], a[1], -1)), ((cx, cy, 2), (a[0], a[1], 2), (b[0], b[1], 2))]
with open("small.stl", "wb") as f:
    f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
    for t in tris: f.write(struct.pack("<12fH", 0, 0, 0, *t[0], *t[1], *t[2], 0))
PY
err=$("$cut" own.inp small.stl -o own_out.inp -q 2>&1); rc=$?
[[ $rc -eq 0 && -s own_out.inp ]] && ok "a deck with its own sets cuts" || bad "a deck with its own sets cuts" "rc $rc: $err"
grep -qxF "*ELEMENT, TYPE=C3D8R, ELSET=EALL" own_out.inp && ok "element type C3D8R kept" || bad "element type C3D8R kept" "$(grep '^\*ELEMENT' own_out.inp)"
python3 - <<'PY' && ok "own sets survive, smaller" || bad "own sets survive, smaller" "see above"
import sys
t = open("own_out.inp").read()
nl, nb = map(int, open("counts.txt").read().split())
def block(head):
    if head not in t: return None
    return [l for l in t.split(head + "\n")[1].split("*")[0].strip().split("\n") if l]
left, bottom = block("*ELSET, ELSET=left"), block("*SURFACE, NAME=bottom, TYPE=ELEMENT")
if left is None or bottom is None: print("missing set"); sys.exit(1)
nleft = sum(len(l.split(",")) for l in left)
ok = 0 < len(bottom) < nb and 0 < nleft and all(l.endswith("S1") for l in bottom)
print("left", nl, "->", nleft, "(with pillow hexes), bottom", nb, "->", len(bottom))
sys.exit(0 if ok else 1)
PY
# meshio reads the deck and its sets
if /usr/bin/python3 -c "import meshio" 2>/dev/null; then
  /usr/bin/python3 - <<'PY' && ok "meshio reads out.inp and its sets" || bad "meshio reads out.inp and its sets" "see above"
import meshio, sys
m = meshio.read("out.inp")
ok = "hexahedron" in m.cells_dict and "cut_surface" in m.point_sets and "pillow_layer" in m.cell_sets
print("meshio:", len(m.points), "points", {k: len(v) for k, v in m.cells_dict.items()}, "point sets", len(m.point_sets))
sys.exit(0 if ok else 1)
PY
else
  echo "skip meshio (python3-meshio not installed)"
fi
# a deck of tets: exit 2, one line, no output
printf '*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n' > tet.inp
err=$("$cut" tet.inp "$data/cylinder.stl" -o tet_out.inp 2>&1); rc=$?
[[ $rc -eq 2 && $(printf '%s\n' "$err" | wc -l) -eq 1 && ! -e tet_out.inp && $err == *"not a hexahedron"* ]] \
  && ok "a deck of tets: exit 2, one line" || bad "a deck of tets: exit 2, one line" "rc $rc: $err"
exit $fail
