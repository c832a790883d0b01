#!/usr/bin/python3
"""Judge one hexcut run of a real-parts case, or print the table of a whole run.

usage: /usr/bin/python3 verdict.py case CASE_DIR OUT_DIR RC SECONDS   -> OUT_DIR/NAME.result.json, one line
       /usr/bin/python3 verdict.py table OUT_DIR [--markdown]          -> the table and "N passed, M failed"

`case` reads what scripts/realparts.sh left in OUT_DIR (NAME.vtk, NAME.json report, NAME.stderr),
measures the output with judge.py (against the tool surface) and, where the case has an OCC truth
(case.json "judge": "eval"), with the evaluator's evaluate.py as well, whose surface and curve
distances then count. Verdicts:

  PASS          exit 0, valid (all hex, none degenerate or inverted, closed boundary, no face in
                > 2 hexes, no hex inside the tool), least SJ >= the case's sj_min (0.2, or the
                input's least SJ when that is lower), surface <= 0.1 h, curves <= 0.1 h
  PASS-EXIT3    exit 3 within 30 s, one short message that names a feature (curve/face/point/...)
  EXIT3         exit 3, too slow or not naming a feature
  INVALID       exit 0 with an invalid mesh: a silent invalid result
  UNFAITHFUL    exit 0, valid, but SJ, surface or curves off
  TIMEOUT, CRASH (signal or exit >= 4), EXIT1, EXIT2, NO-OUTPUT
"""
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import rp_common as R  # noqa: E402

FEATURE_WORDS = re.compile(r"\b(curve|face|point|corner|feature|edge|fin|wall|hole)s?\b", re.I)


def _load(p):
    try:
        with open(p) as f:
            return json.load(f)
    except Exception:  # noqa: BLE001
        return None


def judge_case(case_dir, out_dir, rc, secs):
    import judge as J
    name = os.path.basename(os.path.normpath(case_dir))
    case = _load(os.path.join(case_dir, "case.json"))
    out = os.path.join(out_dir, name + ".vtk")
    rep = _load(os.path.join(out_dir, name + ".json")) or {}
    try:
        with open(os.path.join(out_dir, name + ".stderr"), errors="replace") as f:
            err = f.read().strip().splitlines()
    except OSError:
        err = []
    res = dict(name=name, mesh=case["mesh_source"]["id"], tool=case["tool_source"]["id"], mode=case["mode"],
               classes=case.get("classes", []), judge=case.get("judge"), rc=rc, seconds=secs,
               n_hex_in=case["n_hex_input"], stderr=err[:5], stderr_lines=len(err))
    prog = []
    try:
        with open(os.path.join(out_dir, name + ".progress"), errors="replace") as f:
            for ln in f:
                m = re.match(r"hexcut: ([0-9.]+) s: (.*)", ln.strip())
                if m:
                    prog.append([float(m.group(1)), m.group(2)])
    except OSError:
        pass
    res["progress"] = prog
    res["report"] = dict(
        valid=rep.get("valid"), invalid_reason=rep.get("invalid_reason"), n_hex_out=rep.get("n_hex_out"),
        refined_hexes=rep.get("refined_hexes"), relaxed=len(rep.get("relaxed") or []),
        relaxed_steps=sorted(set(r.get("step", "?") for r in (rep.get("relaxed") or []))),
        check=rep.get("check"), stages={s.get("name"): s.get("seconds") for s in (rep.get("stages") or [])},
        seconds_total=rep.get("seconds_total"), defeatured=rep.get("defeatured") or rep.get("let_go"))
    M = None
    if rc == 0 and os.path.exists(out):
        try:
            M, reasons = J.judge(case_dir, out)
            M["reasons"] = reasons
        except Exception as e:  # noqa: BLE001
            M = dict(error="judge failed: %s" % e)
        if case.get("judge") == "eval":
            sys.path.insert(0, R.eval_dir())
            import evaluate as E
            try:
                EM, er = E.evaluate(case_dir, out, secs)
                EM["reasons"] = er
                res["eval"] = {k: EM.get(k) for k in ("surf_max", "d_edges_max", "d_points_max", "vol_rel_err",
                                                      "sj_min", "inverted", "inside_tool", "closed_boundary",
                                                      "curves_matched", "points_matched", "reasons")}
            except Exception as e:  # noqa: BLE001
                res["eval"] = dict(error=str(e))
    res["judge_metrics"] = M
    thr = dict(sj_min=0.2, surf_max=0.1, d_edges_max=0.1)
    thr.update(case.get("pass", {}))
    v, why = None, []
    if rc == 124:
        v, why = "TIMEOUT", ["no answer in %.0f s" % secs + (", last stage %s (from %.1f s)" % (prog[-1][1], prog[-1][0])
                                                           if prog else "")]
    elif rc >= 128 or rc >= 4:
        v, why = "CRASH", ["exit %d" % rc]
    elif rc == 3:
        named = len(err) <= 5 and bool(err) and bool(FEATURE_WORDS.search(" ".join(err)))
        fast = secs <= 30
        v = "PASS-EXIT3" if (named and fast) else "EXIT3"
        why = ([] if fast else ["%.0f s > 30 s" % secs]) + ([] if named else ["the message names no feature"])
    elif rc in (1, 2):
        v, why = "EXIT%d" % rc, [" ".join(err)[:160]]
    elif M is None or "error" in (M or {}):
        v, why = "NO-OUTPUT", ["exit 0 without a readable output"]
    else:
        valid = (M["all_hex"] and not M["degenerate"] and not M["inverted"] and M["closed_boundary"]
                 and not M["faces_gt2"] and not M["inside_tool"])
        surf = M["surf_max"]
        curv = M["curves_max"]
        # evaluate.py takes every face of one hex as boundary, so a multi-block mesh's block
        # interfaces (coincident, unjoined nodes) read as boundary far from the truth surface:
        # there judge.py, which measures only what left the input's boundary, has the figure
        multiblock = int(case.get("n_blocks", 1) or 1) > 1
        if case.get("judge") == "eval" and "surf_max" in res.get("eval", {}) and not multiblock:
            surf = res["eval"]["surf_max"]
            curv = res["eval"]["d_edges_max"] if res["eval"]["d_edges_max"] is not None else 0.0
        res["valid"] = bool(valid)
        res["surf_max"], res["curves_max"] = surf, curv
        if not valid:
            v, why = "INVALID", [r for r in M["reasons"] if "surf" not in r and "curves" not in r and "sj_min" not in r]
        else:
            if M["sj_min"] < thr["sj_min"]:
                why.append("sj_min %.3f < %.3g" % (M["sj_min"], thr["sj_min"]))
            if surf > thr["surf_max"]:
                why.append("surface %.2f h" % surf)
            if curv > thr["d_edges_max"]:
                why.append("curves %.2f h" % curv)
            v = "UNFAITHFUL" if why else "PASS"
    res["verdict"], res["why"] = v, why
    with open(os.path.join(out_dir, name + ".result.json"), "w") as f:
        json.dump(res, f, indent=1)
    return res


