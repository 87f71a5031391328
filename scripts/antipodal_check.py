#!/usr/bin/python3
"""An independent antipodal grasp sampler (the Dex-Net / GPD kind), to check quadgrasp's coverage.

For each mesh: sample surface points (area-weighted, numpy's PCG64 with a fixed seed), cast
from each along the inward face normal, and then along directions drawn inside the friction
cone about it (Dex-Net 1.0's sampler: Mahler et al., ICRA 2016), to the face the line leaves
the object through; keep, per point, the first line no wider than the opening (minus the 2 mm
margin) whose far normal lies inside the friction cone too, try 8 approach directions about the closing axis, and test the gripper's boxes (pads
without the 1 mm they may indent, fingers, palm: the gripper.hpp model) against the mesh's
triangles by the separating-axis test (Akenine-Moller 2001). Then run `quadgrasp plan` on
the same mesh and report whether it found a feasible grasp.

Usage: scripts/antipodal_check.py QUADGRASP_CLI GRIPPER.yaml MESH [MESH...] [--mass-csv CSV]
Prints one line per mesh: name, sampler's collision-free grasps, quadgrasp's feasible grasps,
and "ok" when the sampler finding one implies quadgrasp does. Exit status 1 if any is not ok.
"""
import json
import os
import struct
import subprocess
import sys

import numpy as np

SAMPLES = 400
CONE_DIRECTIONS = 4  # lines per point drawn inside the friction cone, after the normal
APPROACHES = 8
WIDTH_MARGIN = 0.002  # m, ScreeningOptions::width_margin
CONTACT_ALLOWANCE = 0.001  # m, ScreeningOptions::contact_allowance
SEED = 13


