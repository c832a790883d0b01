#!/usr/bin/python3
"""hexcut (the CLI) against re-meshing with gmsh on the public cases, for scripts/bench.sh.

usage: compare_gmsh.py CASES_DIR EVAL_DIR BUILD_DIR OUT_DIR [--timeout 300]

gmsh is the evaluation harness's baseline EVAL_DIR/gmsh_remesh.py (tets on the case's truth solid,
each split into 4 hexes); --size-factor 2 makes those hexes about h, the input's element size, which
hexcut keeps. Both are timed by wall clock as whole processes (file I/O included), and both
outputs are measured by hexcut-info so hex counts and scaled Jacobians come from the same code.
A gmsh run over the timeout is killed and shown as ">N s".
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import time


def timed(cmd, timeout):
    """Wall seconds of cmd, or None if it failed or was killed at the timeout."""
    t0 = time.monotonic()
    try:
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout)
    except subprocess.TimeoutExpired:  # run() has killed the child
        return None, "timeout"
    dt = time.monotonic() - t0
    if r.returncode != 0:
        lines = r.stderr.decode(errors="replace").strip().splitlines()
        return None, lines[-1] if lines else "rc %d" % r.returncode
    return dt, None


def info(hexcut_info, mesh):
    """(n_hex, sj_min, sj_avg) of a mesh file, Nones if it cannot be read."""
    r = subprocess.run([hexcut_info, mesh, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        return None, None, None
    d = json.loads(r.stdout)
    return d["n_hex"], d["sj"]["min"], d["sj"]["avg"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cases")
    ap.add_argument("eval_dir")
    ap.add_argument("build_dir")
    ap.add_argument("out")
    ap.add_argument("--timeout", type=float, default=300)
    a = ap.parse_args()
    hexcut = os.path.join(a.build_dir, "examples", "hexcut")
    hexcut_info = os.path.join(a.build_dir, "examples", "hexcut-info")
    remesh = os.path.join(a.eval_dir, "gmsh_remesh.py")
    os.makedirs(a.out, exist_ok=True)

    rows = []
    for case_json in sorted(glob.glob(os.path.join(a.cases, "*", "case.json"))):
        case = os.path.dirname(case_json)
        name = os.path.basename(case)
        with open(case_json) as f:
            c = json.load(f)
        if c.get("expect_error"):
            continue  # nothing to mesh
        out_h = os.path.join(a.out, name + ".hexcut.vtk")
        out_g = os.path.join(a.out, name + ".gmsh.vtk")
        th, eh = timed([hexcut, os.path.join(case, "mesh.vtk"), os.path.join(case, "tool.stl"), "-o", out_h,
                        "--report", os.path.join(a.out, name + ".report.json"), "--quiet"], None)
        tg, eg = timed(["/usr/bin/python3", remesh, case, out_g, "--size-factor", "2"], a.timeout)
        ih = info(hexcut_info, out_h) if th is not None else (None,) * 3
        ig = info(hexcut_info, out_g) if tg is not None else (None,) * 3
        for who, err in (("hexcut", eh), ("gmsh", eg)):
            if err and err != "timeout":
                print("%s: %s failed: %s" % (name, who, err), file=sys.stderr)
        rows.append((name, th, tg, eg, ih, ig))

    def sec(t, err):
        return ">%g s" % a.timeout if err == "timeout" else ("-" if t is None else "%.2f" % t)

    def num(v, fmt):
        return "-" if v is None else fmt % v

    print("%-14s %10s %10s %12s %10s %10s %10s %10s %10s %10s" % (
        "case", "hexcut [s]", "gmsh [s]", "gmsh/hexcut", "hex hexcut", "hex gmsh",
        "SJmin hc", "SJmin gmsh", "SJavg hc", "SJavg gmsh"))
    print("-" * 121)
    for name, th, tg, eg, ih, ig in rows:
        ratio = tg / th if th and tg is not None else None
        print("%-14s %10s %10s %12s %10s %10s %10s %10s %10s %10s" % (
            name, sec(th, None), sec(tg, eg), num(ratio, "%.2f"), num(ih[0], "%d"), num(ig[0], "%d"),
            num(ih[1], "%.3f"), num(ig[1], "%.3f"), num(ih[2], "%.3f"), num(ig[2], "%.3f")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
