#!/usr/bin/python3
"""A batch of mutated inputs through the command line, every input format, fixed seeds.

usage: scripts/mutation_batch.py [--hexcut build/examples/hexcut] [--info build/examples/hexcut-info]
                                 [--out DIR] [--seed 27] [--per-base 60] [--jobs 2] [--timeout 20]
                                 [--limit-kb 1572864] [--keep]

Base files, written with hexcut itself from examples/data (a tool that misses the mesh writes it
unchanged, in the format of -o) and with meshio where hexcut has no writer (MSH 2.2, the tool
formats): the plate and the plate cut by the cylinder (sets, side sets, data arrays) as legacy VTK
ASCII and binary, VTU, MSH 2.2 and 4.1, INP and Exodus (classic and netCDF-4); the cylinder and a
box as STL (ASCII and binary), OFF, OBJ and PLY (ASCII and binary). Each base gets --per-base
mutants from one random.Random(seed, base) stream: bit flips, byte and number edits (huge,
negative, zero, NaN, off by one), lines or chunks repeated, dropped or swapped, truncation, and for
netCDF aligned integer edits; about a third of the text mutants instead have up to 20 real numbers
moved by up to 20 % (still valid files, so the cut runs on bent meshes and tools). Meshes are cut with the cylinder (the cut ones with a second
cylinder beside the first hole), tools cut the plate, each run with -q under `ulimit -v LIMIT_KB`
and TIMEOUT seconds.

Counted per base and in all, each a failure:
  crash     ended by a signal (not the timeout's)
  hang      over TIMEOUT seconds
  chatter   more than one line on stderr, or any on exit 0 (the runs are -q)
  bad_alloc "bad_alloc" in the message
  inverted  exit 0 with an inverted or degenerate hex in the output (hexcut-info --json)
  no_file   exit 2 or 3 with an output left, or exit 0 without one
and, not failures: exit 0, 1, 2 and 3 counts. Failing inputs are kept in DIR/failures/. Exits 1 if
any failure was counted.
"""
import argparse
import concurrent.futures
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FAILURES = ("crash", "hang", "chatter", "bad_alloc", "inverted", "no_file")


def run(cmd, timeout, limit_kb, cwd=None):
    """(returncode, stderr text); returncode None on a timeout."""
    pre = f"ulimit -v {limit_kb}; exec " + " ".join(_q(c) for c in cmd)
    try:
        p = subprocess.run(["bash", "-c", pre], cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           timeout=timeout)
        return p.returncode, p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        return None, (e.stderr or b"").decode("utf-8", "replace")


def _q(s):
    return "'" + str(s).replace("'", "'\\''") + "'"


# --- base files -----------------------------------------------------------------------------------

