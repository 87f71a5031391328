#!/usr/bin/python3
"""Plan and validate generated shapes that nobody tuned the planner on, standing on a table.

Usage: /usr/bin/python3 scripts/generated_shapes.py [--quadgrasp build/quadgrasp]
           [--gripper franka] [--out DIR] [--top 3] [--jobs 2] [NAME...]

Writes each shape (numpy only; binary STL in millimetres, resting on z = 0) to DIR (default: a
temporary folder), runs `quadgrasp plan MESH --unit mm --support lowest --gripper G` (mass from
the volume at 1000 kg/m^3, or the shape's own), then `quadgrasp validate` on the best --top
grasps (6 gravity directions each), and prints a table: the plan's exit status, feasible count,
first-ranked grasp (kind, width, hold class, the mass it holds in every orientation and
approaching down) and the directions held out of those tested, per grasp rank.
The shapes: solids of revolution (cone, sphere, capsule, bottle, wine glass, disk, lying rod
and pencil, a bowl, a cup with a handle), prisms and boxes (hexagonal prism, cube, tall box,
plate, 10 mm die, L-bracket, square pyramid), a torus and a thin-walled tray.
"""
import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile

import numpy as np


def write_stl(path, triangles):
    t = np.asarray(triangles, dtype=np.float64)
    with open(path, "wb") as f:
        f.write(b"\0" * 80)
        f.write(struct.pack("<I", len(t)))
        for a, b, c in t:
            n = np.cross(b - a, c - a)
            length = np.linalg.norm(n)
            n = n / length if length > 0 else n
            f.write(struct.pack("<12fH", *n, *a, *b, *c, 0))


def revolve(profile, slices=96):
    """A closed solid of revolution about z: profile (r, z) from the axis to the axis."""
    out = []
    th = np.linspace(0, 2 * np.pi, slices, endpoint=False)
    ring = lambda r, z, a: np.array([r * np.cos(a), r * np.sin(a), z])
    for (r0, z0), (r1, z1) in zip(profile[:-1], profile[1:]):
        for j in range(slices):
            a0, a1 = th[j], th[(j + 1) % slices]
            if r0 > 0:
                out.append([ring(r0, z0, a0), ring(r0, z0, a1), ring(r1, z1, a1)])
            if r1 > 0:
                out.append([ring(r0, z0, a0), ring(r1, z1, a1), ring(r1, z1, a0)])
    return out


def subdivide(triangles, levels):
    for _ in range(levels):
        finer = []
        for a, b, c in map(lambda t: [np.asarray(p) for p in t], triangles):
            ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
            finer += [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]
        triangles = finer
    return triangles


def box(size, centre, levels=3):
    h, c = np.asarray(size) / 2, np.asarray(centre)
    v = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h + c
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return subdivide([t for a, b, c_, d in quads for t in ([v[a], v[b], v[c_]], [v[a], v[c_], v[d]])],
                     levels)


def torus(big, small, n=96, m=48, z=0.0):
    p = lambda i, j: np.array([(big + small * np.cos(2 * np.pi * j / m)) * np.cos(2 * np.pi * i / n),
                               (big + small * np.cos(2 * np.pi * j / m)) * np.sin(2 * np.pi * i / n),
                               z + small * np.sin(2 * np.pi * j / m)])
    return [t for i in range(n) for j in range(m)
            for t in ([p(i, j), p(i + 1, j), p(i + 1, j + 1)], [p(i, j), p(i + 1, j + 1), p(i, j + 1)])]


def prism(polygon, height):
    """A convex polygon (counter-clockwise, mm) extruded from z = 0 to height."""
    pts = [np.asarray(p, dtype=float) for p in polygon]
    c = sum(pts) / len(pts)
    out = []
    for p, q in zip(pts, pts[1:] + pts[:1]):
        p0, q0, p1, q1 = [np.array([*v, z]) for v, z in ((p, 0), (q, 0), (p, height), (q, height))]
        out += [[p0, q0, q1], [p0, q1, p1], [np.array([*c, 0]), q0, p0], [np.array([*c, height]), p1, q1]]
    return subdivide(out, 2)


def lying(triangles, along_z_length, radius):
    """A solid of revolution about z laid along x, centred, resting on z = 0."""
    return [[np.array([p[2] - along_z_length / 2, p[1], radius - p[0]]) for p in t] for t in triangles]


