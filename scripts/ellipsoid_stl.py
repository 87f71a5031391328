#!/usr/bin/python3
"""Writes a binary STL of a UV ellipsoid (a triangle soup, as STL files are).

usage: scripts/ellipsoid_stl.py A,B,C RINGS SEGMENTS OUT.stl   (semi-axes in metres)
RINGS latitude bands from pole to pole, SEGMENTS around: 2 SEGMENTS (RINGS - 1) triangles,
outward (counter-clockwise seen from outside). The 1M-face test mesh of docs/profile.md:
scripts/ellipsoid_stl.py 0.04,0.03,0.05 500 1000 /tmp/ell.stl (998,000 faces, the same
size, vertex count and face count as /tmp/ell_1m.stl; not necessarily the same bytes).
"""
import sys

import numpy as np


def ellipsoid(axes, rings, segments):
    theta = np.linspace(0.0, np.pi, rings + 1)[1:-1]  # the inner latitudes
    phi = np.linspace(0.0, 2.0 * np.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
    points = np.concatenate([[[0.0, 0.0, 1.0]], ring.reshape(-1, 3), [[0.0, 0.0, -1.0]]])
    points *= np.asarray(axes)
    def at(i, j):
        return 1 + i * segments + j % segments
    faces = []
    for j in range(segments):
        faces.append((0, at(0, j), at(0, j + 1)))
        faces.append((len(points) - 1, at(rings - 2, j + 1), at(rings - 2, j)))
    i, j = np.meshgrid(np.arange(rings - 2), np.arange(segments), indexing="ij")
    i, j = i.ravel(), j.ravel()
    a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
    quads = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return points, np.concatenate([np.asarray(faces), quads])


def write_stl(path, points, faces):
    tri = points[faces].astype("<f4")
    record = np.zeros(len(faces), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    record["v"] = tri
    with open(path, "wb") as out:
        out.write(b"\0" * 80)
        out.write(np.uint32(len(faces)).tobytes())
        out.write(record.tobytes())


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    axes = [float(x) for x in sys.argv[1].split(",")]
    points, faces = ellipsoid(axes, int(sys.argv[2]), int(sys.argv[3]))
    write_stl(sys.argv[4], points, faces)
