#!/usr/bin/python3
"""Small synthetic stand-ins for the real-parts classes (numpy only), for tests/cli/realparts_ctest.sh.

usage: python3 realparts_cases.py OUTDIR

Writes six case folders in the evaluator's format (mesh.vtk, tool.stl, case.json; no truth/:
case.json "judge": "tool", so benchmarks/realparts/judge.py measures against the tool surface):

  ogrid_notch       O-grid cylinder mesh (5 sectors: a valence-5 axis, valence-3 edges at the inner
                    pentagon's corners, curved outer boundary) cut by a tilted box notch at its side
  twoblock_hole     two stacked blocks with a non-conforming interface (8x8 against 11x11 cells, no
                    shared nodes) and a cylinder hole through both
  poor_pocket       a 12^3 grid with three poor hexes (SJ ~0.07) at bottom corners, a box pocket far away
  comb_subcell      a plate cut by a comb: teeth 0.4 h wide and gaps 0.6 h, smaller than a cell
  u_reenter         a U-shaped tool whose bridge lies above the mesh and whose legs dip into it:
                    it leaves the mesh and enters it again
  c_pocket          a C-shaped pocket 4.5 cells deep: a concave region several cells deep
"""
import json
import math
import os
import struct
import sys

import numpy as np

HEX_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
# corner k: its three edge neighbours, right-handed for a VTK hexahedron
CORNERS = [(0, 1, 3, 4), (1, 2, 0, 5), (2, 3, 1, 6), (3, 0, 2, 7), (4, 7, 5, 0), (5, 4, 6, 1), (6, 5, 7, 2), (7, 6, 4, 3)]


# ------------------------------------------------------------------ meshes
def grid(xs, ys, zs):
    X, Y, Z = np.meshgrid(xs, ys, zs, indexing="ij")
    pts = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    ni, nj, nk = len(xs), len(ys), len(zs)
    idx = np.arange(ni * nj * nk).reshape(ni, nj, nk)
    a = idx[:-1, :-1, :-1]
    hexes = np.stack([a, idx[1:, :-1, :-1], idx[1:, 1:, :-1], idx[:-1, 1:, :-1],
                      idx[:-1, :-1, 1:], idx[1:, :-1, 1:], idx[1:, 1:, 1:], idx[:-1, 1:, 1:]], axis=-1)
    return pts, hexes.reshape(-1, 8)


def merge(pts, hexes, tol):
    key = np.round(pts / tol).astype(np.int64)
    _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    return pts[first], inv.ravel()[hexes]


def coons(c0, c1, d0, d1, n, m):
    """Transfinite patch from 4 boundary curves sampled as arrays: c0(s), c1(s) at t=0/1 (n+1 pts),
    d0(t), d1(t) at s=0/1 (m+1 pts). Returns (n+1, m+1, 2)."""
    s = np.linspace(0, 1, n + 1)[:, None, None]
    t = np.linspace(0, 1, m + 1)[None, :, None]
    C0, C1 = c0[:, None, :], c1[:, None, :]
    D0, D1 = d0[None, :, :], d1[None, :, :]
    return ((1 - t) * C0 + t * C1 + (1 - s) * D0 + s * D1
            - ((1 - s) * (1 - t) * c0[0] + s * (1 - t) * c0[-1] + (1 - s) * t * c1[0] + s * t * c1[-1]))


