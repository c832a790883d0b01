#!/usr/bin/env bash
# usage: validity_cli.sh HEXCUT DATA_DIR
#
# The command line's validity-first contract and several tools per run, on examples/data:
#  1. a void smaller than a hex (between its nodes): exit 3, one line on stderr naming where,
#     no output file;
#  2. the same with --keep-invalid: exit 3, the output written with the cell array
#     hexcut_invalid, and the report says "valid": false;
#  3. the demo plate cut by a second cylinder beside the first, one run after the other: exit 0;
#  4. both holes in one run (TOOL TOOL2, and again with -t): exit 0, "valid": true, and the same
#     hex count as the two runs of 3;
#  5. two overlapping cylinders in one file: their union, cut one after the other, byte for byte
#     the output of the two files in one run.
# Prints one line per check; exits 0 iff every check passed.
set -uo pipefail
cut=${1:?usage: validity_cli.sh HEXCUT DATA_DIR}
data=${2:?usage: validity_cli.sh HEXCUT DATA_DIR}
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" validity

# a cube 0.02 wide around the centre of one hex of the plate (12x12x6 on [0,1]^2 x [0,0.5]):
# hex (5,5,2) spans [5/12,6/12]^2 x [2/12,3/12]
python3 - "$tmp" "$data/cylinder.stl" <<'PY'
import sys
d, cyl = sys.argv[1], sys.argv[2]
c = (5.5 / 12, 5.5 / 12, 2.5 / 12)
r = 0.01
v = [(c[0] + (r if i & 1 else -r), c[1] + (r if i & 2 else -r), c[2] + (r if i & 4 else -r)) for i in range(8)]
q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
with open(d + "/void.off", "w") as f:
    f.write("OFF\n8 12 0\n")
    for p in v: f.write("%r %r %r\n" % p)
    for a, b, cc, e in q: f.write("3 %d %d %d\n3 %d %d %d\n" % (a, b, cc, a, cc, e))
# two 48-sided cylinders r 0.12 through the plate at x 0.26 and 0.74 (walls 0.24 = 2.9 h apart)
import math
def prism_stl(cx, cy, r=0.12, z0=-0.2, z1=0.7, n=48):
    ring = lambda z: [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n), z) for i in range(n)]
    lo, hi = ring(z0), ring(z1)
    tris = []
    for i in range(n):
        j = (i + 1) % n
        tris += [(lo[i], lo[j], hi[j]), (lo[i], hi[j], hi[i])]
        tris += [((cx, cy, z0), lo[j], lo[i]), ((cx, cy, z1), hi[i], hi[j])]
    s = ["solid c"]
    for t in tris:
        s += ["facet normal 0 0 0", "outer loop"] + ["vertex %r %r %r" % p for p in t] + ["endloop", "endfacet"]
    return "\n".join(s + ["endsolid c"]) + "\n"
open(d + "/left.stl", "w").write(prism_stl(0.26, 0.5))
open(d + "/right.stl", "w").write(prism_stl(0.74, 0.5))
# two cylinders that overlap (r 0.12, centres 0.16 apart) in one file: their union
def body(t):
    return t[t.index("\n") + 1:t.rindex("endsolid")]
open(d + "/a.stl", "w").write(prism_stl(0.42, 0.5))
open(d + "/b.stl", "w").write(prism_stl(0.58, 0.5))
open(d + "/ab.stl", "w").write("solid c\n" + body(prism_stl(0.42, 0.5)) + body(prism_stl(0.58, 0.5)) + "endsolid c\n")
PY

# 1. the void: exit 3, one line, no output
"$cut" "$data/plate.vtk" "$tmp/void.off" -o "$tmp/v.vtk" > "$tmp/out" 2> "$tmp/err"
rc=$?
if [ $rc != 3 ]; then bad "void" "exit $rc, expected 3: $(head -c 200 "$tmp/err")"
elif [ "$(wc -l < "$tmp/err")" != 1 ]; then bad "void" "stderr has $(wc -l < "$tmp/err") lines"
elif ! grep -q "inside the tool" "$tmp/err"; then bad "void" "message does not say where: $(cat "$tmp/err")"
elif [ -e "$tmp/v.vtk" ]; then bad "void" "output file left behind"
else ok "void between the nodes of one hex: exit 3, one line, no output"; fi

