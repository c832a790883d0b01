"""Shared helpers of the real-parts corpus scripts (Debian /usr/bin/python3: numpy, vtk, gmsh).

Readers for the hex-mesh formats the sources come in (MEDIT .mesh, Abaqus/CalculiX .inp, Exodus II
in netCDF-3 form, gmsh .geo run through the gmsh module), triangle-surface readers (.stl/.obj/.off),
and the small geometry used by make_corpus.py and judge.py. The evaluator's hexlib (../shared/eval)
is imported for VTK I/O and Verdict's scaled Jacobian.
"""
import os
import struct
import sys

import numpy as np

HEX_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
HEX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def eval_dir():
    here = os.path.dirname(os.path.abspath(__file__))
    d = os.environ.get("HEXCUT_EVAL_DIR") or os.path.join(here, "..", "..", "..", "shared", "eval")
    return os.path.abspath(d)


def hexlib():
    d = eval_dir()
    if d not in sys.path:
        sys.path.insert(0, d)
    import hexlib as H  # noqa: E402
    return H


# ------------------------------------------------------------------ hex meshes
def read_medit_hexes(path):
    """Vertices and Hexahedra of a MEDIT .mesh (ASCII)."""
    with open(path) as f:
        tok = f.read().split()
    i, pts, hexes = 0, None, None
    while i < len(tok):
        t = tok[i]
        if t == "Vertices":
            n = int(tok[i + 1])
            a = np.array(tok[i + 2:i + 2 + 4 * n], dtype=np.float64).reshape(n, 4)
            pts = a[:, :3]
            i += 2 + 4 * n
        elif t == "Hexahedra":
            n = int(tok[i + 1])
            a = np.array(tok[i + 2:i + 2 + 9 * n], dtype=np.int64).reshape(n, 9)
            hexes = a[:, :8] - 1
            i += 2 + 9 * n
        elif t in ("Triangles", "Quadrilaterals", "Tetrahedra", "Edges", "Corners", "Ridges"):
            n = int(tok[i + 1])
            w = {"Triangles": 4, "Quadrilaterals": 5, "Tetrahedra": 5, "Edges": 3, "Corners": 1, "Ridges": 1}[t]
            i += 2 + w * n
        else:
            i += 1
    if pts is None or hexes is None:
        raise ValueError("%s: no Vertices/Hexahedra" % path)
    return pts, hexes, np.zeros(len(hexes), np.int64)


def read_inp_hexes(path):
    """*NODE and 8-node brick *ELEMENT blocks (C3D8, C3D8R, C3D8I) of an Abaqus/CalculiX deck.
    The block id of a hex is the index of its *ELEMENT block."""
    nodes, hexes, blocks = {}, [], []
    mode, blk, pending = None, -1, []
    with open(path, errors="replace") as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("**"):
                continue
            if s.startswith("*"):
                u = s.upper().replace(" ", "")
                pending = []
                if u.startswith("*NODE") and not u.startswith("*NODEPRINT") and not u.startswith("*NODEFILE") \
                        and not u.startswith("*NODEOUTPUT"):
                    mode = "node"
                elif u.startswith("*ELEMENT") and not u.startswith("*ELEMENTOUTPUT"):
                    typ = ""
                    for kv in u.split(",")[1:]:
                        if kv.startswith("TYPE="):
                            typ = kv[5:]
                    if typ in ("C3D8", "C3D8R", "C3D8I", "C3D8H"):
                        mode = "hex"
                        blk += 1
                    else:
                        mode = None
                else:
                    mode = None
                continue
            if mode == "node":
                v = [x for x in s.split(",") if x.strip()]
                nodes[int(v[0])] = [float(x) for x in v[1:4]] + [0.0] * (3 - len(v[1:4]))
            elif mode == "hex":
                pending += [int(x) for x in s.split(",") if x.strip()]
                if len(pending) >= 9:
                    hexes.append(pending[1:9])
                    blocks.append(blk)
                    pending = []
    ids = np.array(sorted(nodes))
    remap = {int(k): i for i, k in enumerate(ids)}
    pts = np.array([nodes[k] for k in ids], dtype=np.float64)
    hx = np.array([[remap[v] for v in h] for h in hexes], dtype=np.int64)
    return pts, hx, np.array(blocks, np.int64)


def read_exodus_hexes(path):
    """Exodus II (netCDF-3 classic or 64-bit offset) via scipy: coordinates and every hex8 block."""
    import scipy.io
    nc = scipy.io.netcdf_file(path, "r", mmap=False)
    v = nc.variables
    if "coord" in v:
        pts = np.array(v["coord"][:], dtype=np.float64).T
    else:
        pts = np.stack([np.array(v[k][:], dtype=np.float64) for k in ("coordx", "coordy", "coordz")], axis=1)
    hexes, blocks = [], []
    names = sorted((k for k in v if k.startswith("connect")), key=lambda k: int(k[7:]))
    for b, k in enumerate(names):
        et = v[k].elem_type.decode().upper() if hasattr(v[k], "elem_type") else ""
        if et.startswith("HEX") and v[k].shape[1] == 8:
            c = np.array(v[k][:], dtype=np.int64) - 1
            hexes.append(c)
            blocks.append(np.full(len(c), b, np.int64))
    nc.close()
    return pts, np.concatenate(hexes), np.concatenate(blocks)