def ogrid_cylinder(R=1.0, k=5, n=4, m=4, height=1.0, nz=8):
    """A disc of radius R from k sectors, extruded: k quads around the centre (valence k), then a
    ring block on each edge of the inner k-gon (radius 0.5 R)."""
    quads2 = []  # (n+1, n+1, 2) patches
    ang = [2 * math.pi * i / k for i in range(k)]
    P = [0.5 * R * np.array([math.cos(a), math.sin(a)]) for a in ang]
    M = [0.5 * (P[i] + P[(i + 1) % k]) for i in range(k)]
    C = np.zeros(2)
    lin = lambda a, b, q: np.array([a + (b - a) * u for u in np.linspace(0, 1, q + 1)])  # noqa: E731
    patches = []
    for i in range(k):
        Mm, Pi, Mp = M[i - 1], P[i], M[i]
        # quad C - Mp - Pi - Mm (s from C to Mp, t from C to Mm)
        patches.append((coons(lin(C, Mp, n), lin(Mm, Pi, n), lin(C, Mm, n), lin(Mp, Pi, n), n, n)))
    for i in range(k):
        a0, a1 = ang[i], ang[(i + 1) % k] + (2 * math.pi if i == k - 1 else 0)
        inner = lin(P[i], P[(i + 1) % k], 2 * n)
        arc = np.array([[R * math.cos(a), R * math.sin(a)] for a in np.linspace(a0, a1, 2 * n + 1)])
        patches.append(coons(inner, arc, lin(P[i], arc[0], m), lin(P[(i + 1) % k], arc[-1], m), 2 * n, m))
    zs = np.linspace(0, height, nz + 1)
    allp, allh, off = [], [], 0
    for pa in patches:
        ni, nj = pa.shape[0], pa.shape[1]
        X = np.repeat(pa[:, :, None, :], len(zs), axis=2)
        Z = np.broadcast_to(zs[None, None, :, None], (ni, nj, len(zs), 1))
        pts = np.concatenate([X, Z], axis=3).reshape(-1, 3)
        idx = np.arange(ni * nj * len(zs)).reshape(ni, nj, len(zs)) + off
        a = idx[:-1, :-1, :-1]
        hx = np.stack([a, idx[1:, :-1, :-1], idx[1:, 1:, :-1], idx[:-1, 1:, :-1],
                       idx[:-1, :-1, 1:], idx[1:, :-1, 1:], idx[1:, 1:, 1:], idx[:-1, 1:, 1:]], axis=-1).reshape(-1, 8)
        allp.append(pts)
        allh.append(hx)
        off += len(pts)
    pts, hexes = merge(np.concatenate(allp), np.concatenate(allh), 1e-9)
    return orient(pts, hexes)


def corner_dets(pts, hexes):
    P = pts[hexes]
    out = []
    for k, a, b, c in CORNERS:
        e1, e2, e3 = P[:, a] - P[:, k], P[:, b] - P[:, k], P[:, c] - P[:, k]
        d = np.einsum("ij,ij->i", np.cross(e1, e2), e3)
        ln = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1) * np.linalg.norm(e3, axis=1)
        out.append(d / np.maximum(ln, 1e-300))
    return np.array(out).T


def orient(pts, hexes):
    neg = corner_dets(pts, hexes).sum(axis=1) < 0
    hexes = hexes.copy()
    hexes[neg] = hexes[neg][:, [0, 3, 2, 1, 4, 7, 6, 5]]
    return pts, hexes


def corner_sj(pts, hexes):
    """Least normalised corner Jacobian (Verdict's scaled Jacobian without its centre term)."""
    return corner_dets(pts, hexes).min(axis=1)


def mean_edge(pts, hexes):
    e = np.unique(np.sort(hexes[:, HEX_EDGES].reshape(-1, 2), axis=1), axis=0)
    return float(np.linalg.norm(pts[e[:, 1]] - pts[e[:, 0]], axis=1).mean())


def hex_volume(pts, hexes):
    """Trilinear volume by 2x2x2 Gauss points."""
    g = np.array([-1, 1]) / math.sqrt(3.0)
    sgn = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], float)
    P = pts[hexes]
    v = np.zeros(len(hexes))
    for u in g:
        for w in g:
            for x in g:
                q = np.array([u, w, x])
                dN = np.empty((8, 3))
                for i in range(8):
                    f = (1 + sgn[i] * q)
                    dN[i] = [sgn[i, 0] * f[1] * f[2], sgn[i, 1] * f[0] * f[2], sgn[i, 2] * f[0] * f[1]]
                dN /= 8.0
                J = np.einsum("hid,ie->hde", P, dN)
                v += np.linalg.det(J)
    return v


# ------------------------------------------------------------------ tools
def ear_clip(poly):
    """Triangles of a simple counter-clockwise polygon (indices into poly)."""
    idx = list(range(len(poly)))
    tris = []

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    guard = 0
    while len(idx) > 3 and guard < 100000:
        guard += 1
        for j in range(len(idx)):
            i0, i1, i2 = idx[j - 1], idx[j], idx[(j + 1) % len(idx)]
            a, b, c = poly[i0], poly[i1], poly[i2]
            if cross(a, b, c) <= 1e-14:
                continue
            if any(cross(a, b, poly[q]) >= 0 and cross(b, c, poly[q]) >= 0 and cross(c, a, poly[q]) >= 0
                   for q in idx if q not in (i0, i1, i2)):
                continue
            tris.append((i0, i1, i2))
            idx.pop(j)
            break
    tris.append(tuple(idx))
    return tris


