#!/usr/bin/env bash
# usage: bad_inputs.sh [HEXCUT_INFO [HEXCUT [EVAL_DIR]]]
#
# Feeds hexcut-info and hexcut bad input files (written into a temp dir) and checks that each
# program refuses them cleanly: exit code 2, exactly one line on stderr, and (hexcut -o OUT
# --report R) neither OUT, R nor any other file left in the output folder. Exceptions:
#   * a tool that misses the mesh: hexcut exits 0, prints one notice line on stderr and writes
#     the input unchanged (checked with EVAL_DIR/compare_unchanged.py when it and
#     /usr/bin/python3 with numpy/scipy are there, else by hexcut-info's n_hex and n_nodes);
#   * hexcut-info does not cut, so a tool that misses or swallows the mesh is a good tool for
#     it: exit 0, nothing on stderr.
# Prints a table case / program / rc / verdict / message; exits 0 iff every row is ok.
# Defaults: build/examples/hexcut-info, build/examples/hexcut, ../shared/eval (repository-relative).
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
info=${1:-$root/build/examples/hexcut-info}
cut=${2:-$root/build/examples/hexcut}
for p in "$info" "$cut"; do
  [ -x "$p" ] || { echo "bad_inputs: $p is not built" >&2; exit 1; }
done
abspath() { case $1 in /*) echo "$1" ;; */*) echo "$PWD/$1" ;; *) command -v "$1" ;; esac; }
info=$(abspath "$info") cut=$(abspath "$cut")  # the programs run inside the temp dir
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hexcut_bad.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
in=$tmp/in
mkdir -p "$in"

# --- the input files ---------------------------------------------------------------------------
python3 - "$in" <<'PY'
import math, os, random, sys
d = sys.argv[1]

def grid(n=2):
    """(n+1)^3 nodes on [0,1]^3, n^3 VTK_HEXAHEDRON cells."""
    m = n + 1
    pts = [(i / n, j / n, k / n) for k in range(m) for j in range(m) for i in range(m)]
    idx = lambda i, j, k: i + m * (j + m * k)
    cells = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                b = [idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k)]
                cells.append((12, b + [v + m * m for v in b]))
    return pts, cells

def vtk_text(pts, cells):
    s = ["# vtk DataFile Version 3.0", "hexcut bad-input test", "ASCII", "DATASET UNSTRUCTURED_GRID",
         "POINTS %d double" % len(pts)]
    s += [" ".join(repr(c) if math.isfinite(c) else "nan" for c in p) for p in pts]
    s.append("CELLS %d %d" % (len(cells), sum(1 + len(c[1]) for c in cells)))
    s += ["%d %s" % (len(c[1]), " ".join(map(str, c[1]))) for c in cells]
    s.append("CELL_TYPES %d" % len(cells))
    s += [str(c[0]) for c in cells]
    return "\n".join(s) + "\n"

def write(name, data, mode="w"):
    with open(os.path.join(d, name), mode) as f:
        f.write(data)

