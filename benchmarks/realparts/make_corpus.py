#!/usr/bin/python3
"""Pair the real-parts meshes and tools (fetch_sources.py output) into evaluator cases.

usage: /usr/bin/python3 make_corpus.py [--src /work/realparts/src] [--out /work/realparts/corpus]
                                       [--only NAME,..] [--list]

Every pair in PAIRS is a case folder in the evaluator's format (../shared/eval/README.md):
mesh.vtk, tool.stl, case.json and, where the tool and the mesh domain are both OCC solids,
truth/ (boundary.stl, features.json, solid.brep) made by the OCC boolean domain - tool with the
evaluator's own gen_cases.build_truth. Without an OCC domain (polycube meshes, STL tools) there
is no truth/ and judge.py measures the cut against the tool surface; case.json then says
"judge": "tool".

Placement (everything drawn from random.Random("realparts:<name>:<attempt>")):
  the tool is scaled so its bounding-box diagonal is `size` h (h = mean edge length of the mesh;
  a part's holes, fins and fillets then come out from well below 1 h to ~10 h), turned by a
  uniformly random rotation, and its centre put
    corner   near a corner of the mesh (the boundary node farthest along a random diagonal),
    side     on a side (the boundary node farthest along a random direction), about half inside,
    pocket   the same but pushed in: a pocket open on one side, several cells deep,
    through  at the middle of the mesh, large enough to come out on two sides,
    reenter  mostly outside, large: the tool leaves the mesh and comes back into it (from the
             20th attempt on, closer to the mesh).
  A draw is rejected (next attempt) unless 5-95 % of the tool's surface is outside the mesh (a cut,
  not a void, and touching), at most 60 % of the hex centroids are inside the tool, and either
  >= 0.3 % are or >= 10 % of the tool's surface is inside (a thin tool may hold no centroid).
"""
import argparse
import json
import math
import os
import random
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import rp_common as R  # noqa: E402

H = R.hexlib()
sys.path.insert(0, R.eval_dir())
import gen_cases as G  # noqa: E402

