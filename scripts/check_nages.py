#!/usr/bin/env python3
"""Checks hexcut's NAGES against a case's truth features (issue: NAGES within 0.02 h).

usage: check_nages.py CASE_DIR NAGES.vtk [--tol 0.02]

Reads the legacy VTK POLYDATA that `hexcut MESH TOOL --nages NAGES.vtk` writes and
CASE_DIR/truth/features.json, and checks, with h from CASE_DIR/case.json:
  every truth point is near a NAGES point; every NAGES point near a truth curve or point;
  every truth curve sample near a NAGES line; every NAGES line vertex near a truth curve.
Prints the four worst distances / h and PASS or FAIL; exit 0 on PASS.
Standard library only."""
import json, math, sys


def read_polydata(path):
    tok = open(path).read().split()
    i = 0
    pts, verts, lines = [], [], []
    while i < len(tok):
        t = tok[i]
        if t == "POINTS":
            n = int(tok[i + 1]); i += 3
            pts = [tuple(float(x) for x in tok[i + 3 * k:i + 3 * k + 3]) for k in range(n)]
            i += 3 * n
        elif t in ("VERTICES", "LINES", "POLYGONS"):
            n = int(tok[i + 1]); i += 3
            cells = []
            for _ in range(n):
                m = int(tok[i]); cells.append([int(x) for x in tok[i + 1:i + 1 + m]]); i += 1 + m
            if t == "VERTICES": verts = cells
            elif t == "LINES": lines = cells
        else:
            i += 1
    return pts, [pts[c[0]] for c in verts], [[pts[k] for k in c] for c in lines]


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def seg_dist(p, a, b):
    d = sub(b, a); l2 = dot(d, d)
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, dot(sub(p, a), d) / l2))
    q = (a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2])
    return math.dist(p, q)


def dist_to_polylines(p, polys):
    best = math.inf
    for pl in polys:
        if len(pl) == 1: best = min(best, math.dist(p, pl[0]))
        for a, b in zip(pl, pl[1:]): best = min(best, seg_dist(p, a, b))
    return best


def main():
    args = sys.argv[1:]
    tol = 0.02
    if "--tol" in args:
        k = args.index("--tol"); tol = float(args[k + 1]); del args[k:k + 2]
    if len(args) != 2:
        print(__doc__); return 2
    case, nages = args
    h = json.load(open(case + "/case.json"))["h"]
    truth = json.load(open(case + "/truth/features.json"))
    tcurves = [[tuple(p) for p in c] for c in truth.get("curves", [])]
    tpoints = [tuple(p) for p in truth.get("points", [])]
    _, npoints, nlines = read_polydata(nages)
    worst = {}
    worst["truth_points_to_nages"] = max([min([math.dist(p, q) for q in npoints] or [math.inf]) for p in tpoints] or [0.0])
    worst["nages_points_to_truth"] = max([min(dist_to_polylines(p, tcurves), min([math.dist(p, q) for q in tpoints] or [math.inf])) for p in npoints] or [0.0])
    worst["truth_curves_to_nages"] = max([dist_to_polylines(p, nlines) for c in tcurves for p in c] or [0.0])
    worst["nages_lines_to_truth"] = max([dist_to_polylines(p, tcurves) for l in nlines for p in l] or [0.0])
    ok = True
    for k, v in worst.items():
        r = v / h
        ok &= r <= tol
        print("%-24s %.4f h" % (k, r))
    name = case.rstrip("/").split("/")[-1]
    print(("PASS " if ok else "FAIL ") + name)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
