#!/usr/bin/python3
"""Judge a hexcut output against the TOOL SURFACE (for cases without an OCC truth).

usage: /usr/bin/python3 judge.py CASE_DIR OUTPUT.vtk [--json OUT.json] [--time SECONDS]

CASE_DIR holds mesh.vtk (the input), tool.stl and case.json (h, pass thresholds). Distances are
in h = case.json h. Metrics:

  n_hex, all_hex, degenerate      every cell a hex with 8 distinct nodes, no zero-length edge
  sj_min, sj_avg, inverted        Verdict's HexScaledJacobian (vtkMeshQuality); inverted = SJ <= 0
  closed_boundary, faces_gt2      boundary quads (used by one hex) form a closed 2-manifold
  inside_tool                     output hex centroids inside tool.stl
  surf_out2tool_max/mean          output boundary nodes (and the centres of their quads) that
                                  are off the input boundary (> 0.05 h from it) lie on the tool
  surf_tool2out_max/mean          tool surface samples inside the input mesh, deeper than
                                  0.05 h, to the output boundary: a tool region not cut shows
  surf_max                        the larger of the two maxima
  curves_max/mean, curves_n       the tool's sharp edges (dihedral > 30 deg) inside the input
                                  mesh, sampled every 0.1 h, to the nearest output boundary edge
  vol_out, vol_expected_est       output volume; input volume minus the tool's share of it,
  vol_rel_change_err_est          estimated from 27 points per input hex (informational)

Verdict PASS iff all hex, no degenerate or inverted hex, sj_min >= pass.sj_min, closed boundary,
no face in > 2 hexes, inside_tool == 0, surf_max <= pass.surf_max and curves_max <=
pass.d_edges_max (0.1 h each by default). Last line: PASS NAME or FAIL NAME: reasons. Exit 0/1,
2 when the judging itself failed.
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import rp_common as R  # noqa: E402


def _segments_polydata(H, pts, segs):
    return H.line_polydata(pts, segs)


def sample_segments(P, segs, spacing):
    out = []
    for a, b in segs:
        L = np.linalg.norm(P[b] - P[a])
        n = max(1, int(np.ceil(L / spacing)))
        t = np.linspace(0.0, 1.0, n + 1)[:, None]
        out.append(P[a] * (1 - t) + P[b] * t)
    return np.concatenate(out) if out else np.zeros((0, 3))


def judge(case_dir, out_path):
    H = R.hexlib()
    case = json.load(open(os.path.join(case_dir, "case.json")))
    h = float(case["h"])
    thr = dict(sj_min=0.2, surf_max=0.1, d_edges_max=0.1)
    thr.update(case.get("pass", {}))
    M = dict(case=case["name"], h=h)
    reasons = []
    pts, hexes, info = H.read_hex_mesh(out_path)
    M.update(n_hex=int(len(hexes)), all_hex=bool(info["all_hex"]))
    if not info["all_hex"]:
        reasons.append("not all-hex")
    if len(hexes) == 0:
        return M, reasons + ["no hexahedra"]
    srt = np.sort(hexes, axis=1)
    rep = (srt[:, 1:] == srt[:, :-1]).any(axis=1)
    hx = pts[hexes]
    zero = np.zeros(len(hexes), bool)
    for a, b in R.HEX_EDGES:
        zero |= np.linalg.norm(hx[:, b] - hx[:, a], axis=1) <= 1e-12 * h
    M["degenerate"] = int((rep | zero).sum())
    if M["degenerate"]:
        reasons.append("%d degenerate hexes" % M["degenerate"])
    sj = H.scaled_jacobian(pts, hexes)
    sj = np.where(rep | zero, -1.0, np.minimum(sj, 1.0))
    M.update(sj_min=float(sj.min()), sj_avg=float(sj.mean()), inverted=int((sj <= 0).sum()),
             sj_lt_0_2=int((sj < 0.2).sum()))
    if M["inverted"]:
        reasons.append("%d inverted hexes" % M["inverted"])
    if M["sj_min"] < thr["sj_min"]:
        reasons.append("sj_min %.3f < %.3g" % (M["sj_min"], thr["sj_min"]))

    bq, gt2 = R.boundary_quads(hexes)
    e = np.concatenate([bq[:, [0, 1]], bq[:, [1, 2]], bq[:, [2, 3]], bq[:, [3, 0]]])
    _, ec = np.unique(np.sort(e, axis=1), axis=0, return_counts=True)
    M.update(faces_gt2=gt2, bedges_not2=int((ec != 2).sum()), closed_boundary=bool(len(bq) and (ec == 2).all()))
    if gt2:
        reasons.append("%d faces in > 2 hexes" % gt2)
    if not M["closed_boundary"]:
        reasons.append("boundary not closed (%d edges not in 2 quads)" % M["bedges_not2"])

    tpd = H.read_stl_polydata(os.path.join(case_dir, "tool.stl"))
    tp, tt = H.polydata_to_numpy(tpd)
    cen = hx.mean(axis=1)
    M["inside_tool"] = int(H.points_inside(tpd, cen).sum())
    if M["inside_tool"]:
        reasons.append("%d hexes inside the tool" % M["inside_tool"])

    # input boundary
    ip, ih, _ = H.read_hex_mesh(os.path.join(case_dir, "mesh.vtk"))
    ibq, _ = R.boundary_quads(ih)
    ipd = H.tri_polydata(ip, np.concatenate([ibq[:, [0, 1, 2]], ibq[:, [0, 2, 3]]]))

    bn = np.unique(bq)
    d_in = np.full(len(pts), np.inf)
    d_in[bn] = H.distance_to_surface(ipd, pts[bn]) / h
    toolside = np.zeros(len(pts), bool)
    toolside[bn] = d_in[bn] > 0.05
    fq = bq[toolside[bq].all(axis=1)]
    samp = np.concatenate([pts[toolside], pts[fq].mean(axis=1)]) if len(fq) else pts[toolside]
    d1 = H.distance_to_surface(tpd, samp) / h if len(samp) else np.zeros(0)
    M.update(n_toolside_nodes=int(toolside.sum()),
             surf_out2tool_max=float(d1.max()) if len(d1) else 0.0, surf_out2tool_mean=float(d1.mean()) if len(d1) else 0.0)

    opd = H.tri_polydata(pts, np.concatenate([bq[:, [0, 1, 2]], bq[:, [0, 2, 3]]]))
    ts = np.concatenate([tp, tp[tt].mean(axis=1)])
    deep = H.points_inside(ipd, ts)
    deep[deep] = H.distance_to_surface(ipd, ts[deep]) / h > 0.05
    d2 = H.distance_to_surface(opd, ts[deep]) / h if deep.any() else np.zeros(0)
    M.update(n_tool_samples_inside=int(deep.sum()),
             surf_tool2out_max=float(d2.max()) if len(d2) else 0.0, surf_tool2out_mean=float(d2.mean()) if len(d2) else 0.0)
    M["surf_max"] = max(M["surf_out2tool_max"], M["surf_tool2out_max"])
    if M["surf_max"] > thr["surf_max"]:
        reasons.append("surf_max %.3fh > %.3gh" % (M["surf_max"], thr["surf_max"]))

    sh = R.sharp_edges(tp, tt)
    cs = sample_segments(tp, sh, 0.1 * h)
    if len(cs):
        cs = cs[H.points_inside(ipd, cs)]
    M["curves_n_samples"] = int(len(cs))
    M["tool_sharp_edges"] = int(len(sh))
    if len(cs):
        be = np.unique(np.sort(e, axis=1), axis=0)
        dc = H.distance_to_cells(H.line_polydata(pts, be), cs) / h
        M.update(curves_max=float(dc.max()), curves_mean=float(dc.mean()),
                 curves_matched_frac=float((dc <= thr["d_edges_max"]).mean()))
        if M["curves_max"] > thr["d_edges_max"]:
            reasons.append("curves_max %.3fh > %.3gh" % (M["curves_max"], thr["d_edges_max"]))
    else:
        M.update(curves_max=0.0, curves_mean=0.0, curves_matched_frac=1.0)

    vols = H.hex_volumes(pts, hexes)
    M["vol_out"] = float(vols.sum())
    ivol = H.hex_volumes(ip, ih)
    g = np.array([1, 3, 5]) / 6.0
    W = []
    for u in g:
        for v in g:
            for w in g:
                W.append([(1 - u) * (1 - v) * (1 - w), u * (1 - v) * (1 - w), u * v * (1 - w), (1 - u) * v * (1 - w),
                          (1 - u) * (1 - v) * w, u * (1 - v) * w, u * v * w, (1 - u) * v * w])
    W = np.array(W)
    ihx = ip[ih]
    q = np.einsum("pk,hkd->hpd", W, ihx).reshape(-1, 3)
    ins = H.points_inside(tpd, q).reshape(len(ih), -1).mean(axis=1)
    removed = float((ins * ivol).sum())
    M["vol_input"] = float(ivol.sum())
    M["vol_expected_est"] = M["vol_input"] - removed
    M["vol_rel_change_err_est"] = abs(M["vol_out"] - M["vol_expected_est"]) / M["vol_input"]
    return M, reasons


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--json")
    ap.add_argument("--time", type=float)
    a = ap.parse_args()
    name = os.path.basename(os.path.normpath(a.case))
    try:
        M, reasons = judge(a.case, a.out)
    except Exception as e:  # noqa: BLE001
        print("FAIL %s: judging failed: %s: %s" % (name, type(e).__name__, e))
        sys.exit(2)
    if a.time is not None:
        M["time_s"] = a.time
    M["pass"] = not reasons
    M["reasons"] = reasons
    for k in ("n_hex", "sj_min", "sj_avg", "inverted", "closed_boundary", "inside_tool", "surf_out2tool_max",
              "surf_tool2out_max", "curves_max", "curves_matched_frac", "vol_rel_change_err_est"):
        v = M.get(k)
        print("%-24s %s" % (k, ("%.4f" % v) if isinstance(v, float) else v))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(M, f, indent=1)
    print(("PASS %s" % name) if not reasons else ("FAIL %s: %s" % (name, "; ".join(reasons))))
    sys.exit(0 if not reasons else 1)


if __name__ == "__main__":
    main()