def prism(poly, z0, z1, rot=None, shift=(0, 0, 0)):
    """Closed outward triangle surface of a simple polygon (x, y) extruded from z0 to z1, then
    rotated (3x3) and shifted."""
    poly = [tuple(map(float, p)) for p in poly]
    area = sum(poly[i - 1][0] * poly[i][1] - poly[i][0] * poly[i - 1][1] for i in range(len(poly)))
    if area < 0:
        poly = poly[::-1]
    n = len(poly)
    pts = np.array([[x, y, z0] for x, y in poly] + [[x, y, z1] for x, y in poly])
    cap = ear_clip(poly)
    tris = [(c, b, a) for a, b, c in cap] + [(a + n, b + n, c + n) for a, b, c in cap]
    for i in range(n):
        j = (i + 1) % n
        tris += [(i, j, j + n), (i, j + n, i + n)]
    if rot is not None:
        pts = pts @ np.asarray(rot).T
    return pts + np.asarray(shift, float), np.array(tris, np.int64)


def rot(axis, deg):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    t = math.radians(deg)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(t) * K + (1 - math.cos(t)) * K @ K


def circle(cx, cy, r, n=48):
    return [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n)) for i in range(n)]


# ------------------------------------------------------------------ output
def write_vtk(path, pts, hexes):
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\nrealparts synthetic\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        f.write("POINTS %d double\n" % len(pts))
        for p in pts:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        f.write("CELLS %d %d\n" % (len(hexes), 9 * len(hexes)))
        for h in hexes:
            f.write("8 " + " ".join(str(int(v)) for v in h) + "\n")
        f.write("CELL_TYPES %d\n" % len(hexes))
        f.write("12\n" * len(hexes))