def load_mesh(path):
    """Triangles (n, 3, 3) in metres from a binary/ASCII STL or an OBJ."""
    data = open(path, "rb").read()
    if path.lower().endswith(".stl"):
        if data[:5] == b"solid" and b"facet" in data[:1000]:
            v = [list(map(float, l.split()[1:4])) for l in data.decode().splitlines()
                 if l.strip().startswith("vertex")]
            return np.array(v).reshape(-1, 3, 3)
        n = struct.unpack("<I", data[80:84])[0]
        rec = np.frombuffer(data[84:84 + 50 * n], dtype=np.dtype(
            [("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
        return rec["v"].astype(np.float64)
    verts, faces = [], []
    for line in data.decode().splitlines():
        p = line.split()
        if not p:
            continue
        if p[0] == "v":
            verts.append(list(map(float, p[1:4])))
        elif p[0] == "f":
            idx = [int(q.split("/")[0]) - 1 for q in p[1:]]
            for k in range(1, len(idx) - 1):
                faces.append([idx[0], idx[k], idx[k + 1]])
    return np.array(verts)[np.array(faces)]


def read_gripper(path):
    g = {}
    for line in open(path):
        line = line.split("#")[0].strip()
        if ":" not in line:
            continue
        k, v = [s.strip() for s in line.split(":", 1)]
        if v.startswith("["):
            g[k] = [float(x) for x in v.strip("[]").split(",")]
        else:
            try:
                g[k] = float(v)
            except ValueError:
                g[k] = v
    return g


def boxes(g, opening):
    """(centre, half extents) of the gripper's boxes in the TCP frame (gripper.hpp)."""
    tip = 0.5 * g["pad_height"]
    root = tip - g["finger_length"]
    out = []
    kept = g["pad_thickness"] - CONTACT_ALLOWANCE
    for side in (-1, 1):
        out.append((np.array([side * (0.5 * opening + CONTACT_ALLOWANCE + 0.5 * kept), 0, 0]),
                    np.array([0.5 * kept, 0.5 * g["pad_width"], 0.5 * g["pad_height"]])))
        out.append((np.array([side * (0.5 * opening + g["pad_thickness"] + 0.5 * g["finger_thickness"]),
                              0, 0.5 * (tip + root)]),
                    np.array([0.5 * g["finger_thickness"], 0.5 * g["pad_width"], 0.5 * g["finger_length"]])))
    out.append((np.array([0, 0, root - 0.5 * g["palm_size"][2]]), 0.5 * np.array(g["palm_size"])))
    return out


def box_hits_triangles(tri, half):
    """Separating-axis test of triangles (n, 3, 3), in the box frame, against the box."""
    lo, hi = tri.min(axis=1), tri.max(axis=1)
    cand = np.all(hi >= -half, axis=1) & np.all(lo <= half, axis=1)
    t = tri[cand]
    if len(t) == 0:
        return False
    e = np.stack([t[:, 1] - t[:, 0], t[:, 2] - t[:, 1], t[:, 0] - t[:, 2]], axis=1)
    axes = [np.cross(e[:, 0], e[:, 1])]
    for i in range(3):
        unit = np.zeros(3)
        unit[i] = 1.0
        for j in range(3):
            axes.append(np.cross(np.broadcast_to(unit, e[:, j].shape), e[:, j]))
    separated = np.zeros(len(t), dtype=bool)
    for a in axes:
        p = np.einsum("nkd,nd->nk", t, a)
        r = np.abs(a) @ half
        separated |= (p.min(axis=1) > r + 1e-12) | (p.max(axis=1) < -r - 1e-12)
    return bool(np.any(~separated))


def ray_hits(tri, origin, d):
    """Moller-Trumbore: (t, face index) of every hit of the ray origin + t d, t > 0."""
    v0, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    p = np.cross(d, e2)
    det = np.einsum("nd,nd->n", e1, p)
    ok = np.abs(det) > 1e-18
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = origin - v0
    u = np.einsum("nd,nd->n", s, p) * inv
    q = np.cross(s, e1)
    v = (q @ d) * inv
    t = np.einsum("nd,nd->n", e2, q) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-6)
    idx = np.nonzero(hit)[0]
    return t[idx], idx


def inside(tri, point):
    """Parity of crossings along a generic direction."""
    t, _ = ray_hits(tri, point, np.array([0.5773, 0.5921, 0.5623]) / np.linalg.norm([0.5773, 0.5921, 0.5623]))
    return len(t) % 2 == 1


def sampler(tri, g):
    rng = np.random.Generator(np.random.PCG64(SEED))
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(normals, axis=1)
    good = area > 0
    normals[good] /= (2 * area[good])[:, None]
    faces = rng.choice(len(tri), size=SAMPLES, p=area / area.sum())
    r1, r2 = rng.random(SAMPLES), rng.random(SAMPLES)
    cone = np.cos(np.arctan(g["friction"]))
    limit = g["max_width"] - WIDTH_MARGIN
    found = 0
    half_angle = np.arctan(g["friction"])
    for f, a, b in zip(faces, r1, r2):
        s = np.sqrt(a)
        p = (1 - s) * tri[f, 0] + s * (1 - b) * tri[f, 1] + s * b * tri[f, 2]
        inward = -normals[f]
        e0 = np.cross(inward, [1, 0, 0] if abs(inward[0]) < 0.9 else [0, 1, 0])
        e0 /= np.linalg.norm(e0)
        e1 = np.cross(inward, e0)
        lines = [inward]
        for _ in range(CONE_DIRECTIONS):  # uniform over the cone's solid angle
            cos_t = 1 - rng.random() * (1 - np.cos(half_angle))
            phi = 2 * np.pi * rng.random()
            sin_t = np.sqrt(max(0.0, 1 - cos_t * cos_t))
            lines.append(cos_t * inward + sin_t * (np.cos(phi) * e0 + np.sin(phi) * e1))
        x = far = t = None
        for line in lines:
            t, idx = ray_hits(tri, p, line)
            hit = None
            for k in np.argsort(t):
                if idx[k] != f and normals[idx[k]] @ line > 0:
                    hit = k
                    break
            if hit is None or t[hit] > limit or t[hit] < g["min_width"]:
                continue
            if normals[idx[hit]] @ line < cone:
                continue
            x, far = line, hit
            break
        if x is None:
            continue
        q = p + t[far] * x
        centre, width = 0.5 * (p + q), t[far]
        r0 = np.cross(x, [1, 0, 0] if abs(x[0]) < 0.9 else [0, 1, 0])
        r0 /= np.linalg.norm(r0)
        r1v = np.cross(x, r0)
        for k in range(APPROACHES):
            phi = 2 * np.pi * k / APPROACHES
            z = np.cos(phi) * r0 + np.sin(phi) * r1v
            rot = np.stack([x, np.cross(z, x), z], axis=1)  # TCP axes as columns
            local = (tri - centre) @ rot  # triangles in the TCP frame
            free = True
            for c, half in boxes(g, width):
                if box_hits_triangles(local - c, half) or inside(tri, centre + rot @ c):
                    free = False
                    break
            if free:
                found += 1
    return found


def main():
    args = sys.argv[1:]
    masses = {}
    if "--mass-csv" in args:
        i = args.index("--mass-csv")
        for line in open(args[i + 1]):
            if "," in line and not line.startswith(("#", "object")):
                k, v = line.strip().split(",")
                masses[k] = float(v)
        del args[i:i + 2]
    cli, gripper_path, meshes = args[0], args[1], args[2:]
    g = read_gripper(gripper_path)
    bad = 0
    for path in meshes:
        tri = load_mesh(path)
        found = sampler(tri, g)
        name = os.path.basename(os.path.dirname(path)) or path
        cmd = [cli, "plan", path, "--gripper", gripper_path, "--top", "1", "--out", os.devnull]
        if name in masses:
            cmd += ["--mass", str(masses[name])]
        run = subprocess.run(cmd, capture_output=True, text=True)
        feasible = 0
        for line in run.stderr.splitlines():
            if " postures, " in line and " feasible" in line:
                feasible = int(line.split(" postures, ")[1].split()[0])
        ok = found == 0 or feasible > 0
        bad += 0 if ok else 1
        print(f"{name}\tsampler {found}\tquadgrasp {feasible}\t{'ok' if ok else 'NOT OK'}", flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