def make_bases(hexcut, work):
    """Base files {name: path}; meshes end in a mesh extension, tools in a tool one."""
    data = os.path.join(ROOT, "examples", "data")
    plate, cyl = os.path.join(data, "plate.vtk"), os.path.join(data, "cylinder.stl")
    far = os.path.join(work, "far.stl")
    write_box_stl(far, (5, 5, 5), (6, 6, 6), binary=False)
    bases = {}
    cut_vtk = os.path.join(work, "cut_source.vtk")
    subprocess.run([hexcut, plate, cyl, "-o", cut_vtk, "-q"], check=True)
    for src, tag in ((plate, "plate"), (cut_vtk, "cut")):
        for ext, extra in (("_ascii.vtk", []), ("_bin.vtk", ["--binary"]), (".vtu", []), ("_41.msh", []), (".inp", []),
                           (".exo", [])):
            out = os.path.join(work, tag + ext)
            subprocess.run([hexcut, src, far, "-o", out, "-q"] + extra, check=True, stderr=subprocess.DEVNULL)
            bases[os.path.basename(out)] = out
    try:
        import meshio
        import netCDF4  # noqa: F401 (meshio's Exodus writer)
        m = meshio.read(plate)
        out = os.path.join(work, "plate_22.msh")
        meshio.write(out, m, file_format="gmsh22", binary=False)
        bases["plate_22.msh"] = out
        out = os.path.join(work, "plate_nc4.exo")
        meshio.write(out, meshio.Mesh(m.points, m.cells))
        bases["plate_nc4.exo"] = out
        t = meshio.read(cyl)
        for name, kw in (("cyl.off", {}), ("cyl.obj", {}), ("cyl_ascii.ply", {"binary": False}),
                         ("cyl_bin.ply", {"binary": True}), ("cyl_ascii.stl", {"binary": False})):
            out = os.path.join(work, name)
            meshio.write(out, meshio.Mesh(t.points, t.cells), **kw)
            bases[name] = out
    except ImportError:
        print("mutation_batch: no meshio/netCDF4: MSH 2.2, netCDF-4 and the OFF/OBJ/PLY bases skipped")
    bases["cyl_bin.stl"] = cyl
    box = os.path.join(work, "box.stl")
    write_box_stl(box, (0.3, 0.3, 0.2), (0.7, 0.7, 0.8), binary=False)
    bases["box.stl"] = box
    # the cut bases are cut again beside the first hole (cutting hexcut's output with its own
    # tool again is the re-cut case, another problem)
    beside = os.path.join(work, "beside.stl")
    write_cylinder_stl(beside, 0.2, 0.8, 0.1, -0.1, 0.6)
    return bases, plate, cyl, beside


def write_cylinder_stl(path, cx, cy, r, z0, z1, n=48):
    import math
    ring = [(cx + r * math.cos(2 * math.pi * k / n), cy + r * math.sin(2 * math.pi * k / n)) for k in range(n)]
    tris = []
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        tris += [((x0, y0, z0), (x1, y1, z0), (x1, y1, z1)), ((x0, y0, z0), (x1, y1, z1), (x0, y0, z1)),
                 ((cx, cy, z0), (x1, y1, z0), (x0, y0, z0)), ((cx, cy, z1), (x0, y0, z1), (x1, y1, z1))]
    with open(path, "w") as f:
        f.write("solid c\n")
        for t in tris:
            f.write(" facet normal 0 0 0\n  outer loop\n" + "".join("   vertex %r %r %r\n" % p for p in t) + "  endloop\n endfacet\n")
        f.write("endsolid c\n")


def write_box_stl(path, lo, hi, binary):
    q = [((0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)), ((1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)),
         ((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)), ((0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)),
         ((0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1))]
    lines = ["solid box"]
    for f in q:
        v = [tuple(hi[a] if b else lo[a] for a, b in enumerate(c)) for c in f]
        for t in ((v[0], v[1], v[2]), (v[0], v[2], v[3])):
            lines += [" facet normal 0 0 0", "  outer loop"] + ["   vertex %r %r %r" % p for p in t] + ["  endloop", " endfacet"]
    lines.append("endsolid box")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


# --- mutations ------------------------------------------------------------------------------------

NUM = re.compile(rb"-?\d+(\.\d*)?([eE][-+]?\d+)?")
SPECIAL_NUMBERS = [b"0", b"-1", b"1", b"2147483647", b"2147483648", b"4294967301", b"-2147483648", b"99999999999",
                   b"1e308", b"-1e308", b"1e150", b"nan", b"inf", b"1e-320", b"3.5", b"8", b"9", b"12", b"5"]


def is_text(data):
    head = data[:4096]
    return head.count(b"\0") == 0 and sum(c < 9 or 13 < c < 32 for c in head) < 10


def nudge(data, rng):
    """A few numbers of a text file moved by up to 20 % of themselves: the file stays valid,
    its geometry (or ids) bent, so the cut itself is exercised."""
    data = bytearray(data)
    nums = [m.span() for m in NUM.finditer(bytes(data), 0, min(len(data), 1 << 20))]
    for a, b in sorted(rng.sample(nums, min(len(nums), rng.randrange(1, 21))), reverse=True):
        tok = bytes(data[a:b])
        try:
            v = float(tok)
        except ValueError:
            continue
        if b"." in tok or b"e" in tok or b"E" in tok:
            data[a:b] = repr(v * (1 + rng.uniform(-0.2, 0.2)) + rng.uniform(-0.02, 0.02)).encode()
    return bytes(data)