def mesh_geo_hexes(geo_path):
    """Run a gmsh .geo (its own options: transfinite/recombine), mesh in 3D, keep the hexahedra.
    The block id is the gmsh volume tag. Also returns the OCC model as BREP text when the .geo used
    the OpenCASCADE factory (for the truth boolean), else None."""
    import gmsh
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(geo_path)
        gmsh.model.mesh.generate(3)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        idx = {int(t): i for i, t in enumerate(tags)}
        pts = np.array(coords).reshape(-1, 3)
        hexes, blocks, nonhex = [], [], 0
        for (_, vt) in gmsh.model.getEntities(3):
            types, _, nodes = gmsh.model.mesh.getElements(3, vt)
            for t, n in zip(types, nodes):
                if t == 5:
                    h = np.array([idx[int(x)] for x in n], np.int64).reshape(-1, 8)
                    hexes.append(h)
                    blocks.append(np.full(len(h), vt, np.int64))
                else:
                    nonhex += len(n)
        brep = None
        if gmsh.model.occ.getEntities(3):
            tmp = geo_path + ".domain.brep"
            try:
                gmsh.write(tmp)
                with open(tmp) as f:
                    brep = f.read()
                os.remove(tmp)
            except Exception:
                brep = None
        return pts, np.concatenate(hexes), np.concatenate(blocks), nonhex, brep
    finally:
        gmsh.finalize()


def compact(pts, hexes):
    used = np.unique(hexes)
    remap = -np.ones(len(pts), np.int64)
    remap[used] = np.arange(len(used))
    return pts[used], remap[hexes]


def hex_signed_volume_proxy(pts, hexes):
    """Sum of the 8 corner Jacobian determinants (its sign tells the node-order convention)."""
    P = pts[hexes]
    s = np.zeros(len(hexes))
    # corner k: edges to its three neighbours in right-handed order (VTK convention)
    for k, (a, b, c) in enumerate([(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7),
                                   (7, 5, 0), (4, 6, 1), (5, 7, 2), (6, 4, 3)]):
        s += np.einsum("ij,ij->i", np.cross(P[:, a] - P[:, k], P[:, b] - P[:, k]), P[:, c] - P[:, k])
    return s


def orient_hexes(pts, hexes):
    """Flip hexes whose corner-0 frame is left-handed (swap 1<->3, 5<->7)."""
    s = hex_signed_volume_proxy(pts, hexes)
    h = hexes.copy()
    neg = s < 0
    h[neg] = h[neg][:, [0, 3, 2, 1, 4, 7, 6, 5]]
    return h, int(neg.sum())


def mean_edge_length(pts, hexes):
    e = np.unique(np.sort(hexes[:, HEX_EDGES].reshape(-1, 2), axis=1), axis=0)
    return float(np.linalg.norm(pts[e[:, 1]] - pts[e[:, 0]], axis=1).mean())


def edge_valences(hexes):
    """(edges, number of hexes around each edge)."""
    e = np.sort(hexes[:, HEX_EDGES].reshape(-1, 2), axis=1)
    u, c = np.unique(e, axis=0, return_counts=True)
    return u, c


def boundary_quads(hexes):
    f = hexes[:, HEX_FACES].reshape(-1, 4)
    key = np.sort(f, axis=1)
    _, inv, cnt = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    return f[cnt[inv] == 1], int((cnt > 2).sum())


def mesh_stats(pts, hexes):
    """Valence and quality figures of an input mesh."""
    H = hexlib()
    sj = H.scaled_jacobian(pts, hexes)
    bq, _ = boundary_quads(hexes)
    bnodes = np.zeros(len(pts), bool)
    bnodes[bq.ravel()] = True
    edges, val = edge_valences(hexes)
    interior = ~(bnodes[edges[:, 0]] & bnodes[edges[:, 1]])
    be = np.unique(np.sort(np.concatenate([bq[:, [0, 1]], bq[:, [1, 2]], bq[:, [2, 3]], bq[:, [3, 0]]]), axis=1), axis=0)
    # boundary edges: valence 2 is regular on a flat face
    bkey = set(map(tuple, be))
    isb = np.array([tuple(x) in bkey for x in edges]) if len(edges) < 400000 else ~interior
    vi = val[~isb]
    vb = val[isb]
    # duplicate (coincident) nodes: non-conforming or unmerged block interfaces
    r = np.round(pts / max(1e-300, mean_edge_length(pts, hexes) * 1e-6)).astype(np.int64)
    _, ucnt = np.unique(r, axis=0, return_counts=True)
    return dict(n_hex=int(len(hexes)), n_nodes=int(len(pts)), h=mean_edge_length(pts, hexes),
                sj_min=float(sj.min()), sj_avg=float(sj.mean()), n_sj_lt_0_1=int((sj < 0.1).sum()),
                n_inverted=int((sj <= 0).sum()),
                interior_edge_valences={str(int(k)): int(v) for k, v in zip(*np.unique(vi, return_counts=True))},
                boundary_edge_valences={str(int(k)): int(v) for k, v in zip(*np.unique(vb, return_counts=True))},
                n_boundary_quads=int(len(bq)), coincident_node_groups=int((ucnt > 1).sum()),
                bbox=[pts.min(axis=0).tolist(), pts.max(axis=0).tolist()])