def write_stl(path, pts, tris):
    with open(path, "wb") as f:
        f.write(b"realparts synthetic tool".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            a, b, c = pts[t[0]], pts[t[1]], pts[t[2]]
            nrm = np.cross(b - a, c - a)
            nrm = nrm / max(np.linalg.norm(nrm), 1e-300)
            f.write(struct.pack("<12fH", *nrm, *a, *b, *c, 0))


def write_case(root, name, desc, classes, mode, pts, hexes, tool, mesh_id):
    d = os.path.join(root, name)
    os.makedirs(d, exist_ok=True)
    write_vtk(os.path.join(d, "mesh.vtk"), pts, hexes)
    write_stl(os.path.join(d, "tool.stl"), *tool)
    sj = float(corner_sj(pts, hexes).min())
    cj = dict(name=name, description=desc, h=mean_edge(pts, hexes), n_hex_input=int(len(hexes)),
              n_nodes_input=int(len(pts)), input_volume=float(hex_volume(pts, hexes).sum()), input_sj_min=sj,
              truth_volume=None, expect_error=False, judge="tool", mode=mode, classes=classes,
              mesh_source=dict(id="synthetic:" + mesh_id, repo=None), tool_source=dict(id="synthetic:" + name, repo=None),
              **{"pass": dict(all_hex=True, closed_boundary=True, inverted_max=0, sj_min=min(0.2, sj - 0.02),
                              surf_max=0.1, d_edges_max=0.1, inside_tool_max=0)})
    with open(os.path.join(d, "case.json"), "w") as f:
        json.dump(cj, f, indent=1)
    print("%-14s %5d hexes  h=%.4f  input corner SJ min %.3f  tool %d triangles" % (
        name, len(hexes), cj["h"], sj, len(tool[1])))


def main():
    root = sys.argv[1]
    os.makedirs(root, exist_ok=True)
    # 1. O-grid cylinder, tilted box notch through its curved side
    pts, hexes = ogrid_cylinder(R=1.0, k=5, n=4, m=5, height=1.0, nz=8)
    tool = prism([(-0.3, -0.3), (0.3, -0.3), (0.3, 0.3), (-0.3, 0.3)], -0.35, 0.35, rot([1, 1, 0], 25), (0.93, 0.17, 0.61))
    write_case(root, "ogrid_notch", "5-sector O-grid cylinder (valence 5 axis, valence 3 edges), box notch into the curved side",
               ["curved", "valence"], "side", pts, hexes, tool, "ogrid_cylinder")
    # 2. two blocks, non-conforming interface at z = 0.5, hole through both
    p1, h1 = grid(np.linspace(0, 1, 9), np.linspace(0, 1, 9), np.linspace(0, 0.5, 5))
    p2, h2 = grid(np.linspace(0, 1, 12), np.linspace(0, 1, 12), np.linspace(0.5, 1, 5))
    pts = np.concatenate([p1, p2])
    hexes = np.concatenate([h1, h2 + len(p1)])
    tool = prism(circle(0.47, 0.52, 0.23, 40), -0.2, 1.2)
    write_case(root, "twoblock_hole", "two blocks (8x8x4 on 11x11x4, no shared interface nodes), cylinder hole through the interface",
               ["multiblock"], "through", pts, hexes, tool, "two_blocks")
    # 3. poor hexes far from the cut: three bottom corner nodes pushed in along their diagonals
    #    (t = 0.3205 of the diagonal: the corner hex's scaled Jacobian drops to ~0.07)
    pts, hexes = grid(*(np.linspace(0, 1, 13),) * 3)
    hh = 1.0 / 12
    for c in ((0, 0, 0), (1, 0, 0), (0, 1, 0)):
        i = np.argmin(np.linalg.norm(pts - np.array(c, float), axis=1))
        pts[i] += (1 - 2 * np.array(c, float)) * hh * 0.3205
    tool = prism([(0.55, 0.5), (0.9, 0.55), (0.85, 0.88), (0.5, 0.83)], 0.62, 1.3)
    write_case(root, "poor_pocket", "12^3 grid with three poor corner hexes (SJ ~0.07) at the bottom, box pocket into the top",
               ["poor"], "pocket", pts, hexes, tool, "grid_poor_corners")
    # 4. comb: teeth 0.4 h wide, 0.6 h apart, into a side of a plate
    pts, hexes = grid(np.linspace(0, 1, 17), np.linspace(0, 1, 17), np.linspace(0, 0.5, 9))
    hh = 1.0 / 16
    poly = [(0.2, 1.3), (0.2, 0.78)]
    x = 0.2
    for k in range(6):
        poly += [(x + 0.4 * hh, 0.78), (x + 0.4 * hh, 0.68), (x + 1.0 * hh, 0.68), (x + 1.0 * hh, 0.78)]
        x += 1.0 * hh
    poly += [(x + 0.4 * hh, 0.78), (x + 0.4 * hh, 1.3)]
    tool = prism(poly, 0.13, 0.41)
    write_case(root, "comb_subcell", "plate 16x16x8 cut by a comb: teeth 0.4 h wide, gaps 0.6 h, 1.6 h long",
               ["small_features"], "side", pts, hexes, tool, "plate")
    # 5. U tool: bridge above the top face, legs down into the mesh
    pts, hexes = grid(np.linspace(0, 1, 15), np.linspace(0, 1, 15), np.linspace(0, 0.6, 9))
    U = [(0.2, 0.25), (0.35, 0.25), (0.35, 0.72), (0.6, 0.72), (0.6, 0.25), (0.75, 0.25), (0.75, 0.98), (0.2, 0.98)]
    tool = prism(U, 0.32, 0.66, rot([1, 0, 0], 90), (0.0, 0.98, 0.0))
    write_case(root, "u_reenter", "grid 14x14x8, a U-shaped tool whose bridge lies above the mesh and legs dip into it",
               ["reenter"], "reenter", pts, hexes, tool, "grid")
    # 6. C pocket 4.5 cells deep from the top face
    pts, hexes = grid(np.linspace(0, 1, 17), np.linspace(0, 1, 17), np.linspace(0, 0.5, 9))
    C = [(0.25, 0.25), (0.75, 0.25), (0.75, 0.4), (0.42, 0.4), (0.42, 0.6), (0.75, 0.6), (0.75, 0.75), (0.25, 0.75)]
    tool = prism(C, 0.5 - 4.5 / 16, 0.8, rot([0, 0, 1], 7), (0.04, -0.05, 0.0))
    write_case(root, "c_pocket", "plate 16x16x8, C-shaped pocket 4.5 cells deep (a concave inner region)",
               ["concave"], "pocket", pts, hexes, tool, "plate")


if __name__ == "__main__":
    main()