# name, mesh, tool, mode, size (tool bbox diagonal in h), classes it stands for
PAIRS = [
    ("ellipsoid_wrenchnut_side", "ellipsoid_polycube", "wrenchnut", "side", 14, "curved,valence,features"),
    ("ellipsoid_zylkopf_corner", "ellipsoid_polycube", "zylkopf", "side", 16, "curved,valence,small_features"),
    ("ellipsoid_hinge_reenter", "ellipsoid_polycube", "hinge", "reenter", 40, "curved,valence,reenter"),
    ("ellipsoid_cubespikes_pocket", "ellipsoid_polycube", "cubespikes", "pocket", 14, "curved,small_features"),
    ("rockerarm_angled_side", "rockerarm_polycube", "angled_block", "side", 16, "curved,valence,concave"),
    ("rockerarm_lever_through", "rockerarm_polycube", "lever", "through", 40, "curved,valence,reenter"),
    ("rockerarm_t20_corner", "rockerarm_polycube", "t20_bracket", "corner", 14, "curved,valence,features"),
    ("rockerarm_cms_pocket", "rockerarm_polycube", "cube_minus_sphere", "pocket", 12, "curved,concave"),
    ("hueeber1_partstep_corner", "hueeber1_plates", "part_step", "corner", 20, "multiblock,thin,features"),
    ("hueeber1_zylkopf_side", "hueeber1_plates", "zylkopf", "side", 24, "multiblock,thin,small_features"),
    ("hueeber1_torus_reenter", "hueeber1_plates", "torus_obj", "reenter", 30, "multiblock,thin,reenter"),
    ("ball_wrenchnut_side", "ball_c3d8", "wrenchnut", "side", 8, "curved,valence,poor,small_features"),
    ("ball_lever_through", "ball_c3d8", "lever", "through", 14, "curved,valence,reenter"),
    ("ball_three_holes_pocket", "ball_c3d8", "three_holes", "pocket", 7, "curved,valence,concave"),
    ("induction2_angled_corner", "induction2_c3d8", "angled_block", "corner", 10, "multiblock,concave"),
    ("induction2_object_side", "induction2_c3d8", "object_swirl", "side", 10, "multiblock,features"),
    ("exomerge_partstep_side", "exomerge_5block", "part_step", "side", 10, "multiblock,features"),
    ("exomerge_wrench_reenter", "exomerge_5block", "wrenchnut", "reenter", 30, "multiblock,reenter"),
    ("exomerge_zylkopf_corner", "exomerge_5block", "zylkopf", "corner", 12, "multiblock,small_features"),
    ("exomerge_t13_pocket", "exomerge_5block", "t13_part", "pocket", 8, "multiblock,features"),
    ("ioss8_cms_corner", "ioss_8block", "cube_minus_sphere", "corner", 4, "multiblock,concave,small_features"),
    ("sphere_hexa_angled_side", "gmsh_sphere_hexa", "angled_block", "side", 14, "curved,valence,concave"),
    ("sphere_hexa_hinge_reenter", "gmsh_sphere_hexa", "hinge", "reenter", 34, "curved,valence,reenter"),
    ("sphere_hexa_zylkopf_pocket", "gmsh_sphere_hexa", "zylkopf", "pocket", 12, "curved,valence,small_features"),
    ("sphere_cube_t20_corner", "gmsh_sphere_in_cube", "t20_bracket", "corner", 14, "multiblock,valence,features"),
    ("sphere_cube_hinge_through", "gmsh_sphere_in_cube", "hinge", "through", 30, "multiblock,curved,reenter"),
    ("sphere_cube_lever_side", "gmsh_sphere_in_cube", "lever", "side", 16, "multiblock,valence,features"),
    ("rod_wrenchnut_side", "gmsh_rod_multibloc", "wrenchnut", "side", 18, "multiblock,curved,valence"),
    ("rod_t20_corner", "gmsh_rod_multibloc", "t20_bracket", "corner", 14, "multiblock,curved"),
    ("rod_partstep_through", "gmsh_rod_multibloc", "part_step", "through", 40, "multiblock,curved,reenter"),
    ("tubes_angled_side", "gmsh_tubes_fullhex", "angled_block", "side", 10, "poor,curved,multiblock,concave"),
    ("tubes_zylkopf_corner", "gmsh_tubes_fullhex", "zylkopf", "corner", 12, "poor,curved,small_features"),
    ("tubes_hinge_reenter", "gmsh_tubes_fullhex", "hinge", "reenter", 30, "poor,curved,reenter"),
    ("tubes_cubespikes_side", "gmsh_tubes_fullhex", "cubespikes", "side", 10, "poor,curved,small_features"),
    ("tubes_partstep_pocket", "gmsh_tubes_fullhex", "part_step", "pocket", 12, "poor,curved,small_features"),
    ("hueeber1_pump_side", "hueeber1_plates", "pump_carter", "side", 22, "multiblock,thin,small_features"),
    ("rockerarm_pump_side", "rockerarm_polycube", "pump_carter", "side", 18, "curved,valence,small_features"),
    ("ellipsoid_cylinder_through", "ellipsoid_polycube", "cylinder_brep", "through", 24, "curved,valence,control"),
    ("exomerge_cylinder_side", "exomerge_5block", "cylinder_brep", "side", 8, "multiblock,control"),
]

# OCC domains of the meshes that have one (box and block domains are found from the mesh)
ANALYTIC_DOMAINS = {
    "gmsh_sphere_hexa": ("sphere", [0, 0, 0], math.sqrt(3.0)),
    "gmsh_sphere_in_cube": ("box_minus_sphere", [-2, -2, -2, 2, 2, 2], [0, 0, 0], 0.5 * math.sqrt(3.0)),
    "ball_c3d8": ("sphere", [0, 0, 0], 20.0),
}


def rotation(rng):
    q = np.array([rng.gauss(0, 1) for _ in range(4)])
    q /= np.linalg.norm(q)
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def rot_axis_angle(Rm):
    ang = math.acos(max(-1.0, min(1.0, (np.trace(Rm) - 1) / 2)))
    if ang < 1e-12:
        return [0, 0, 1], 0.0
    ax = np.array([Rm[2, 1] - Rm[1, 2], Rm[0, 2] - Rm[2, 0], Rm[1, 0] - Rm[0, 1]])
    if np.linalg.norm(ax) < 1e-9:  # ang ~ pi
        w, V = np.linalg.eigh(Rm + Rm.T)
        ax = V[:, -1]
    return (ax / np.linalg.norm(ax)).tolist(), ang