pts, cells = grid()
good = vtk_text(pts, cells)
write("good.vtk", good)
write("empty.vtk", "")
k = good.index("CELLS")
write("truncated.vtk", good[:k + (len(good) - k) // 3])           # stops inside CELLS
rng = random.Random(1234)
write("garbage.vtk", bytes(rng.randrange(256) for _ in range(4096)), "wb")
p = list(pts); p[13] = (float("nan"), 0.5, 0.5)                      # the centre node
write("nan.vtk", vtk_text(p, cells))
c = [list(x) for x in cells]; c[3] = (12, c[3][1][:7] + [len(pts) + 5])
write("out_of_range.vtk", vtk_text(pts, c))
c = [list(x) for x in cells]; ids = list(c[5][1]); ids[6] = ids[0]; c[5] = (12, ids)
write("repeated.vtk", vtk_text(pts, c))
write("tetra.vtk", vtk_text(pts, cells + [(10, [0, 1, 3, 9])]))
c = [list(x) for x in cells]; ids = list(c[2][1]); ids[0], ids[1] = ids[1], ids[0]; c[2] = (12, ids)
write("inverted_hex.vtk", vtk_text(pts, c))                          # a bow-tie bottom quad
p = list(pts); p[13 + 9] = p[13]                                      # node above the centre onto it
write("flat_hex.vtk", vtk_text(p, cells))                             # hexes 4-7 get a zero-length edge
c = [list(x) for x in cells]; ids = list(c[0][1]); c[0] = (12, ids[4:] + ids[:4])
write("mirrored_hex.vtk", vtk_text(pts, c))                           # bottom and top quads swapped
far = [(x * 0.6 + 3.2, y * 0.6 + 3.2, z * 0.6 + 3.2) for x, y, z in pts]
write("two_blocks.vtk", vtk_text(pts + far, cells + [(12, [v + len(pts) for v in cl[1]]) for cl in cells]))
write("scaled_1e150.vtk", vtk_text([(x * 1e150, y * 1e150, z * 1e150) for x, y, z in pts], cells))  # the tool: 1e-150 of it
# a 2-D gmsh mesh of triangles (as meshio's ex17): no hexahedra at all
write("triangles.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
      "$Elements\n2\n1 2 2 0 1 1 2 3\n2 2 2 0 1 1 3 4\n$EndElements\n")

# tools: ASCII STL boxes, outward oriented unless flipped
QUADS = [((0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)), ((1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)),
         ((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)), ((0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)),
         ((0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1))]

def box(lo, hi, flip=False, drop=None):
    tris = []
    for f, q in enumerate(QUADS):
        if f == drop:
            continue
        v = [tuple(hi[a] if b else lo[a] for a, b in enumerate(c)) for c in q]
        for t in ((v[0], v[1], v[2]), (v[0], v[2], v[3])):
            tris.append(t[::-1] if flip else t)
    return tris

def stl(tris):
    s = ["solid tool"]
    for a, b, c in tris:
        u = [b[i] - a[i] for i in range(3)]; w = [c[i] - a[i] for i in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        l = math.sqrt(sum(x * x for x in n)) or 1.0
        s.append(" facet normal %r %r %r" % tuple(x / l for x in n))
        s.append("  outer loop")
        s += ["   vertex %r %r %r" % v for v in (a, b, c)]
        s.append("  endloop")
        s.append(" endfacet")
    return "\n".join(s + ["endsolid tool"]) + "\n"

corner = ((0.6, 0.6, 0.6), (1.4, 1.4, 1.4))
write("tool.stl", stl(box(*corner)))                                   # a good tool
write("empty.stl", "")
write("garbage.stl", bytes(rng.randrange(256) for _ in range(4096)), "wb")
write("open.stl", stl(box(*corner, drop=5)))                           # no top face
write("inverted.stl", stl(box(*corner, flip=True)))
# one shell through itself: a box's top corner pulled down through its bottom (two overlapping
# closed shells are a union, which hexcut cuts one after the other: see validity_cli.sh)
folded = [tuple((0.45, 0.45, 0.05) if v == (0.7, 0.7, 0.7) else v for v in t) for t in box((0.2, 0.2, 0.2), (0.7, 0.7, 0.7))]
write("self_intersecting.stl", stl(folded))
write("misses.stl", stl(box((3, 3, 3), (4, 4, 4))))
write("swallows.stl", stl(box((-1, -1, -1), (2, 2, 2))))
PY
[ -f "$in/swallows.stl" ] || { echo "bad_inputs: could not write the input files" >&2; exit 1; }

# compare_unchanged.py needs Debian's python with numpy and scipy
cmp_py=""
cmp_script=${3:-$root/../shared/eval}/compare_unchanged.py
if [ -f "$cmp_script" ] && /usr/bin/python3 -c 'import numpy, scipy' 2>/dev/null; then
  cmp_py=/usr/bin/python3
fi

failed=0 rows=0
table=$tmp/table
printf '%-22s %-12s %-3s %-8s %s\n' case program rc verdict message >"$table"

# row CASE PROGRAM EXPECTED_RC RC STDERR_FILE PROBLEMS...
row() {
  local name=$1 prog=$2 want=$3 rc=$4 err=$5; shift 5
  local lines msg verdict
  lines=$(wc -l <"$err")
  [ -s "$err" ] && [ "$(tail -c 1 "$err" | od -An -c | tr -d ' ')" != '\n' ] && lines=$((lines + 1))
  msg=$(head -n 1 "$err")
  msg=${msg//$in\//}  # shorter: no temp dir in the table
  local problems=("$@")
  [ "$rc" = "$want" ] || problems+=("rc $rc, want $want")
  if [ "$want" = 0 ] && [ "$prog" = hexcut-info ]; then
    [ "$lines" -eq 0 ] || problems+=("$lines stderr lines, want 0")
  else
    [ "$lines" -eq 1 ] || problems+=("$lines stderr lines, want 1")
  fi
  rows=$((rows + 1))
  if [ ${#problems[@]} -eq 0 ]; then
    verdict=ok
  else
    verdict="FAIL: $(printf '%s; ' "${problems[@]}")"; verdict=${verdict%; }
    failed=$((failed + 1))
  fi
  printf '%-22s %-12s %-3s %-8s %s\n' "$name" "$prog" "$rc" "$verdict" "${msg:--}" >>"$table"
  if [ "$verdict" != ok ] && [ "$lines" -gt 1 ]; then sed 's/^/      | /' "$err" | head -n 10 >>"$table"; fi
}

# try_info CASE EXPECTED_RC ARGS...
try_info() {
  local name=$1 want=$2; shift 2
  local err=$tmp/$name.info.err rc
  (cd "$tmp" && timeout 300 "$info" "$@") >"$tmp/$name.info.out" 2>"$err"
  rc=$?
  row "$name" hexcut-info "$want" $rc "$err"
}

# try_cut CASE EXPECTED_RC MESH TOOL [ARGS...]: hexcut MESH TOOL -o OUT --report R ARGS
try_cut() {
  local name=$1 want=$2 mesh=$3 tool=$4; shift 4
  local out=$tmp/out/$name err=$tmp/$name.cut.err rc problems=()
  mkdir -p "$out"
  (cd "$tmp" && timeout 600 "$cut" "$mesh" "$tool" -o "$out/out.vtk" --report "$out/report.json" "$@") \
    >"$tmp/$name.cut.out" 2>"$err"
  rc=$?
  if [ "$want" = 0 ]; then
    grep -q notice "$err" || problems+=("no notice on stderr")
    if [ ! -f "$out/out.vtk" ]; then
      problems+=("no output written")
    elif [ -n "$cmp_py" ]; then
      "$cmp_py" "$cmp_script" "$mesh" "$out/out.vtk" >"$tmp/$name.cmp" 2>&1 ||
        problems+=("output changed: $(tail -n 1 "$tmp/$name.cmp")")
    else
      local a b
      a=$("$info" --json "$mesh" | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["n_hex"], d["n_nodes"])')
      b=$("$info" --json "$out/out.vtk" | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["n_hex"], d["n_nodes"])')
      [ "$a" = "$b" ] || problems+=("output changed: n_hex n_nodes $b, input $a")
    fi
  else
    local left
    left=$(ls -A "$out")
    [ -z "$left" ] || problems+=("left behind: $(echo $left)")
  fi
  row "$name" hexcut "$want" $rc "$err" "${problems[@]}"
}

# try_cut_notice CASE MESH TOOL N_HEX WORD: hexcut exits 0, writes N_HEX hexes and says WORD in
# one notice line (mirrored hexes turned over, a swallowed component removed)
try_cut_notice() {
  local name=$1 mesh=$2 tool=$3 want_hex=$4 word=$5
  local out=$tmp/out/$name err=$tmp/$name.cut.err rc problems=() n
  mkdir -p "$out"
  (cd "$tmp" && timeout 600 "$cut" "$mesh" "$tool" -o "$out/out.vtk" --report "$out/report.json") >"$tmp/$name.cut.out" 2>"$err"
  rc=$?
  grep -q "notice:.*$word" "$err" || problems+=("no notice with '$word' on stderr")
  if [ -f "$out/out.vtk" ]; then
    n=$("$info" --json "$out/out.vtk" | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["n_hex"], d["sj"]["inverted"], d["sj"]["degenerate"])')
    [ "$n" = "$want_hex 0 0" ] || problems+=("output n_hex inverted degenerate: $n, want $want_hex 0 0")
  else
    problems+=("no output written")
  fi
  row "$name" hexcut 0 $rc "$err" "${problems[@]}"
}

M=$in/good.vtk T=$in/tool.stl
for m in inverted_hex flat_hex; do
  try_info "mesh_$m" 0 "$in/$m.vtk"
  grep -q "first unusable hex" "$tmp/mesh_$m.info.out" || { echo "hexcut-info names no unusable hex for $m"; failed=$((failed + 1)); }
  try_cut "mesh_$m" 2 "$in/$m.vtk" "$T"
done
try_info mesh_mirrored_hex 0 "$in/mirrored_hex.vtk"
# hexcut-info says what hexcut does with a mirrored hex: reorient it, not refuse the mesh
grep -q "1 mirrored hexes" "$tmp/mesh_mirrored_hex.info.out" || { echo "hexcut-info does not report the mirrored hex"; failed=$((failed + 1)); }
! grep -q "refuses" "$tmp/mesh_mirrored_hex.info.out" || { echo "hexcut-info says a mirrored-only mesh is refused"; failed=$((failed + 1)); }
# its histogram: 22 rows (inverted, degenerate, 20 bins) holding every hex once, the mirrored one inverted
hist=$(awk '/histogram/ {on = 1; next} on && /^    / {n = $NF ~ /^#+$/ ? $(NF - 1) : $NF; rows++; sum += n; if ($1 == "inverted") inv = n} END {print rows, sum, inv}' "$tmp/mesh_mirrored_hex.info.out")
nhex=$(awk '{print $2; exit}' "$tmp/mesh_mirrored_hex.info.out")
[ "$hist" = "22 $nhex 1" ] || { echo "hexcut-info histogram rows, total, inverted: $hist (want 22 $nhex 1)"; failed=$((failed + 1)); }
try_cut_notice mesh_mirrored_hex "$in/mirrored_hex.vtk" "$T" 7 mirrored
try_cut_notice mesh_two_blocks_one_swallowed "$in/two_blocks.vtk" "$in/misses.stl" 8 swallows
for m in empty truncated garbage nan out_of_range repeated tetra; do
  try_info "mesh_$m" 2 "$in/$m.vtk"
  try_cut "mesh_$m" 2 "$in/$m.vtk" "$T"
done
# no hexahedra: both programs say so (hexcut-info once printed "0 hexes" with exit 0, and hexcut
# blamed the tool: "the tool has no faces")
try_info mesh_triangles 2 "$in/triangles.msh"
try_cut mesh_triangles 2 "$in/triangles.msh" "$T"
for p in info cut; do
  grep -qx "hexcut\(-info\)\?: $in/triangles.msh: no hexahedra in the mesh" "$tmp/mesh_triangles.$p.err" ||
    { echo "$p on triangles.msh: '$(cat "$tmp/mesh_triangles.$p.err")', want '...: no hexahedra in the mesh'"; failed=$((failed + 1)); }
done
# a mesh 1e150 times the tool: refused before any stage measures one against the other (the
# local refinement's first distance query raised SIGFPE in GMP)
try_cut mesh_scaled_1e150 2 "$in/scaled_1e150.vtk" "$T"
grep -q "more than a million times apart in scale" "$tmp/mesh_scaled_1e150.cut.err" ||
  { echo "scaled_1e150.vtk: '$(cat "$tmp/mesh_scaled_1e150.cut.err")', want '... more than a million times apart in scale'"; failed=$((failed + 1)); }
try_info mesh_missing 2 "$in/no_such_mesh.vtk"
try_cut mesh_missing 2 "$in/no_such_mesh.vtk" "$T"
for t in empty garbage open inverted self_intersecting; do
  try_info "tool_$t" 2 "$M" "$in/$t.stl"
  try_cut "tool_$t" 2 "$M" "$in/$t.stl"
done
try_info tool_missing 2 "$M" "$in/no_such_tool.stl"
try_cut tool_missing 2 "$M" "$in/no_such_tool.stl"
try_info tool_misses_mesh 0 "$M" "$in/misses.stl"
try_cut tool_misses_mesh 0 "$M" "$in/misses.stl"
try_info tool_swallows_mesh 0 "$M" "$in/swallows.stl"
try_cut tool_swallows_mesh 2 "$M" "$in/swallows.stl"
try_info unknown_option 2 "$M" --no-such-option
try_cut unknown_option 2 "$M" "$T" --no-such-option
try_info no_arguments 2
try_cut bad_number 2 "$M" "$T" --lambda abc

cat "$table"
echo "$((rows - failed)) of $rows ok$([ -n "$cmp_py" ] && echo ' (unchanged output checked with compare_unchanged.py)')"
[ $failed -eq 0 ]