def fmt(x, f="%.3f"):
    return "-" if x is None else (f % x)


def table(out_dir, markdown=False):
    rows = []
    for fn in sorted(os.listdir(out_dir)):
        if fn.endswith(".result.json"):
            rows.append(_load(os.path.join(out_dir, fn)))
    cols = ["case", "mesh source", "tool source", "hex in", "hex out", "time s", "exit", "least SJ", "avg SJ",
            "surf/h", "curves/h", "inside", "inverted", "verdict", "why / what the report says"]
    lines = []
    for r in rows:
        M = r.get("judge_metrics") or {}
        rep = r.get("report") or {}
        chk = rep.get("check") or {}
        why = "; ".join(r.get("why") or [])
        if r["verdict"] not in ("PASS",) and rep.get("invalid_reason"):
            why = (why + " | " if why else "") + rep["invalid_reason"][:110]
        inside = M.get("inside_tool", chk.get("inside_tool"))
        inverted = M.get("inverted", chk.get("inverted"))
        lines.append([r["name"], r["mesh"], r["tool"], str(r["n_hex_in"]),
                      str(M.get("n_hex", rep.get("n_hex_out") or "-")), "%.1f" % r["seconds"], str(r["rc"]),
                      fmt(M.get("sj_min")), fmt(M.get("sj_avg")), fmt(r.get("surf_max"), "%.2f"),
                      fmt(r.get("curves_max"), "%.2f"), "-" if inside is None else str(inside),
                      "-" if inverted is None else str(inverted), r["verdict"], why])
    if markdown:
        print("| " + " | ".join(cols) + " |")
        print("|" + "---|" * len(cols))
        for ln in lines:
            print("| " + " | ".join(x.replace("|", "/") for x in ln) + " |")
    else:
        w = [max(len(c), *(len(ln[i]) for ln in lines)) if lines else len(c) for i, c in enumerate(cols[:-1])]
        print("  ".join(c.ljust(w[i]) for i, c in enumerate(cols[:-1])) + "  " + cols[-1])
        for ln in lines:
            print("  ".join(x.ljust(w[i]) for i, x in enumerate(ln[:-1])) + "  " + ln[-1])
    n_pass = sum(1 for r in rows if r["verdict"] in ("PASS", "PASS-EXIT3"))
    from collections import Counter
    c = Counter(r["verdict"] for r in rows)
    print("verdicts: " + ", ".join("%s %d" % kv for kv in sorted(c.items())))
    classes = sorted(set(k for r in rows for k in r.get("classes", [])))
    print("by class: " + "; ".join("%s %d/%d" % (k, sum(1 for r in rows if k in r.get("classes", []) and
                                                       r["verdict"] in ("PASS", "PASS-EXIT3")),
                                               sum(1 for r in rows if k in r.get("classes", [])))
                                   for k in classes))
    st = Counter()
    for r in rows:
        for k, v in ((r.get("report") or {}).get("stages") or {}).items():
            st[k] += v or 0.0
        if r["verdict"] == "TIMEOUT" and r.get("progress"):
            st["(timed out in) " + r["progress"][-1][1].split(":")[0].split(" ")[0]] += r["seconds"] - r["progress"][-1][0]
    if st:
        print("stage seconds summed over the reports: " + ", ".join("%s %.1f" % kv for kv in st.most_common(8)))
    print("%d passed, %d failed" % (n_pass, len(rows) - n_pass))
    return rows


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "case":
        r = judge_case(sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]))
        print("%-10s %-30s %6.1fs  exit %d  %s" % (r["verdict"], r["name"], r["seconds"], r["rc"], "; ".join(r["why"])))
    elif len(sys.argv) >= 2 and sys.argv[1] == "table":
        table(sys.argv[2], "--markdown" in sys.argv)
    else:
        print(__doc__)
        sys.exit(2)


if __name__ == "__main__":
    main()