# ------------------------------------------------------------------ triangle surfaces
def read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    tris = None
    if len(data) >= 84:
        n = struct.unpack("<I", data[80:84])[0]
        if 84 + 50 * n == len(data):
            a = np.frombuffer(data[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", 9), ("a", "<u2")]), count=n)
            tris = a["v"].astype(np.float64).reshape(-1, 3, 3)
    if tris is None:
        vs = [list(map(float, ln.split()[1:4])) for ln in data.decode(errors="replace").splitlines()
              if ln.strip().startswith("vertex")]
        tris = np.array(vs, dtype=np.float64).reshape(-1, 3, 3)
    return weld(tris)


def read_obj(path):
    v, f = [], []
    with open(path, errors="replace") as fh:
        for ln in fh:
            s = ln.split()
            if not s:
                continue
            if s[0] == "v":
                v.append([float(x) for x in s[1:4]])
            elif s[0] == "f":
                ids = [int(x.split("/")[0]) for x in s[1:]]
                ids = [i - 1 if i > 0 else len(v) + i for i in ids]
                for k in range(1, len(ids) - 1):
                    f.append([ids[0], ids[k], ids[k + 1]])
    return np.array(v, np.float64), np.array(f, np.int64)


def read_off(path):
    with open(path, errors="replace") as fh:
        tok = [t for ln in fh for t in ln.split("#")[0].split()]
    assert tok[0].endswith("OFF")
    nv, nf = int(tok[1]), int(tok[2])
    i = 4
    v = np.array(tok[i:i + 3 * nv], np.float64).reshape(nv, 3)
    i += 3 * nv
    f = []
    for _ in range(nf):
        k = int(tok[i])
        ids = [int(x) for x in tok[i + 1:i + 1 + k]]
        i += 1 + k
        for j in range(1, k - 1):
            f.append([ids[0], ids[j], ids[j + 1]])
    return v, np.array(f, np.int64)


def weld(tris, tol_rel=1e-9):
    P = tris.reshape(-1, 3)
    scale = max(1e-300, float(np.ptp(P, axis=0).max()))
    key = np.round(P / (scale * tol_rel)).astype(np.int64)
    u, inv = np.unique(key, axis=0, return_inverse=True)
    inv = inv.ravel()
    pts = np.zeros((len(u), 3))
    pts[inv] = P
    return pts, inv.reshape(-1, 3)


def clean_tris(pts, tris):
    """Drop degenerate triangles (repeated vertex) and exact duplicates; compact."""
    t = tris[(tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])]
    _, first = np.unique(np.sort(t, axis=1), axis=0, return_index=True)
    t = t[np.sort(first)]
    used = np.unique(t)
    remap = -np.ones(len(pts), np.int64)
    remap[used] = np.arange(len(used))
    return pts[used], remap[t]


def surface_check(pts, tris):
    """closed (every edge in 2 triangles), consistent (every directed edge once), signed volume,
    number of connected shells."""
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    _, c = np.unique(np.sort(e, axis=1), axis=0, return_counts=True)
    _, cd = np.unique(e, axis=0, return_counts=True)
    P = pts[tris]
    vol = float(np.einsum("ij,ij->i", P[:, 0], np.cross(P[:, 1], P[:, 2])).sum() / 6.0)
    return dict(closed=bool((c == 2).all()), consistent=bool((cd == 1).all()), volume=vol,
                n_tris=int(len(tris)), n_open_edges=int((c == 1).sum()), n_nonmanifold_edges=int((c > 2).sum()))


def sharp_edges(pts, tris, angle_deg=30.0):
    """Edges whose two triangles' normals differ by more than angle_deg: (k,2) vertex ids."""
    n = np.cross(pts[tris[:, 1]] - pts[tris[:, 0]], pts[tris[:, 2]] - pts[tris[:, 0]])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    owner = np.tile(np.arange(len(tris)), 3)
    key = np.sort(e, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    key, owner = key[order], owner[order]
    same = (key[1:] == key[:-1]).all(axis=1)
    i = np.nonzero(same)[0]
    cosang = np.einsum("ij,ij->i", n[owner[i]], n[owner[i + 1]])
    sharp = cosang < np.cos(np.radians(angle_deg))
    return key[i[sharp]]


def write_stl(path, pts, tris):
    hexlib().write_stl(path, pts, tris, binary=True)