# 2. --keep-invalid: written, flagged
"$cut" "$data/plate.vtk" "$tmp/void.off" -o "$tmp/k.vtk" --report "$tmp/k.json" --keep-invalid > /dev/null 2> "$tmp/err"
rc=$?
if [ $rc != 3 ]; then bad "keep-invalid" "exit $rc, expected 3"
elif [ ! -s "$tmp/k.vtk" ] || ! grep -q "hexcut_invalid" "$tmp/k.vtk"; then bad "keep-invalid" "no output with hexcut_invalid"
elif ! grep -q '"valid": false' "$tmp/k.json"; then bad "keep-invalid" "report does not say valid false"
else ok "--keep-invalid writes the mesh with hexcut_invalid and exits 3"; fi

# 3. a second cut on the result of the first
"$cut" "$data/plate.vtk" "$tmp/left.stl" -o "$tmp/first.vtk" > /dev/null 2>&1
"$cut" "$tmp/first.vtk" "$tmp/right.stl" -o "$tmp/second.vtk" --report "$tmp/second.json" > /dev/null 2> "$tmp/err"
rc=$?
nseq=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['n_hex_out'])" "$tmp/second.json" 2>/dev/null)
if [ $rc != 0 ]; then bad "second cut" "exit $rc: $(head -c 200 "$tmp/err")"
elif ! grep -q '"valid": true' "$tmp/second.json"; then bad "second cut" "report not valid"
else ok "a second hole cut into the output of the first: valid, $nseq hexes"; fi

# 4. both holes in one run, as positionals and with -t: the same mesh as the two runs
for form in positional option; do
  if [ $form = positional ]; then args=("$tmp/left.stl" "$tmp/right.stl"); else args=(-t "$tmp/left.stl" -t "$tmp/right.stl"); fi
  "$cut" "$data/plate.vtk" "${args[@]}" -o "$tmp/two.vtk" --report "$tmp/two.json" > /dev/null 2> "$tmp/err"
  rc=$?
  n2=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['n_hex_out'])" "$tmp/two.json" 2>/dev/null)
  if [ $rc != 0 ]; then bad "two tools ($form)" "exit $rc: $(head -c 200 "$tmp/err")"
  elif ! grep -q '"valid": true' "$tmp/two.json"; then bad "two tools ($form)" "report not valid"
  elif [ "$n2" != "$nseq" ]; then bad "two tools ($form)" "$n2 hexes, the two runs gave $nseq"
  else ok "two tools in one run ($form): valid, $n2 hexes as in two runs"; fi
done

# 5. two overlapping shells in one file are their union: cut one after the other, the same
#    mesh as the two files in one run
"$cut" "$data/plate.vtk" "$tmp/a.stl" "$tmp/b.stl" -o "$tmp/ab2.vtk" --report "$tmp/ab2.json" > /dev/null 2>&1
"$cut" "$data/plate.vtk" "$tmp/ab.stl" -o "$tmp/ab1.vtk" --report "$tmp/ab1.json" > /dev/null 2> "$tmp/err"
rc=$?
na=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['n_hex_out'])" "$tmp/ab2.json" 2>/dev/null)
nb=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['n_hex_out'])" "$tmp/ab1.json" 2>/dev/null)
if [ $rc != 0 ]; then bad "overlapping shells" "exit $rc: $(head -c 200 "$tmp/err")"
elif ! grep -q '"valid": true' "$tmp/ab1.json"; then bad "overlapping shells" "report not valid"
elif [ -z "$nb" ] || [ "$nb" != "$na" ]; then bad "overlapping shells" "$nb hexes, the two files gave $na"
elif ! cmp -s "$tmp/ab1.vtk" "$tmp/ab2.vtk"; then bad "overlapping shells" "the mesh differs from the two files' cut"
else ok "two overlapping shells in one file: cut in turn, valid, $nb hexes, the same file as from two tool files"; fi

[ $fail = 0 ] && echo "validity_cli: all passed" || echo "validity_cli: some checks FAILED"
exit $fail
