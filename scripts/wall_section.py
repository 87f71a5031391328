#!/usr/bin/env python3
"""A thin wall's section from the mesh: where horizontal rays from the axis cross it.

Usage: /usr/bin/python3 scripts/wall_section.py MESH.stl [--azimuths 90,-90] [--z 60:81:1]

The axis is vertical (z) through the centre of the circle fitted to the vertices within 1 mm of
the mesh's top (a cup's or bowl's rim; the file's units, metres). At each azimuth (degrees) and
height (mm), a ray from the axis outward: every crossing as radius mm and the face normal's
elevation from the horizontal radial direction (degrees; an inner wall's normal points at the
axis, so a parallel inner wall reads +-180, tilted up by a deg reads 180 - a).
"""
import argparse
import struct

import numpy as np


def load_stl(path):
    data = open(path, "rb").read()
    if data[:5] == b"solid" and b"facet" in data[:512]:
        v = [list(map(float, l.split()[1:4])) for l in data.decode().splitlines() if l.strip().startswith("vertex")]
        return np.array(v).reshape(-1, 3, 3)
    n = struct.unpack("<I", data[80:84])[0]
    rec = np.frombuffer(data[84:84 + 50 * n], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    return rec["v"].astype(float)


def rim_circle(tri):
    v = tri.reshape(-1, 3)
    top = v[v[:, 2] > v[:, 2].max() - 0.001]
    a = np.c_[2 * top[:, 0], 2 * top[:, 1], np.ones(len(top))]
    s = np.linalg.lstsq(a, (top[:, :2] ** 2).sum(1), rcond=None)[0]
    return s[:2], np.sqrt(s[2] + s[:2] @ s[:2])


def crossings(tri, origin, d):
    """Moller-Trumbore against every face: (t, unit normal) with t > 0, by t."""
    v0 = tri[:, 0]
    e1, e2 = tri[:, 1] - v0, tri[:, 2] - v0
    p = np.cross(d, e2)
    det = (e1 * p).sum(1)
    ok = np.abs(det) > 1e-15
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = origin - v0
    u = (s * p).sum(1) * inv
    q = np.cross(s, e1)
    w = (q @ d) * inv
    t = (e2 * q).sum(1) * inv
    hit = ok & (u >= 0) & (w >= 0) & (u + w <= 1) & (t > 0)
    n = np.cross(e1, e2)
    length = np.linalg.norm(n, axis=1)
    idx = np.where(hit & (length > 0))[0]
    idx = idx[np.argsort(t[idx])]
    return t[idx], n[idx] / length[idx, None]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("--azimuths", default="0,90,180,-90")
    ap.add_argument("--z", default="60:81:1", help="from:to:step, mm")
    args = ap.parse_args()
    tri = load_stl(args.mesh)
    centre, radius = rim_circle(tri)
    print(f"rim circle centre ({centre[0] * 1e3:.2f}, {centre[1] * 1e3:.2f}) mm, radius {radius * 1e3:.2f} mm")
    lo, hi, step = map(float, args.z.split(":"))
    for phi in map(float, args.azimuths.split(",")):
        d = np.array([np.cos(np.radians(phi)), np.sin(np.radians(phi)), 0.0])
        print(f"azimuth {phi:g} deg")
        for z in np.arange(lo, hi, step):
            t, n = crossings(tri, np.array([centre[0], centre[1], z / 1e3]), d)
            cells = [f"{a * 1e3:.2f}({np.degrees(np.arctan2(m[2], m @ d)):+.0f})" for a, m in zip(t, n)]
            print(f"  z {z:5.1f}  " + " ".join(cells))


if __name__ == "__main__":
    main()