def lbracket(leg, width, thickness):
    poly = [(0, 0), (leg, 0), (leg, thickness), (thickness, thickness), (thickness, leg), (0, leg)]
    p = [np.array(v, dtype=float) for v in poly]
    out = []
    for a, b in zip(p, p[1:] + p[:1]):
        A, B = np.array([a[0], 0, a[1]]), np.array([b[0], 0, b[1]])
        C, D = np.array([b[0], width, b[1]]), np.array([a[0], width, a[1]])
        out += [[A, D, C], [A, C, B]]
    for i, j, k in [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5)]:
        out.append([np.array([p[i][0], 0, p[i][1]]), np.array([p[j][0], 0, p[j][1]]),
                    np.array([p[k][0], 0, p[k][1]])])
        out.append([np.array([p[i][0], width, p[i][1]]), np.array([p[k][0], width, p[k][1]]),
                    np.array([p[j][0], width, p[j][1]])])
    return subdivide(out, 3)


def pyramid(half, height):
    apex = np.array([0, 0, height])
    base = [np.array([x, y, 0.0]) for x, y in ((half, -half), (half, half), (-half, half), (-half, -half))]
    out = [[base[i], base[(i + 1) % 4], apex] for i in range(4)]
    return subdivide(out + [[base[0], base[2], base[1]], [base[0], base[3], base[2]]], 4)


def sphere(r, n=64):
    t = np.linspace(0, np.pi, n)
    prof = [(r * np.sin(a), r - r * np.cos(a)) for a in t]
    return revolve([(0.0, 0.0)] + prof[1:-1] + [(0.0, 2 * r)], 2 * n)


def cup_with_handle():
    outer, inner, height, base = 40.0, 37.5, 90.0, 4.0
    cup = revolve([(0, 0), (outer, 0), (outer, height), (inner, height), (inner, base), (0, base)])
    n, m, ring, tube = 48, 16, 22.0, 5.0

    def p(i, j):
        u, v = -np.pi / 2 + np.pi * i / n, 2 * np.pi * j / m
        rr = ring + tube * np.cos(v)
        return np.array([outer - 8 + rr * np.cos(u), tube * np.sin(v), 45 + rr * np.sin(u)])

    handle = [t for i in range(n) for j in range(m)
              for t in ([p(i, j), p(i + 1, j), p(i + 1, j + 1)], [p(i, j), p(i + 1, j + 1), p(i, j + 1)])]
    return cup + handle


def bowl():
    outside = [(30 + 45 * np.sin(t), 45 - 45 * np.cos(t)) for t in np.linspace(0.05, np.pi / 2, 20)]
    inside = [(30 + 42 * np.sin(t), 48 - 42 * np.cos(t)) for t in np.linspace(np.pi / 2, 0.05, 20)]
    return revolve([(0, 0), (30, 0)] + outside + [(72, 45)] + inside + [(0, 6)])


def tray(w=120.0, d=80.0, h=30.0, t=3.0, cell=5.0):
    """An open tray, walls and bottom t thick, each rectangle (outside, rim, inside) meshed on
    its own cell grid, so that the grids do not meet along the rim's inner edge (T-junctions,
    as exported meshes often have: the mesh is open there)."""
    def quad(p0, p1, p2, p3):
        p0, p1, p2, p3 = map(np.asarray, (p0, p1, p2, p3))
        nu = max(1, int(np.ceil(np.linalg.norm(p1 - p0) / cell)))
        nv = max(1, int(np.ceil(np.linalg.norm(p3 - p0) / cell)))
        at = lambda i, j: p0 + (p1 - p0) * i / nu + (p3 - p0) * j / nv
        return [t for i in range(nu) for j in range(nv)
                for t in ([at(i, j), at(i + 1, j), at(i + 1, j + 1)],
                          [at(i, j), at(i + 1, j + 1), at(i, j + 1)])]

    o = [(0, 0), (w, 0), (w, d), (0, d)]
    n = [(t, t), (w - t, t), (w - t, d - t), (t, d - t)]
    tris = quad([0, 0, 0], [0, d, 0], [w, d, 0], [w, 0, 0])  # bottom
    tris += quad([t, t, t], [w - t, t, t], [w - t, d - t, t], [t, d - t, t])  # the inside's floor
    for i in range(4):
        j = (i + 1) % 4
        tris += quad([*o[i], 0], [*o[j], 0], [*o[j], h], [*o[i], h])  # outer wall
        tris += quad([*o[i], h], [*o[j], h], [*n[j], h], [*n[i], h])  # rim
        tris += quad([*n[i], h], [*n[j], h], [*n[j], t], [*n[i], t])  # inner wall
    return tris


