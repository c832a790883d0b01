#!/usr/bin/env bash
# usage: msh_groups_cli.sh HEXCUT DATA_DIR
#
# Named volume groups survive a cut through MSH: a 12 x 12 x 6 plate in MSH 2.2 with two
# physical volumes ("steel" x < 0.5, "rubber" x > 0.5, $PhysicalNames) is cut by the demo
# cylinder into out.msh, which must carry both names with their tags, and every hex keeps the
# group of its side of x = 0.5. When gmsh's Python API is there, gmsh reads the names back. The
# named surface group ("fixed_bottom", the 144 bottom quads) becomes a side set: out.msh writes
# it back as a physical surface (its tag kept) beside the cut's own (cut_surface, ...), and INP,
# VTU and MSH (gmsh, meshio) all hold the same bottom faces (S1) of the surviving hexes, fewer
# than 144.
set -uo pipefail
cut=${1:?usage: msh_groups_cli.sh HEXCUT DATA_DIR}
data=$(cd "${2:?usage: msh_groups_cli.sh HEXCUT DATA_DIR}" && pwd)
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" msh_groups
cd "$tmp"
python3 - <<'PY'
n, m = 12, 6
idx = lambda i, j, k: 1 + i + (n + 1) * (j + (n + 1) * k)
with open("in.msh", "w") as f:
    f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
    f.write('$PhysicalNames\n3\n3 1 "steel"\n3 2 "rubber"\n2 3 "fixed_bottom"\n$EndPhysicalNames\n')
    f.write("$Nodes\n%d\n" % ((n + 1) ** 2 * (m + 1)))
    for k in range(m + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                f.write("%d %r %r %r\n" % (idx(i, j, k), i / n, j / n, k / 12))
    f.write("$EndNodes\n$Elements\n%d\n" % (n * n * m + n * n))
    e = 0
    for j in range(n):  # the bottom quads, a named surface group
        for i in range(n):
            e += 1
            f.write("%d 3 2 3 3 %d %d %d %d\n" % (e, idx(i, j, 0), idx(i, j + 1, 0), idx(i + 1, j + 1, 0), idx(i + 1, j, 0)))
    for k in range(m):
        for j in range(n):
            for i in range(n):
                e += 1
                g = 1 if i < n // 2 else 2
                c = [idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k)]
                c += [v + (n + 1) ** 2 for v in c]
                f.write("%d 5 2 %d %d %s\n" % (e, g, g, " ".join(map(str, c))))
    f.write("$EndElements\n")
PY
err=$("$cut" in.msh "$data/cylinder.stl" -o out.msh -q 2>&1); rc=$?
[[ $rc -eq 0 && -s out.msh ]] || { bad "cut writes out.msh" "rc $rc: $err"; exit 1; }
ok "cut writes out.msh"
names=$(sed -n '/^\$PhysicalNames/,/^\$EndPhysicalNames/p' out.msh | tr '\n' '|')
[[ "$names" == *'|3 1 "steel"|3 2 "rubber"|'* ]] && ok "volume group names kept" || bad "volume group names kept" "$names"
[[ "$names" == *'|2 3 "fixed_bottom"|'* && "$names" == *' "cut_surface"|'* ]] && ok "surface groups written: fixed_bottom (its tag kept), cut_surface" || bad "surface groups written" "$names"
# every hex's group agrees with its side of the plate's middle (entity tags follow the groups)
python3 - <<'PY' && ok "hexes keep their groups" || bad "hexes keep their groups" "see above"
import sys
t = open("out.msh").read().split("\n")
nodes, i = {}, t.index("$Nodes") + 2
while t[i] != "$EndNodes":
    blk = t[i].split(); cnt = int(blk[3]); tags = [int(x) for x in t[i + 1:i + 1 + cnt]]
    for k, tag in enumerate(tags): nodes[tag] = [float(x) for x in t[i + 1 + cnt + k].split()]
    i += 1 + 2 * cnt
ents, i = {}, t.index("$Entities") + 1
ns, nv = int(t[i].split()[2]), int(t[i].split()[3])
for line in t[i + 1 + ns:i + 1 + ns + nv]:
    w = line.split(); ents[int(w[0])] = int(w[8]) if int(w[7]) else 0
