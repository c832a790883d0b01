#!/usr/bin/env python3
"""Writes the demo input of scripts/demo.sh (standard library only):

  plate.vtk     12 x 12 x 6 hexes on [0,1] x [0,1] x [0,0.5], legacy VTK ASCII UNSTRUCTURED_GRID
  cylinder.stl  closed, outward-oriented binary STL: cylinder r = 0.2, axis z through
                (0.52, 0.47) (off the grid lines), z in [-0.1, 0.6], 64 segments

Usage: python3 examples/data/make_demo_data.py [OUT_DIR]   (default: this script's folder)
"""
import math
import os
import struct
import sys


def write_plate(path, nx=12, ny=12, nz=6, hi=(1.0, 1.0, 0.5)):
    pts = [(hi[0] * i / nx, hi[1] * j / ny, hi[2] * k / nz)
           for k in range(nz + 1) for j in range(ny + 1) for i in range(nx + 1)]

    def vid(i, j, k):
        return i + (nx + 1) * (j + (ny + 1) * k)

    hexes = [(vid(i, j, k), vid(i + 1, j, k), vid(i + 1, j + 1, k), vid(i, j + 1, k),
              vid(i, j, k + 1), vid(i + 1, j, k + 1), vid(i + 1, j + 1, k + 1), vid(i, j + 1, k + 1))
             for k in range(nz) for j in range(ny) for i in range(nx)]
    with open(path, "w", newline="\n") as f:
        f.write("# vtk DataFile Version 3.0\nhexcut demo plate %dx%dx%d\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                % (nx, ny, nz))
        f.write("POINTS %d double\n" % len(pts))
        for p in pts:
            f.write("%.17g %.17g %.17g\n" % p)
        f.write("CELLS %d %d\n" % (len(hexes), 9 * len(hexes)))
        for h in hexes:
            f.write("8 " + " ".join(map(str, h)) + "\n")
        f.write("CELL_TYPES %d\n" % len(hexes))
        f.write("12\n" * len(hexes))


def write_cylinder(path, c=(0.52, 0.47), r=0.2, z0=-0.1, z1=0.6, n=64):
    ring = [(c[0] + r * math.cos(2 * math.pi * i / n), c[1] + r * math.sin(2 * math.pi * i / n))
            for i in range(n)]
    tris = []
    for i in range(n):
        (ax, ay), (bx, by) = ring[i], ring[(i + 1) % n]
        a0, b0, a1, b1 = (ax, ay, z0), (bx, by, z0), (ax, ay, z1), (bx, by, z1)
        tris += [(a0, b0, b1), (a0, b1, a1)]          # side, counter-clockwise seen from outside
        tris.append(((c[0], c[1], z0), b0, a0))        # bottom cap, normal -z
        tris.append(((c[0], c[1], z1), a1, b1))        # top cap, normal +z

    def normal(t):
        u = [t[1][k] - t[0][k] for k in range(3)]
        v = [t[2][k] - t[0][k] for k in range(3)]
        nn = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        le = math.sqrt(sum(x * x for x in nn))
        return tuple(x / le for x in nn)

    with open(path, "wb") as f:
        f.write(b"hexcut demo tool: cylinder r=0.2 z in [-0.1,0.6]".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", *normal(t)))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(struct.pack("<H", 0))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    write_plate(os.path.join(out, "plate.vtk"))
    write_cylinder(os.path.join(out, "cylinder.stl"))


if __name__ == "__main__":
    main()
