#!/usr/bin/python3
"""Copy and convert the real-parts sources (sources.json) from git snapshots into a source folder.

usage: /usr/bin/python3 fetch_sources.py [--mirror /work/.mirror] [--out /work/realparts/src] [--only ID,..]

MIRROR holds one bare git snapshot per repository as MIRROR/<owner>+<name>/repo (what the search
tool's fetch brings). Each file is read at the commit recorded in sources.json (`git show`), so
the same bytes come back whatever the snapshot's newer history. Nothing here goes into the
repository; OUT gets

  meshes/ID.vtk   the hexahedra only (legacy VTK, ASCII), node order made right-handed
  meshes/ID.json  source, what it is, stats: hexes, h, SJ min/avg, poor hexes, valences, blocks
  meshes/ID.domain.brep  the OCC model of a .geo that used the OpenCASCADE factory (truth booleans)
  tools/ID.brep   a STEP part as one healed OCC solid (fused if it has several)   -- or --
  tools/ID.stl    a surface tool (STL/OBJ/OFF), welded, cleaned, oriented outward
  tools/ID.json   source, checks (closed, consistent, volume, bbox, triangles, sharp edges)
  index.json      what was converted and what was dropped (and why)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import rp_common as R  # noqa: E402


def git_show(mirror, repo, commit, path, dest):
    gd = os.path.join(mirror, repo.replace("/", "+"), "repo")
    data = subprocess.run(["git", "--git-dir", gd, "show", "%s:%s" % (commit, path)],
                          check=True, capture_output=True).stdout
    with open(dest, "wb") as f:
        f.write(data)
    return len(data)


def convert_mesh(src, tmp, path, outdir):
    fmt = src["format"]
    brep, nonhex = None, 0
    if fmt == "medit":
        pts, hexes, blocks = R.read_medit_hexes(path)
    elif fmt == "inp":
        pts, hexes, blocks = R.read_inp_hexes(path)
    elif fmt == "exodus":
        pts, hexes, blocks = R.read_exodus_hexes(path)
    elif fmt == "geo":
        pts, hexes, blocks, nonhex, brep = R.mesh_geo_hexes(path)
    else:
        raise ValueError("unknown mesh format " + fmt)
    pts, hexes = R.compact(pts, hexes)
    hexes, flipped = R.orient_hexes(pts, hexes)
    H = R.hexlib()
    H.write_vtk(os.path.join(outdir, src["id"] + ".vtk"), pts, hexes)
    np.save(os.path.join(outdir, src["id"] + ".blocks.npy"), blocks)
    st = R.mesh_stats(pts, hexes)
    ub, bc = np.unique(blocks, return_counts=True)
    st.update(n_blocks=int(len(ub)), block_sizes=[int(c) for c in bc], flipped_to_vtk_order=flipped,
              nonhex_dropped=int(nonhex), has_domain_brep=brep is not None)
    if brep:
        with open(os.path.join(outdir, src["id"] + ".domain.brep"), "w") as f:
            f.write(brep)
    return st


def convert_step(src, path, outdir):
    import gmsh
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        occ = gmsh.model.occ
        occ.importShapes(path)
        occ.synchronize()
        vols = gmsh.model.getEntities(3)
        if not vols:  # a shell only: sew its faces into a solid
            sl = occ.addSurfaceLoop([t for (_, t) in gmsh.model.getEntities(2)], sewing=True)
            vols = [(3, occ.addVolume([sl]))]
            occ.synchronize()
        if len(vols) > 1:
            occ.fuse(vols[:1], vols[1:])
            occ.synchronize()
        vols = gmsh.model.getEntities(3)
        if len(vols) > 1:  # disjoint solids: keep the largest (recorded in the check)
            big = max(vols, key=lambda e: occ.getMass(*e))
            occ.remove([e for e in vols if e != big], recursive=True)
            occ.synchronize()
            vols = [big]
        vol = float(sum(occ.getMass(3, t) for (_, t) in vols))
        bb = gmsh.model.getBoundingBox(-1, -1)
        out = os.path.join(outdir, src["id"] + ".brep")
        gmsh.write(out)
        # a check tessellation: closed and outward
        diag = float(np.linalg.norm(np.subtract(bb[3:], bb[:3])))
        gmsh.option.setNumber("Mesh.MeshSizeMax", diag / 40)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 24)
        gmsh.model.mesh.generate(2)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        idx = {int(t): i for i, t in enumerate(tags)}
        pts = np.array(coords).reshape(-1, 3)
        tris = []
        for (_, s) in gmsh.model.getEntities(2):
            types, _, nodes = gmsh.model.mesh.getElements(2, s)
            for t, n in zip(types, nodes):
                if t == 2:
                    tris.append(np.array([idx[int(x)] for x in n], np.int64).reshape(-1, 3))
        pts, tris = R.clean_tris(pts, np.concatenate(tris))
        tris = R.hexlib().orient_tris_outward(pts, tris)
        chk = R.surface_check(pts, tris)
        chk.update(kind="brep", n_volumes=len(vols), occ_volume=vol, bbox=[list(bb[:3]), list(bb[3:])],
                   n_faces=len(gmsh.model.getEntities(2)), n_curves=len(gmsh.model.getEntities(1)),
                   n_sharp_edges_check_tess=int(len(R.sharp_edges(pts, tris))))
        return chk
    finally:
        gmsh.finalize()


def convert_surface(src, path, outdir):
    fmt = src["format"]
    if fmt == "stl":
        pts, tris = R.read_stl(path)
    elif fmt == "obj":
        pts, tris = R.read_obj(path)
        pts, tris = R.weld(pts[tris])
    elif fmt == "off":
        pts, tris = R.read_off(path)
        pts, tris = R.weld(pts[tris])
    else:
        raise ValueError("unknown surface format " + fmt)
    pts, tris = R.clean_tris(pts, tris)
    chk0 = R.surface_check(pts, tris)
    if chk0["closed"]:
        tris = R.hexlib().orient_tris_outward(pts, tris)
    chk = R.surface_check(pts, tris)
    chk.update(kind="stl", bbox=[pts.min(axis=0).tolist(), pts.max(axis=0).tolist()],
               n_sharp_edges=int(len(R.sharp_edges(pts, tris))), consistent_as_given=chk0["consistent"])
    if chk["closed"] and chk["consistent"] and chk["volume"] > 0:
        R.write_stl(os.path.join(outdir, src["id"] + ".stl"), pts, tris)
    return chk


def convert_one(mirror, kind, src, od, rpath):
    with tempfile.TemporaryDirectory() as tmp:
        rec = dict(src)
        try:
            path = os.path.join(tmp, os.path.basename(src["path"]))
            rec["bytes"] = git_show(mirror, src["repo"], src["commit"], src["path"], path)
            for extra in src.get("extra", []):
                git_show(mirror, src["repo"], src["commit"], extra, os.path.join(tmp, os.path.basename(extra)))
            if kind == "meshes":
                rec["stats"] = convert_mesh(src, tmp, path, od)
                rec["ok"] = rec["stats"]["n_hex"] > 0
            elif src["format"] == "step":
                rec["check"] = convert_step(src, path, od)
                c = rec["check"]
                rec["ok"] = c["closed"] and c["consistent"]
            else:
                rec["check"] = convert_surface(src, path, od)
                c = rec["check"]
                rec["ok"] = c["closed"] and c["consistent"] and c["volume"] > 0
            if not rec["ok"] and kind == "tools":
                rec["dropped"] = "not a closed consistently oriented surface (%d open, %d non-manifold edges)" % (
                    c["n_open_edges"], c["n_nonmanifold_edges"])
        except Exception as e:  # noqa: BLE001 - record and go on
            rec["ok"] = False
            rec["dropped"] = "%s: %s" % (type(e).__name__, e)
    with open(rpath, "w") as f:
        json.dump(rec, f, indent=1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mirror", default="/work/.mirror")
    ap.add_argument("--out", default="/work/realparts/src")
    ap.add_argument("--only")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    a = ap.parse_args()
    with open(os.path.join(HERE, "sources.json")) as f:
        S = json.load(f)
    only = set(a.only.split(",")) if a.only else None
    md, td = os.path.join(a.out, "meshes"), os.path.join(a.out, "tools")
    os.makedirs(md, exist_ok=True)
    os.makedirs(td, exist_ok=True)
    ipath = os.path.join(a.out, "index.json")
    index = json.load(open(ipath)) if os.path.exists(ipath) else dict(meshes={}, tools={})
    for kind, items, od in (("meshes", S["meshes"], md), ("tools", S["tools"], td)):
        for src in items:
            if only and src["id"] not in only:
                continue
            rpath = os.path.join(od, src["id"] + ".json")
            if a.child:
                if src["id"] == a.child:
                    convert_one(a.mirror, kind, src, od, rpath)
                continue
            # each conversion in its own process: gmsh can crash on a STEP file
            try:
                rc = subprocess.run([sys.executable, os.path.abspath(__file__), "--mirror", a.mirror, "--out", a.out,
                                     "--child", src["id"]], capture_output=True, timeout=300).returncode
                why = "converter died (exit %d)" % rc
            except subprocess.TimeoutExpired:
                rc, why = -1, "converter took more than 300 s"
            if rc != 0:
                rec = dict(src, ok=False, dropped=why)
                with open(rpath, "w") as f:
                    json.dump(rec, f, indent=1)
            with open(rpath) as f:
                rec = json.load(f)
            index[kind][src["id"]] = dict(ok=rec["ok"], dropped=rec.get("dropped"))
            s = rec.get("stats") or rec.get("check") or {}
            print("%-6s %-22s %s %s" % ("mesh" if kind == "meshes" else "tool", src["id"],
                                       "ok  " if rec["ok"] else "DROP", rec.get("dropped") or
                                       ", ".join("%s=%s" % (k, s[k]) for k in ("n_hex", "h", "sj_min", "n_blocks", "closed",
                                                                              "n_tris", "n_volumes") if k in s)), flush=True)
    if a.child:
        return
    with open(ipath, "w") as f:
        json.dump(index, f, indent=1)


if __name__ == "__main__":
    main()