def mutate(data, rng, netcdf):
    if is_text(data) and rng.random() < 0.35:
        return nudge(data, rng)
    data = bytearray(data)
    n_edits = rng.choice([1, 1, 1, 2, 3, 8])
    for _ in range(n_edits):
        kind = rng.randrange(10)
        if not data:
            break
        if kind == 0:  # bit flips
            for _ in range(rng.randrange(1, 4)):
                i = rng.randrange(len(data))
                data[i] ^= 1 << rng.randrange(8)
        elif kind == 1:  # a byte replaced
            data[rng.randrange(len(data))] = rng.choice([0, 0xFF, 0x7F, 0x80, ord("9"), ord("-"), ord("."), ord("\n"), ord(" ")])
        elif kind == 2 and is_text(bytes(data)):  # a number replaced
            nums = [m.span() for m in NUM.finditer(bytes(data), 0, min(len(data), 1 << 20))]
            if nums:
                a, b = rng.choice(nums)
                tok = bytes(data[a:b])
                if rng.random() < 0.7 or not tok.lstrip(b"-").isdigit():
                    data[a:b] = rng.choice(SPECIAL_NUMBERS)
                else:
                    data[a:b] = str(int(tok) + rng.choice([-1, 1])).encode()
        elif kind == 3 and is_text(bytes(data)):  # a line repeated, dropped or swapped
            lines = bytes(data).split(b"\n")
            i = rng.randrange(len(lines))
            op = rng.randrange(3)
            if op == 0:
                lines.insert(i, lines[i])
            elif op == 1:
                del lines[i]
            else:
                j = rng.randrange(len(lines))
                lines[i], lines[j] = lines[j], lines[i]
            data = bytearray(b"\n".join(lines))
        elif kind == 4:  # truncation
            data = data[:rng.randrange(len(data))]
        elif kind == 5:  # a chunk repeated
            a = rng.randrange(len(data))
            b = min(len(data), a + rng.randrange(1, 512))
            data[a:a] = data[a:b] * rng.choice([1, 2, 16])
        elif kind == 6:  # a chunk dropped
            a = rng.randrange(len(data))
            del data[a:a + rng.randrange(1, 256)]
        elif kind == 7 and netcdf and len(data) > 8:  # an aligned big-endian integer of the header
            i = rng.randrange(0, min(len(data), 2048) - 4) & ~3
            data[i:i + 4] = rng.choice([b"\x7f\xff\xff\xff", b"\x00\x00\x00\x00", b"\xff\xff\xff\xff", b"\x00\x00\x10\x00",
                                        b"\x04\x00\x00\x00", b"\x00\x00\x00\x05"])
        elif kind == 8:  # a random byte anywhere
            data[rng.randrange(len(data))] = rng.randrange(256)
        else:  # a chunk overwritten with another part of the file
            a, b = rng.randrange(len(data)), rng.randrange(len(data))
            k = rng.randrange(1, 64)
            data[a:a + k] = data[b:b + k]
    return bytes(data)


# --- one run --------------------------------------------------------------------------------------

def judge(args, mesh, tool, workdir):
    out = os.path.join(workdir, "out.vtk")
    rc, err = run([args.hexcut, mesh, tool, "-o", out, "-q"], args.timeout, args.limit_kb, cwd=workdir)
    lines = [l for l in err.splitlines() if l.strip()]
    verdict = []
    if rc is None:
        verdict.append("hang")
    elif rc < 0 or rc > 128:
        verdict.append("crash")
    if "bad_alloc" in err:
        verdict.append("bad_alloc")
    if rc is not None and (len(lines) > 1 or (rc == 0 and lines)):
        verdict.append("chatter")
    has_out = os.path.exists(out)
    if rc in (2, 3) and has_out:
        verdict.append("no_file")
    if rc in (0, 1):
        if not has_out:
            verdict.append("no_file")
        else:
            p = subprocess.run([args.info, out, "--json"], capture_output=True, cwd=workdir)
            try:
                sj = json.loads(p.stdout)["sj"]
                if sj.get("inverted", 0) or sj.get("degenerate", 0):
                    verdict.append("inverted")
            except (ValueError, KeyError):
                verdict.append("inverted")
    return rc, verdict, lines[0] if lines else ""


