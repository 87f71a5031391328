#!/usr/bin/env python3
"""Writes a closed UV ellipsoid as a binary STL for the memory figures in
docs/benchmarks.md (not committed: 1M faces is 50 MB).
  make_ellipsoid_stl.py FACES OUT.stl [RX RY RZ]   radii in metres (default 0.04 0.03 0.05)
  make_ellipsoid_stl.py --grid STACKS SLICES OUT.stl [RX RY RZ]
Faces come out as 2 * slices * (stacks - 1): with FACES, slices = 2 * stacks, close to FACES;
with --grid, the bands (pole to pole) and the segments around as given."""
import math
import struct
import sys


def main():
    args = sys.argv[1:]
    if args and args[0] == "--grid":
        stacks, slices = max(2, int(args[1])), max(3, int(args[2]))
        args = args[3:]
    else:
        stacks = max(2, round(math.sqrt(int(args[0]) / 4.0)))
        slices = 2 * stacks
        args = args[1:]
    out = args[0]
    rx, ry, rz = (float(v) for v in args[1:4]) if len(args) >= 4 else (0.04, 0.03, 0.05)

    def vertex(i, j):  # ring i in 0..stacks (poles at 0 and stacks), slice j
        theta = math.pi * i / stacks
        phi = 2.0 * math.pi * (j % slices) / slices
        return (rx * math.sin(theta) * math.cos(phi), ry * math.sin(theta) * math.sin(phi),
                rz * math.cos(theta))

    tris = []
    for i in range(stacks):
        for j in range(slices):
            a, b = vertex(i, j), vertex(i, j + 1)
            c, d = vertex(i + 1, j), vertex(i + 1, j + 1)
            if i > 0:
                tris.append((a, c, b))
            if i < stacks - 1:
                tris.append((b, c, d))
    with open(out, "wb") as f:
        f.write(b"quadgrasp ellipsoid".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        pack = struct.Struct("<12fH").pack
        for a, b, c in tris:
            f.write(pack(0.0, 0.0, 0.0, *a, *b, *c, 0))
    print(len(tris))


if __name__ == "__main__":
    main()
