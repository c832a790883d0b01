#!/usr/bin/env bash
# usage: signal_cli.sh HEXCUT
#
# An interrupted write leaves nothing behind: hexcut copies a large mesh (a tool that misses
# it: the output is the input) onto an existing output file; as soon as its temporary
# *.tmp-XXXXXX appears, the run gets SIGINT (then, in a second round, SIGTERM). Each time the
# run must die by that signal, the old output must be byte-identical, the input untouched,
# and no temporary may remain. Prints one line per check; exits 0 iff all passed.
set -uo pipefail
cut=${1:?usage: signal_cli.sh HEXCUT}
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" signal
cd "$tmp"
# a 90^3 grid (729 000 hexes, an ASCII output of about 65 MB) and a box far from it
python3 - <<'PY'
n = 90; m = n + 1
with open("big.vtk", "w") as f:
    f.write("# vtk DataFile Version 3.0\nbig\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS %d double\n" % (m ** 3))
    f.write("".join("%d %d %d\n" % (i, j, k) for k in range(m) for j in range(m) for i in range(m)))
    f.write("CELLS %d %d\n" % (n ** 3, 9 * n ** 3))
    rows = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                a = i + m * (j + m * k)
                b = [a, a + 1, a + 1 + m, a + m]
                rows.append("8 %d %d %d %d %d %d %d %d\n" % tuple(b + [v + m * m for v in b]))
    f.write("".join(rows))
    f.write("CELL_TYPES %d\n" % (n ** 3) + "12\n" * (n ** 3))
q = [((0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)), ((1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)),
     ((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)), ((0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)),
     ((0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1))]
with open("far.stl", "w") as f:
    f.write("solid far\n")
    for quad in q:
        v = [tuple(200 + 10 * c for c in p) for p in quad]
        for t in ((v[0], v[1], v[2]), (v[0], v[2], v[3])):
            f.write("facet normal 0 0 0\nouter loop\n" + "".join("vertex %d %d %d\n" % p for p in t) + "endloop\nendfacet\n")
    f.write("endsolid far\n")
PY
[ -f big.vtk ] || { bad setup "could not write big.vtk"; exit 1; }
echo "an older result" > out.vtk
sum_out=$(md5sum < out.vtk) sum_in=$(md5sum < big.vtk)
for sig in INT TERM; do
  # a run that ends before the poll sees its temporary is tried again (a loaded machine)
  seen=0
  for attempt in 1 2 3 4 5 6 7 8; do
    echo "an older result" > out.vtk
    "$cut" big.vtk far.stl -o out.vtk -q 2>err.txt &
    pid=$!
    for _ in $(seq 1 12000); do  # up to 60 s for the read and the start of the write
      if compgen -G "out.vtk.tmp-*" > /dev/null; then seen=1; break; fi
      kill -0 $pid 2>/dev/null || break
      sleep 0.005
    done
    [ $seen -eq 1 ] && break
    wait $pid
  done
  if [ $seen -ne 1 ]; then bad "SIG$sig during the write" "no temporary seen in 8 runs"; continue; fi
  kill -$sig $pid 2>/dev/null
  wait $pid; rc=$?
  want=$((128 + $(kill -l $sig)))
  [ $rc -eq $want ] && ok "SIG$sig during the write: the run dies by the signal (rc $rc, attempt $attempt)" || bad "SIG$sig rc" "rc $rc, want $want"
  left=$(ls -A | grep -c '\.tmp-' || true)
  [ "$left" -eq 0 ] && ok "SIG$sig: no temporary left" || bad "SIG$sig temporaries" "$(ls -A | grep '\.tmp-')"
  [ "$(md5sum < out.vtk)" = "$sum_out" ] && ok "SIG$sig: the old output is untouched" || bad "SIG$sig output" "out.vtk changed"
  [ "$(md5sum < big.vtk)" = "$sum_in" ] && ok "SIG$sig: the input is untouched" || bad "SIG$sig input" "big.vtk changed"
done
exit $fail