def one(args, task):
    base, path, k, kind, plate, cyl, beside = task
    rng = random.Random(f"{args.seed}:{base}:{k}")
    data = open(path, "rb").read()
    netcdf = data[:3] == b"CDF" or data[:4] == b"\x89HDF"
    mutant = mutate(data, rng, netcdf)
    workdir = tempfile.mkdtemp(prefix="mut_", dir=args.scratch)
    try:
        ext = os.path.splitext(path)[1]
        f = os.path.join(workdir, f"m{k}{ext}")
        with open(f, "wb") as h:
            h.write(mutant)
        tool = beside if base.startswith("cut") else cyl
        rc, verdict, first = judge(args, f, tool, workdir) if kind == "mesh" else judge(args, plate, f, workdir)
        if verdict:
            keep = os.path.join(args.out, "failures", f"{base}.{k}{ext}")
            shutil.copy(f, keep)
        return base, rc, verdict, first
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hexcut", default=os.path.join(ROOT, "build", "examples", "hexcut"))
    ap.add_argument("--info", default=os.path.join(ROOT, "build", "examples", "hexcut-info"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "mutation_batch"))
    ap.add_argument("--seed", type=int, default=27)
    ap.add_argument("--per-base", type=int, default=60)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--limit-kb", type=int, default=1572864)
    ap.add_argument("--only", default="", help="comma-separated base names")
    args = ap.parse_args()
    args.hexcut, args.info, args.out = (os.path.abspath(p) for p in (args.hexcut, args.info, args.out))
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(os.path.join(args.out, "failures"))
    args.scratch = os.path.join(args.out, "scratch")
    os.makedirs(args.scratch)
    work = os.path.join(args.out, "bases")
    os.makedirs(work)
    bases, plate, cyl, beside = make_bases(args.hexcut, work)
    only = set(filter(None, args.only.split(",")))
    tasks = []
    for base, path in sorted(bases.items()):
        if only and base not in only:
            continue
        kind = "tool" if os.path.splitext(path)[1] in (".stl", ".off", ".obj", ".ply") else "mesh"
        tasks += [(base, path, k, kind, plate, cyl, beside) for k in range(args.per_base)]
    stats = {}
    log = open(os.path.join(args.out, "runs.txt"), "w")
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
        for base, rc, verdict, first in ex.map(lambda t: one(args, t), tasks):
            s = stats.setdefault(base, {"n": 0, **{f: 0 for f in FAILURES}, **{f"rc{c}": 0 for c in (0, 1, 2, 3)}})
            s["n"] += 1
            if rc in (0, 1, 2, 3):
                s[f"rc{rc}"] += 1
            for v in verdict:
                s[v] += 1
            log.write(f"{base} rc={rc} {','.join(verdict) or 'ok'} {first[:200]}\n")
    cols = ["n", "rc0", "rc1", "rc2", "rc3"] + list(FAILURES)
    print("%-22s" % "base" + "".join("%9s" % c for c in cols))
    total = {c: 0 for c in cols}
    for base in sorted(stats):
        print("%-22s" % base + "".join("%9d" % stats[base][c] for c in cols))
        for c in cols:
            total[c] += stats[base][c]
    print("%-22s" % "all" + "".join("%9d" % total[c] for c in cols))
    print(f"seed {args.seed}, {args.per_base} mutants per base; failing inputs in {args.out}/failures, every run in runs.txt")
    return 1 if any(total[f] for f in FAILURES) else 0


if __name__ == "__main__":
    sys.exit(main())