class Mesh:
    def __init__(self, src, mid):
        self.id = mid
        self.path = os.path.join(src, "meshes", mid + ".vtk")
        self.meta = json.load(open(os.path.join(src, "meshes", mid + ".json")))
        self.pts, self.hexes, _ = H.read_hex_mesh(self.path)
        self.blocks = np.load(os.path.join(src, "meshes", mid + ".blocks.npy"))
        self.h = R.mean_edge_length(self.pts, self.hexes)
        bq, _ = R.boundary_quads(self.hexes)
        self.bquads = bq
        self.bnodes = np.unique(bq)
        self.centroids = self.pts[self.hexes].mean(axis=1)
        self.volume = float(H.hex_volumes(self.pts, self.hexes).sum())
        tris = np.concatenate([bq[:, [0, 1, 2]], bq[:, [0, 2, 3]]])
        self.bpd = H.tri_polydata(self.pts, tris)
        self.sj_min = float(self.meta["stats"]["sj_min"])
        self.domain = self._domain(src)

    def _domain(self, src):
        """An OCC builder of the mesh domain, or None."""
        brep = os.path.join(src, "meshes", self.id + ".domain.brep")
        if os.path.exists(brep):
            def b(occ):
                e = occ.importShapes(brep)
                v = [x for x in e if x[0] == 3]
                if len(v) > 1:
                    v, _ = occ.fuse(v[:1], v[1:])
                return v
            return ("brep", b)
        if self.id in ANALYTIC_DOMAINS:
            d = ANALYTIC_DOMAINS[self.id]
            if d[0] == "sphere":
                return ("sphere", lambda occ: [(3, occ.addSphere(*d[1], d[2]))])
            if d[0] == "box_minus_sphere":
                def b(occ):
                    lo, hi = d[1][:3], d[1][3:]
                    bx = occ.addBox(*lo, *(np.subtract(hi, lo)))
                    sp = occ.addSphere(*d[2], d[3])
                    out, _ = occ.cut([(3, bx)], [(3, sp)])
                    return out
                return ("box_minus_sphere", b)
        lo, hi = self.pts.min(axis=0), self.pts.max(axis=0)
        if abs(np.prod(hi - lo) - self.volume) <= 1e-6 * self.volume:
            return ("box", G.box_builder(*lo, *hi))
        return None


class Tool:
    def __init__(self, src, tid):
        self.id = tid
        self.meta = json.load(open(os.path.join(src, "tools", tid + ".json")))
        self.brep = os.path.join(src, "tools", tid + ".brep")
        if not os.path.exists(self.brep):
            self.brep = None
            pd = H.read_stl_polydata(os.path.join(src, "tools", tid + ".stl"))
            self.pts, self.tris = H.polydata_to_numpy(pd)
            bb = [self.pts.min(axis=0), self.pts.max(axis=0)]
        else:
            bb = [np.array(x) for x in self.meta["check"]["bbox"]]
            self.pts, self.tris = self._coarse()
        self.center = 0.5 * (bb[0] + bb[1])
        self.diag = float(np.linalg.norm(bb[1] - bb[0]))

    def _coarse(self):
        """A coarse tessellation in the part's own frame, for the placement checks."""
        gmsh = G._gmsh()
        gmsh.clear()
        gmsh.model.add("coarse")
        gmsh.model.occ.importShapes(self.brep)
        gmsh.model.occ.synchronize()
        bb = gmsh.model.getBoundingBox(-1, -1)
        G._set_mesh_size(gmsh, float(np.linalg.norm(np.subtract(bb[3:], bb[:3]))) / 50, 16)
        gmsh.model.mesh.generate(2)
        return G._surface_triangles(gmsh)

    def placed_coarse(self, s, Rm, t):
        return (self.pts - self.center) @ (s * Rm.T) + t, self.tris

    def builder(self, s, Rm, t):
        """OCC builder of the placed tool: x -> Rm s (x - c) + t."""
        ax, ang = rot_axis_angle(Rm)
        c = self.center

        def b(occ):
            e = occ.importShapes(self.brep)
            v = [x for x in e if x[0] == 3]
            occ.translate(v, -c[0], -c[1], -c[2])
            occ.dilate(v, 0, 0, 0, s, s, s)
            if ang:
                occ.rotate(v, 0, 0, 0, ax[0], ax[1], ax[2], ang)
            occ.translate(v, t[0], t[1], t[2])
            return v
        return b

    def placed_surface(self, s, Rm, t, h, path):
        if self.brep:
            return tessellate(self.builder(s, Rm, t), h, path)
        P = (self.pts - self.center) @ (s * Rm.T) + t
        H.write_stl(path, P, self.tris, binary=True)
        return P, self.tris


N_CURV = 48  # elements per 2 pi on curved faces: chordal error 0.0021 r (0.01 h at r = 5 h)
RCURV_TRUTH = (N_CURV / math.pi) ** 2 * 0.005  # the radius (in h) for which gen_cases picks N_CURV


