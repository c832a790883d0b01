#!/usr/bin/python3
"""Per-case time, quality and stage times of a run_cases.sh output folder, and the batch figures.

usage: quality_table.py RUN_LOG OUT_DIR [--stages N]

For every case of the log: verdict, wall time (the log's), hexes out, least and average scaled
Jacobian (the evaluator's, NAME.eval.json), and the N slowest stages of hexcut's report
(NAME.json). Then: cases with least SJ >= 0.5 and >= 0.3, average >= 0.95, the slowest pass, the
median time and the sum of the times.
"""
import json
import os
import re
import statistics
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def main():
    args = sys.argv[1:]
    n_stages = 3
    if "--stages" in args:
        i = args.index("--stages")
        n_stages = int(args[i + 1])
        del args[i:i + 2]
    log, out = args
    rows = []
    for line in open(log):
        m = re.match(r"^(PASS|FAIL)\s+(\S+)\s+([0-9.]+)s\s*(.*)$", line)
        if not m:
            continue
        verdict, name, t, why = m.group(1), m.group(2), float(m.group(3)), m.group(4)
        ev = load(os.path.join(out, name + ".eval.json")) or {}
        rep = load(os.path.join(out, name + ".json")) or {}
        stages = sorted(((s.get("seconds", 0.0), s.get("name", "?")) for s in rep.get("stages", [])), reverse=True)
        rows.append(dict(verdict=verdict, name=name, t=t, why=why, n_hex=ev.get("n_hex"), sj_min=ev.get("sj_min"),
                         sj_avg=ev.get("sj_avg"), stages=stages[:n_stages]))
    print("| case | verdict | time s | hexes | SJ min | SJ avg | slowest stages (s) |")
    print("|---|---|---|---|---|---|---|")
    fmt = lambda x: "-" if x is None else "%.3f" % x
    for r in rows:
        st = ", ".join("%s %.2f" % (n, s) for s, n in r["stages"])
        v = r["verdict"] if r["verdict"] == "PASS" else "FAIL: " + r["why"][:60]
        print("| %s | %s | %.2f | %s | %s | %s | %s |" % (r["name"], v, r["t"], r["n_hex"] or "-", fmt(r["sj_min"]),
                                                          fmt(r["sj_avg"]), st))
    n = len(rows)
    if not n:
        return
    q = [r for r in rows if r["sj_min"] is not None]
    times = [r["t"] for r in rows]
    passes = [r for r in rows if r["verdict"] == "PASS"]
    print()
    print("cases %d, passed %d; least SJ >= 0.5: %d, >= 0.3: %d; average SJ >= 0.95: %d (of %d with a mesh)" % (
        n, len(passes), sum(r["sj_min"] >= 0.5 for r in q), sum(r["sj_min"] >= 0.3 for r in q),
        sum((r["sj_avg"] or 0) >= 0.95 for r in q), len(q)))
    print("time: median %.2f s, slowest %.2f s (%s), slowest pass %.2f s, sum %.1f s" % (
        statistics.median(times), max(times), max(rows, key=lambda r: r["t"])["name"],
        max((r["t"] for r in passes), default=0.0), sum(times)))
    worst = min(q, key=lambda r: r["sj_min"]) if q else None
    if worst:
        print("least SJ: %.3f (%s)" % (worst["sj_min"], worst["name"]))


if __name__ == "__main__":
    main()
