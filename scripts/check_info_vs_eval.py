#!/usr/bin/env python3
"""Checks hexcut-info's statistics against the independent evaluator on every case mesh.

usage: check_info_vs_eval.py [--info BIN] [--cases DIR] [--eval DIR] [--python PY] [--tol T]
                             [--no-jitter]

For every CASES/*/mesh.vtk it runs
    BIN --json CASE/mesh.vtk
    PY EVAL/evaluate.py CASE CASE/mesh.vtk --json <tmp>/NAME.json
(the evaluator judges the uncut input mesh, so it normally exits 1 = FAIL; only its JSON is
read; exit 2 or a missing JSON is an error) and compares n_hex exactly and the scaled Jacobian
avg / min / max to within T (default 1e-6, absolute). The case meshes are mostly perfect
grids (SJ = 1), so each case is also checked on a copy whose nodes are moved by a fixed
pseudo-random amount (up to 0.3 h per coordinate; some hexes invert), named NAME~jitter
(--no-jitter: only the meshes as they are). Prints one row per case and exits 0 iff
every case matches (1 on a mismatch or an error, 77 if there is no evaluator or no case).

Defaults, relative to the repository root (the parent of this script's folder):
BIN = build/examples/hexcut-info, CASES = ../shared/cases, EVAL = ../shared/eval,
PY = $EVAL_PYTHON or /usr/bin/python3 (the evaluator needs vtk/numpy/scipy).
Standard library only; none of the evaluator's code is used here, only its output."""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP = 77


def jitter_mesh(src, dst, amp, seed):
    """Copies legacy ASCII VTK src to dst with every coordinate moved by uniform(-amp, amp)."""
    import random
    rng = random.Random(seed)
    with open(src) as f:
        lines = f.read().split("\n")
    k = next(i for i, l in enumerate(lines) if l.split()[:1] == ["POINTS"])
    n = int(lines[k].split()[1])
    vals, j = [], k + 1
    while len(vals) < 3 * n:
        vals += [float(t) for t in lines[j].split()]
        j += 1
    pts = ["%.17g %.17g %.17g" % tuple(v + rng.uniform(-amp, amp) for v in vals[3 * i:3 * i + 3]) for i in range(n)]
    with open(dst, "w") as f:
        f.write("\n".join(lines[:k + 1] + pts + lines[j:]))


def run_info(info, mesh):
    p = subprocess.run([info, "--json", mesh], capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise RuntimeError("hexcut-info exit %d: %s" % (p.returncode, p.stderr.strip()))
    d = json.loads(p.stdout)
    return {"n_hex": d["n_hex"], "sj_avg": d["sj"]["avg"], "sj_min": d["sj"]["min"], "sj_max": d["sj"]["max"]}


def run_eval(py, evaluate, case, mesh, out_json):
    p = subprocess.run([py, evaluate, case, mesh, "--json", out_json], capture_output=True, text=True,
                       timeout=1800, cwd=os.path.dirname(out_json))
    # 0 = PASS, 1 = FAIL (expected for an uncut mesh), 2 = the evaluation crashed.
    if p.returncode not in (0, 1) or not os.path.isfile(out_json):
        tail = (p.stderr.strip() or p.stdout.strip()).splitlines()[-1:] or [""]
        raise RuntimeError("evaluate.py exit %d: %s" % (p.returncode, tail[0]))
    with open(out_json) as f:
        d = json.load(f)
    return {k: d[k] for k in ("n_hex", "sj_avg", "sj_min", "sj_max")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--info", default=os.path.join(ROOT, "build", "examples", "hexcut-info"))
    ap.add_argument("--cases", default=os.path.join(ROOT, "..", "shared", "cases"))
    ap.add_argument("--eval", default=os.path.join(ROOT, "..", "shared", "eval"))
    ap.add_argument("--python", default=os.environ.get("EVAL_PYTHON", "/usr/bin/python3"))
    ap.add_argument("--tol", type=float, default=1e-6)
    ap.add_argument("--no-jitter", action="store_true")
    a = ap.parse_args()

    a.cases, a.eval = os.path.abspath(a.cases), os.path.abspath(a.eval)
    evaluate = os.path.join(a.eval, "evaluate.py")
    if not os.path.isfile(evaluate):
        print("check_info_vs_eval: no %s, skipped" % evaluate)
        return SKIP
    if not os.access(a.info, os.X_OK):
        print("check_info_vs_eval: %s is not built" % a.info)
        return 1
    cases = sorted(os.path.dirname(m) for m in glob.glob(os.path.join(a.cases, "*", "mesh.vtk")))
    if not cases:
        print("check_info_vs_eval: no case under %s, skipped" % a.cases)
        return SKIP

    keys = ("n_hex", "sj_avg", "sj_min", "sj_max")
    print("%-22s %-6s %8s %22s %22s %22s" % ("case", "source", "n_hex", "sj_avg", "sj_min", "sj_max"))
    bad = 0
    with tempfile.TemporaryDirectory(prefix="hexcut_info_eval_") as tmp:
        runs = [(os.path.basename(c), c, os.path.join(c, "mesh.vtk")) for c in cases]
        if not a.no_jitter:
            for c in cases:
                name = os.path.basename(c) + "~jitter"
                with open(os.path.join(c, "case.json")) as f:
                    h = json.load(f)["h"]
                dst = os.path.join(tmp, name + ".vtk")
                jitter_mesh(os.path.join(c, "mesh.vtk"), dst, 0.3 * h, name)
                runs.append((name, c, dst))
        for name, case, mesh in runs:
            try:
                mine = run_info(a.info, mesh)
                ref = run_eval(a.python, evaluate, case, mesh, os.path.join(tmp, name + ".json"))
            except Exception as e:  # noqa: BLE001 - report any failure as a failed case
                print("%-22s ERROR  %s" % (name, e))
                bad += 1
                continue
            diffs = []
            if mine["n_hex"] != ref["n_hex"]:
                diffs.append("n_hex %d != %d" % (mine["n_hex"], ref["n_hex"]))
            for k in keys[1:]:
                if not abs(mine[k] - ref[k]) <= a.tol:
                    diffs.append("%s differs by %.3g" % (k, abs(mine[k] - ref[k])))
            worst = max(abs(mine[k] - ref[k]) for k in keys[1:])
            for src, d in (("info", mine), ("eval", ref)):
                print("%-22s %-6s %8d %22.17g %22.17g %22.17g" % (name, src, d["n_hex"], d["sj_avg"], d["sj_min"], d["sj_max"]))
            verdict = "ok (max |diff| %.2g)" % worst if not diffs else "MISMATCH: " + "; ".join(diffs)
            print("%-22s %s" % ("", verdict))
            bad += bool(diffs)
    print("%d of %d meshes match (tol %g)" % (len(runs) - bad, len(runs), a.tol))
    return 0 if bad == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