def tessellate(builder, h, path):
    """The placed part as a closed outward STL: triangles of at most 1.5 h, at least 0.05 h, and
    N_CURV per turn on curved faces (a part's many small fillets would otherwise cost 10^5 tris)."""
    gmsh = G._gmsh()
    gmsh.clear()
    gmsh.model.add("tool")
    builder(gmsh.model.occ)
    gmsh.model.occ.synchronize()
    G._set_mesh_size(gmsh, 1.5 * h, N_CURV)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.05 * h)
    gmsh.model.mesh.generate(2)
    pts, tris = G._surface_triangles(gmsh)
    tris = H.orient_tris_outward(pts, tris)
    closed, consistent = H.tri_closed_manifold(tris)
    if not (closed and consistent):
        raise RuntimeError("tool tessellation not closed/consistent")
    H.write_stl(path, pts, tris, binary=True)
    return pts, tris


def place(rng, mesh, tool, mode, size, attempt=0):
    """(scale, rotation, translation, notes) of one draw."""
    h = mesh.h
    s = size * h / tool.diag
    Rt = 0.5 * size * h  # placed tool's half diagonal
    Rm = rotation(rng)
    c0 = mesh.centroids.mean(axis=0)
    B = mesh.pts[mesh.bnodes]
    if mode == "corner":
        d = np.array([rng.choice((-1.0, 1.0)) for _ in range(3)]) / math.sqrt(3.0)
        anchor = B[np.argmax((B - c0) @ d)]
        t = anchor + d * Rt * rng.uniform(-0.1, 0.35)
    elif mode in ("side", "pocket", "reenter"):
        d = np.array([rng.gauss(0, 1) for _ in range(3)])
        d /= np.linalg.norm(d)
        anchor = B[np.argmax((B - c0) @ d)]
        u = dict(side=rng.uniform(-0.15, 0.25), pocket=rng.uniform(-0.55, -0.3), reenter=rng.uniform(0.45, 0.7))[mode]
        if mode == "reenter" and attempt >= 20:  # 20 draws missed the mesh: come closer
            u = rng.uniform(0.1, 0.4)
        t = anchor + d * Rt * u
    elif mode == "through":
        k = rng.randrange(len(mesh.centroids))
        near = np.argsort(np.linalg.norm(mesh.centroids - c0, axis=1))[: max(1, len(mesh.centroids) // 20)]
        t = mesh.centroids[near[k % len(near)]]
    else:
        raise ValueError(mode)
    return s, Rm, np.asarray(t, float)


def build_case(out, name, mesh, tool, mode, size, classes, max_attempts=40):
    d = os.path.join(out, name)
    os.makedirs(d, exist_ok=True)
    h = mesh.h
    tstl = os.path.join(d, "tool.stl")
    for attempt in range(max_attempts):
        rng = random.Random("realparts:%s:%d" % (name, attempt))
        grow = 1.0 + 0.03 * attempt if mode in ("through", "reenter") else 1.0
        shrink = 1.0 / (1.0 + 0.05 * attempt) if mode not in ("through", "reenter") else 1.0
        s, Rm, t = place(rng, mesh, tool, mode, size * grow * shrink, attempt)
        cp, ct = tool.placed_coarse(s, Rm, t)
        frac = float(H.points_inside(H.tri_polydata(cp, ct), mesh.centroids).mean())
        out_frac = float((~H.points_inside(mesh.bpd, cp)).mean())
        # a cut (part of the tool outside), touching the mesh, leaving most of it
        if frac <= 0.6 and 0.05 <= out_frac <= 0.95 and (frac >= 0.003 or out_frac <= 0.9):
            break
    else:
        raise RuntimeError("%s: no acceptable placement in %d attempts (last: %.3f removed, %.3f outside)" % (
            name, max_attempts, frac, out_frac))
    tp, tt = tool.placed_surface(s, Rm, t, h, tstl)
    tpd = H.tri_polydata(tp, tt)
    frac = float(H.points_inside(tpd, mesh.centroids).mean())
    out_frac = float((~H.points_inside(mesh.bpd, tp)).mean())
    H.write_vtk(os.path.join(d, "mesh.vtk"), mesh.pts, mesh.hexes)
    chk = R.surface_check(tp, tt)
    sharp = R.sharp_edges(tp, tt)
    cj = dict(name=name, description="%s (%s) cut by %s (%s), %s, tool %.1f h" % (
        mesh.id, mesh.meta["what"], tool.id, tool.meta["what"], mode, size),
        h=h, n_hex_input=int(len(mesh.hexes)), n_nodes_input=int(len(mesh.pts)),
        input_volume=mesh.volume, input_sj_min=mesh.sj_min, expect_error=False,
        mesh_source=dict(id=mesh.id, repo=mesh.meta["repo"], path=mesh.meta["path"], commit=mesh.meta["commit"],
                         licence=mesh.meta["licence"]),
        tool_source=dict(id=tool.id, repo=tool.meta["repo"], path=tool.meta["path"], commit=tool.meta["commit"],
                         licence=tool.meta["licence"]),
        mode=mode, size_h=size, classes=classes.split(","), attempt=attempt,
        placement=dict(scale=s, rotation=Rm.tolist(), translation=t.tolist(), tool_center=tool.center.tolist()),
        removed_centroid_frac=frac, tool_outside_frac=out_frac, tool_triangles=int(len(tt)),
        tool_sharp_edges=int(len(sharp)), tool_closed=chk["closed"] and chk["consistent"],
        n_blocks=int(len(np.unique(mesh.blocks))))
    p = dict(G.DEFAULT_PASS)
    # poor input hexes are kept as they are: the least SJ may not go below the input's
    p["sj_min"] = min(p["sj_min"], mesh.sj_min - 1e-9)
    cj["judge"] = "tool"
    cj["truth_volume"] = None
    if tool.brep and mesh.domain:
        try:
            vol, feats = G.build_truth(d, mesh.domain[1], tool.builder(s, Rm, t), h, RCURV_TRUTH * h, tpd)
        except Exception as e:  # noqa: BLE001
            vol, feats = None, None
            cj["truth_error"] = "%s: %s" % (type(e).__name__, e)
        if vol:
            dom_vol = _occ_volume(mesh.domain[1])
            cj.update(judge="eval", truth_volume=vol, domain=mesh.domain[0], domain_volume=dom_vol,
                      n_feature_curves=len(feats["curves"]), n_feature_points=len(feats["points"]))
            # a faceted curved domain has a volume error of its own before any cut
            p["vol_rel_err"] = p["vol_rel_err"] + abs(mesh.volume - dom_vol) / vol
    if cj["judge"] == "tool" and os.path.isdir(os.path.join(d, "truth")):
        import shutil
        shutil.rmtree(os.path.join(d, "truth"))
    cj["pass"] = p
    with open(os.path.join(d, "case.json"), "w") as f:
        json.dump(cj, f, indent=1)
    return cj


def _occ_volume(builder):
    gmsh = G._gmsh()
    gmsh.clear()
    gmsh.model.add("dom")
    v = builder(gmsh.model.occ)
    gmsh.model.occ.synchronize()
    return float(sum(gmsh.model.occ.getMass(3, t) for (_, t) in v))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--src", default="/work/realparts/src")
    ap.add_argument("--out", default="/work/realparts/corpus")
    ap.add_argument("--only")
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args()
    if a.list:
        for p in PAIRS:
            print("%-30s %-20s %-18s %-8s %4.0f h  %s" % p)
        return
    only = set(a.only.split(",")) if a.only else None
    os.makedirs(a.out, exist_ok=True)
    meshes, tools, n_ok = {}, {}, 0
    for name, mid, tid, mode, size, classes in PAIRS:
        if only and name not in only:
            continue
        t0 = time.time()
        try:
            if mid not in meshes:
                meshes[mid] = Mesh(a.src, mid)
            if tid not in tools:
                tools[tid] = Tool(a.src, tid)
            cj = build_case(a.out, name, meshes[mid], tools[tid], mode, size, classes)
            n_ok += 1
            print("%-30s %6d hex  h=%-9.4g %-8s removed %5.1f%%  tool %6d tris  judge=%-5s curves=%s  %.0fs%s" % (
                name, cj["n_hex_input"], cj["h"], mode, 100 * cj["removed_centroid_frac"], cj["tool_triangles"],
                cj["judge"], cj.get("n_feature_curves", "-"), time.time() - t0,
                ("  (" + cj["truth_error"] + ")") if "truth_error" in cj else ""), flush=True)
        except Exception as e:  # noqa: BLE001
            print("%-30s FAILED: %s: %s" % (name, type(e).__name__, e), flush=True)
    print("%d cases written to %s" % (n_ok, a.out))


if __name__ == "__main__":
    main()