i, wrong, total = t.index("$Elements") + 2, 0, 0
while t[i] != "$EndElements":
    blk = t[i].split(); ent, cnt = int(blk[1]), int(blk[3])
    if blk[0] != "3":  # a block of side quadrangles
        i += 1 + cnt
        continue
    for line in t[i + 1:i + 1 + cnt]:
        v = [int(x) for x in line.split()[1:]]
        cx = sum(nodes[x][0] for x in v) / 8
        want = 1 if cx < 0.5 else 2
        total += 1; wrong += ents[ent] != want
    i += 1 + cnt
print("hexes", total, "in the wrong group", wrong)
sys.exit(1 if wrong or total < 700 else 0)
PY
if /usr/bin/python3 -c "import gmsh" 2>/dev/null; then
  got=$(/usr/bin/python3 -c "
import gmsh; gmsh.initialize(); gmsh.option.setNumber('General.Terminal', 0); gmsh.open('out.msh')
g = {gmsh.model.getPhysicalName(d, t): (d, t) for d, t in gmsh.model.getPhysicalGroups()}
n = sum(len(gmsh.model.mesh.getElements(2, e)[1][0]) for e in gmsh.model.getEntitiesForPhysicalGroup(*g['fixed_bottom']))
print(g['steel'], g['rubber'], g['fixed_bottom'], g['cut_surface'][0], n); gmsh.finalize()")
  [[ "$got" == "(3, 1) (3, 2) (2, 3) 2 "* ]] && ok "gmsh reads the names, volumes and surfaces" || bad "gmsh reads the names" "$got"
  gmsh_bottom=${got##* }
else echo "skip gmsh reads the names (no gmsh Python API)"; fi
for f in inp vtu; do
  err=$("$cut" in.msh "$data/cylinder.stl" -o out.$f -q 2>&1); rc=$?
  [[ $rc -eq 0 && -s out.$f ]] && ok "cut writes out.$f" || bad "cut writes out.$f" "rc $rc: $err"
done
n_inp=$(sed -n '/^\*SURFACE, NAME=fixed_bottom, TYPE=ELEMENT$/,/^\*/p' out.inp | grep -c ', S1$')
n_other=$(sed -n '/^\*SURFACE, NAME=fixed_bottom, TYPE=ELEMENT$/,/^\*/p' out.inp | grep -c ', S[2-6]$')
[[ $n_inp -gt 100 && $n_inp -lt 144 && $n_other -eq 0 ]] && ok "fixed_bottom in the deck: $n_inp bottom sides (S1)" || bad "fixed_bottom in the deck" "$n_inp S1, $n_other other"
if [[ -n ${gmsh_bottom:-} ]]; then
  [[ $gmsh_bottom == "$n_inp" ]] && ok "fixed_bottom in the MSH (gmsh): the same $n_inp quadrangles" || bad "fixed_bottom in the MSH (gmsh)" "$gmsh_bottom vs $n_inp"
fi
if /usr/bin/python3 -c "import meshio" 2>/dev/null; then
  n_vtu=$(/usr/bin/python3 -c "
import meshio; m = meshio.read('out.vtu'); a = m.cell_data_dict['hexcut_sideset:fixed_bottom']['hexahedron']
print(sum(1 for x in a if int(x) == 1), sum(1 for x in a if int(x) not in (0, 1)))")
  [[ "$n_vtu" == "$n_inp 0" ]] && ok "fixed_bottom in the VTU (meshio): the same $n_inp bottom sides" || bad "fixed_bottom in the VTU" "$n_vtu vs $n_inp"
  n_msh=$(/usr/bin/python3 -c "
import meshio; m = meshio.read('out.msh'); t = m.field_data['fixed_bottom'][0]
print(sum(int((p == t).sum()) for p, c in zip(m.cell_data['gmsh:physical'], m.cells) if c.type == 'quad'))" | tail -1)
  [[ "$n_msh" == "$n_inp" ]] && ok "fixed_bottom in the MSH (meshio): the same $n_inp quadrangles" || bad "fixed_bottom in the MSH (meshio)" "$n_msh vs $n_inp"
else echo "skip meshio (python3-meshio not installed)"; fi
# Exodus II: the two volume groups become two named blocks, the side sets keep their sides
# (MeshData's S1 is Exodus's side 5), and cut_surface has as many sides as in the deck, the
# VTU and the MSH; meshio reads the file.
n_cut_inp=$(sed -n '/^\*SURFACE, NAME=cut_surface, TYPE=ELEMENT$/,/^\*/p' out.inp | grep -c ', S[1-6]$')
if /usr/bin/python3 -c "import meshio" 2>/dev/null; then
  n_cut=$(/usr/bin/python3 -c "
import meshio
v = meshio.read('out.vtu').cell_data_dict['hexcut_sideset:cut_surface']['hexahedron']
m = meshio.read('out.msh'); t = m.field_data['cut_surface'][0]
q = sum(int((p == t).sum()) for p, c in zip(m.cell_data['gmsh:physical'], m.cells) if c.type == 'quad')
print(sum(bin(int(x)).count('1') for x in v), q)" | tail -1)
  [[ "$n_cut" == "$n_cut_inp $n_cut_inp" ]] && ok "cut_surface: $n_cut_inp sides in the deck, the VTU and the MSH" || bad "cut_surface counts" "deck $n_cut_inp, VTU and MSH $n_cut"
fi
if /usr/bin/python3 -c "import meshio" 2>/dev/null; then
  got=$(/usr/bin/python3 -c "
import meshio; m = meshio.read('out.inp')
s = {k: sum(len(x) for x in v) for k, v in m.cell_sets.items()}
print(s.get('steel', 0) + s.get('rubber', 0) == len(m.cells_dict['hexahedron']), s.get('steel', 0) > 0, s.get('rubber', 0) > 0, len(m.point_sets.get('cut_surface', [])) > 0)" | tail -1)
  [[ "$got" == "True True True True" ]] && ok "meshio reads out.inp: ELSETs steel and rubber cover every hex, NSET cut_surface" || bad "meshio reads out.inp" "$got"
fi
err=$("$cut" in.msh "$data/cylinder.stl" -o out.exo -q 2>&1); rc=$?
if [[ $rc -eq 2 && "$err" == *"Exodus II support was not built"* ]]; then
  echo "skip Exodus II (not built)"
elif [[ $rc -ne 0 || ! -s out.exo ]]; then bad "cut writes out.exo" "rc $rc: $err"
else
  ok "cut writes out.exo"
  if /usr/bin/python3 -c "import netCDF4" 2>/dev/null; then
    got=$(/usr/bin/python3 -c "
import netCDF4, numpy as np
d = netCDF4.Dataset('out.exo'); d.set_auto_chartostring(False)
names = lambda k: [b''.join(r).rstrip(b'\\0').decode() for r in np.array(d.variables[k][:])]
blocks = names('eb_names'); ss = names('ss_names')
fb = ss.index('fixed_bottom') + 1; cs = ss.index('cut_surface') + 1
sides = np.array(d.variables['side_ss%d' % fb][:])
print(','.join(blocks), len(sides), int((sides == 5).sum()), len(np.array(d.variables['side_ss%d' % cs][:])))")
    [[ "$got" == "steel,rubber $n_inp $n_inp $n_cut_inp" ]] && ok "Exodus: blocks steel and rubber, fixed_bottom $n_inp sides (all side 5), cut_surface $n_cut_inp sides" || bad "Exodus blocks and side sets" "$got (want steel,rubber $n_inp $n_inp $n_cut_inp)"
  else echo "skip Exodus contents (python3-netcdf4 not installed)"; fi
  if /usr/bin/python3 -c "import meshio, netCDF4" 2>/dev/null; then
    got=$(/usr/bin/python3 -c "
import meshio; m = meshio.read('out.exo')
print(len(m.cells_dict['hexahedron']), len(m.point_sets['cut_surface']) > 0, 'hexcut_sj' in m.cell_data)" | tail -1)
    n_hex=$(/usr/bin/python3 -c "import meshio; print(len(meshio.read('out.vtu').cells_dict['hexahedron']))" | tail -1)
    [[ "$got" == "$n_hex True True" ]] && ok "meshio reads out.exo: $n_hex hexes, node set cut_surface, hexcut_sj" || bad "meshio reads out.exo" "$got (want $n_hex True True)"
  fi
fi
exit $fail
