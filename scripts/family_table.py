#!/usr/bin/python3
"""Pass table per family from a run_cases.sh log and its output folder.

usage: family_table.py RUN_LOG OUT_DIR

Columns: cases, passed, exit 3 (the cut said it could not reach a valid mesh), failed with a
valid mesh (geometry or quality thresholds), failed with an invalid mesh written and exit 0
(inverted, inside the tool, open boundary: what must never happen), other failures.
"""
import json
import os
import re
import sys
from collections import OrderedDict


def main():
    log, out = sys.argv[1], sys.argv[2]
    rows = OrderedDict()
    lines = [l for l in open(log) if re.match(r"^(PASS|FAIL) ", l)]
    for l in lines:
        verdict, name = l.split()[:2]
        m = re.match(r"f\d+_\d+_(.+)$", name)
        fam = m.group(1) if m else name
        r = rows.setdefault(fam, [0, 0, 0, 0, 0, 0])
        r[0] += 1
        if verdict == "PASS":
            r[1] += 1
            continue
        if "exit code 3:" in l:
            r[2] += 1
            continue
        if "exit code" in l or "timeout" in l:  # crashed, refused, hung: no mesh to judge
            r[5] += 1
            continue
        ej = os.path.join(out, name + ".eval.json")
        if os.path.exists(ej):
            e = json.load(open(ej))
            invalid = (e.get("inverted", 0) or 0) > 0 or (e.get("inside_tool", 0) or 0) > 0 or \
                not e.get("closed_boundary", True) or (e.get("faces_gt2", 0) or 0) > 0
            r[4 if invalid else 3] += 1
        else:
            r[5] += 1
    tot = [sum(r[i] for r in rows.values()) for i in range(6)]
    print("| family | cases | passed | exit 3 | failed, valid mesh | failed, invalid mesh (exit 0) | other |")
    print("|---|---|---|---|---|---|---|")
    for fam, r in rows.items():
        print("| %s | %d | %d | %d | %d | %d | %d |" % (fam, *r))
    print("| **all** | %d | %d | %d | %d | %d | %d |" % tuple(tot))
    if tot[0]:
        print("pass rate %.1f %%" % (100.0 * tot[1] / tot[0]))


if __name__ == "__main__":
    main()