# name: (triangles in mm, mass in kg or None for 1000 kg/m^3)
SHAPES = {
    "cone": lambda: (revolve([(0, 0), (30, 0), (0, 80)]), None),
    "torus": lambda: (torus(35, 10, z=10), None),
    "hexagonal_prism": lambda: (prism([(20 * np.cos(a), 20 * np.sin(a))
                                       for a in np.arange(6) * np.pi / 3 + np.pi / 6], 100), None),
    "l_bracket": lambda: (lbracket(60, 40, 5), None),
    "cube_50": lambda: (box((50, 50, 50), (0, 0, 25), 4), None),
    "tall_box": lambda: (box((40, 60, 180), (0, 0, 90)), None),
    "plate_lying": lambda: (box((120, 80, 12), (0, 0, 6)), None),
    "die_10": lambda: (box((10, 10, 10), (0, 0, 5), 2), 0.004),
    "square_pyramid": lambda: (pyramid(30, 50), None),
    "cylinder_lying": lambda: (lying(revolve([(0, 0), (20, 0), (20, 150), (0, 150)]), 150, 20), None),
    "rod_12_lying": lambda: (lying(revolve([(0, 0), (6, 0), (6, 200), (0, 200)], 32), 200, 6), None),
    "pencil_lying": lambda: (lying(revolve([(0, 0), (4, 0), (4, 150), (0, 150)], 24), 150, 4), 0.02),
    "disk": lambda: (revolve([(0, 0), (50, 0), (50, 8), (0, 8)]), None),
    "sphere_60": lambda: (sphere(30), None),
    "capsule": lambda: (revolve([(15 * np.sin(t), 15 - 15 * np.cos(t)) for t in np.linspace(0, np.pi / 2, 16)]
                                + [(15 * np.cos(t), 105 + 15 * np.sin(t))
                                   for t in np.linspace(0, np.pi / 2, 16)]), None),
    "bottle": lambda: (revolve([(0, 0), (35, 0), (35, 150), (12, 190), (12, 215), (0, 215)]), 0.4),
    "wine_glass": lambda: (revolve([(0, 0), (35, 0), (35, 3), (4, 6), (4, 90), (30, 110), (40, 160),
                                    (37, 160), (27, 112), (0, 100)]), None),
    "bowl": lambda: (bowl(), 0.3),
    "cup_with_handle": lambda: (cup_with_handle(), 0.3),
    "tray": lambda: (tray(), 0.1),
}


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quadgrasp", default="build/quadgrasp")
    ap.add_argument("--gripper", default="franka")
    ap.add_argument("--out")
    ap.add_argument("--top", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("names", nargs="*")
    args = ap.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="quadgrasp_shapes_")
    os.makedirs(out, exist_ok=True)
    names = args.names or list(SHAPES)
    print(f"gripper {args.gripper}, --support lowest; validate: best {args.top}, 6 directions each\n")
    print("| shape | faces | exit | feasible | top grasp, width mm | hold class | holds g every / down (object) "
          "| held directions by rank |")
    print("|---|---|---|---|---|---|---|---|")
    for name in names:
        triangles, mass = SHAPES[name]()
        mesh = os.path.join(out, name + ".stl")
        write_stl(mesh, triangles)
        plan = os.path.join(out, name + ".plan.json")
        cmd = [args.quadgrasp, "plan", mesh, "--unit", "mm", "--support", "lowest",
               "--gripper", args.gripper, "--top", str(args.top), "-o", plan]
        if mass:
            cmd += ["--mass", str(mass)]
        r = run(cmd)
        row = [name, str(len(triangles)), str(r.returncode)]
        if r.returncode != 0:
            print("| " + " | ".join(row + ["0", "-", "-", "-", "-"]) + " |", flush=True)
            continue
        j = json.load(open(plan))
        g = j["grasps"][0]
        held = "-"
        cmd = [args.quadgrasp, "validate", mesh, "--unit", "mm", "--grasps", plan, "--gripper",
               args.gripper, "--top", str(args.top), "-j", str(args.jobs), "-o",
               os.path.join(out, name + ".validate.json")]
        if mass:
            cmd += ["--mass", str(mass)]
        v = run(cmd)
        if v.returncode == 0:
            vj = json.load(open(os.path.join(out, name + ".validate.json")))
            held = ", ".join(f"{sum(d['result'] == 'held' for d in x['directions'])}/{len(x['directions'])}"
                             for x in vj["grasps"])
        row += [str(j["summary"]["feasible"]), f"{g['kind']} {1000 * g['width']:.1f}", g["hold_class"],
                f"{1000 * g['max_mass']:.0f} / {1000 * g['max_mass_approach_down']:.0f} "
                f"({1000 * j['mass']:.0f})", held]
        print("| " + " | ".join(row) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
