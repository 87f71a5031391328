#!/usr/bin/python3
"""Writes an ASCII STL of a box with rounded edges and corners, its top face bulged.

usage: scripts/rounded_box_stl.py X,Y,Z RADIUS BULGE NOISE OUT.stl   (metres)
The Minkowski sum of a smaller box and a ball of RADIUS; the top face (+z) raised by BULGE at
its centre (z += BULGE (1 - (x/hx)^2) (1 - (y/hy)^2) z/hz for z > 0); uniform vertex noise in
[-NOISE, NOISE]^3 (seed 1). The same construction as the rounded box of
tests/segmentation/test_classify.cpp (whose noise stream differs). See docs/segmentation.md.
"""
import sys

import numpy as np

GRID_STEP = 0.005  # m, across the flat parts
BAND_SAMPLES = 6  # per 45 degrees of fillet


def axis_coordinates(h, r):
    inner = h - r
    band = r * np.tan(np.linspace(0, np.pi / 4, BAND_SAMPLES + 1)[1:])
    flat = np.linspace(-inner, inner, max(2, round(2 * inner / GRID_STEP)) + 1)
    return np.concatenate([-inner - band[::-1], flat, inner + band])


def rounded_box(size, r, bulge):
    h = np.asarray(size) / 2
    index, vertices, faces = {}, [], []

    def vertex(p):
        key = tuple(np.round(np.asarray(p) * 1e9).astype(np.int64))
        if key not in index:
            index[key] = len(vertices)
            vertices.append(p)
        return index[key]

    grid = [axis_coordinates(h[a], r) for a in range(3)]
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for sign in (-1.0, 1.0):
            ids = np.empty((len(grid[u]), len(grid[v])), dtype=int)
            for i, a in enumerate(grid[u]):
                for j, b in enumerate(grid[v]):
                    p = np.zeros(3)
                    p[axis], p[u], p[v] = sign * h[axis], a, b
                    ids[i, j] = vertex(p)
            for i in range(len(grid[u]) - 1):
                for j in range(len(grid[v]) - 1):
                    a, b, c, d = ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1]
                    faces += [(a, b, c), (a, c, d)] if sign > 0 else [(a, c, b), (a, d, c)]
    V = np.array(vertices)
    inner = h - r
    q = np.clip(V, -inner, inner)
    d = V - q
    V = q + r * d / np.linalg.norm(d, axis=1, keepdims=True)
    top = V[:, 2] > 0
    w = (1 - (V[:, 0] / h[0]) ** 2) * (1 - (V[:, 1] / h[1]) ** 2)
    V[top, 2] += bulge * w[top] * V[top, 2] / h[2]
    return V, np.array(faces)


def main():
    size = [float(x) for x in sys.argv[1].split(",")]
    radius, bulge, noise = (float(x) for x in sys.argv[2:5])
    V, F = rounded_box(size, radius, bulge)
    V = V + np.random.default_rng(1).uniform(-noise, noise, V.shape)
    with open(sys.argv[5], "w") as out:
        out.write("solid rounded_box\n")
        for t in F:
            a, b, c = V[t]
            n = np.cross(b - a, c - a)
            n /= np.linalg.norm(n)
            out.write("facet normal %g %g %g\nouter loop\n" % tuple(n))
            for p in (a, b, c):
                out.write("vertex %.9g %.9g %.9g\n" % tuple(p))
            out.write("endloop\nendfacet\n")
        out.write("endsolid rounded_box\n")


if __name__ == "__main__":
    main()
