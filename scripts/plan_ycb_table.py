#!/usr/bin/env python3
"""Plan the shared YCB scans with their measured masses; print the table of docs/executable-grasps.md.

Usage: /usr/bin/python3 scripts/plan_ycb_table.py [--quadgrasp build/quadgrasp] [--ycb DIR]
                                                   [--gripper franka] [-- EXTRA PLAN OPTIONS]

For each DIR/*/nontextured.stl with a mass in DIR/masses.csv:
`quadgrasp plan MESH --gripper G --mass KG --top 5 --out PLAN [EXTRA]`. Prints per object its
narrowest width over 2,000 directions (the vertices' extent; an object "fits" the gripper when
that plus the 2 mm margin is at most its opening), whether a feasible grasp exists, and the
first-ranked grasp: kind, placement, width, hold class, the mass it holds in every orientation
and approaching down, and its score. Last lines: how many fitting objects have a feasible grasp
and how many have a first-ranked grasp that holds the weight (class every_orientation or
approach_down); whether the top 5 of each scan and of the demo (`quadgrasp plan` without a
mesh) are pairwise distinct by the suppression rule (TCPs at least 10 mm apart or approaches at
least 20 degrees apart; plan.hpp). Exit status 1 if a top 5 is not.
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

MARGIN = 0.002  # m, ScreeningOptions::width_margin
DUPLICATE_DISTANCE = 0.010  # m, PlanOptions::duplicate_distance
DUPLICATE_ANGLE = np.radians(20.0)  # PlanOptions::duplicate_angle
OPENING = {"franka": 0.080, "robotiq_2f85": 0.085}


def stl_vertices(path):
    """Vertices of a binary or ASCII STL (metres as stored)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:5] == b"solid" and b"facet" in data[:512]:
        pts = [list(map(float, line.split()[1:4])) for line in data.decode().splitlines()
               if line.strip().startswith("vertex")]
        return np.array(pts)
    n = int.from_bytes(data[80:84], "little")
    rec = np.frombuffer(data[84:84 + 50 * n], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                                              ("a", "<u2")]))
    return rec["v"].reshape(-1, 3).astype(float)


def narrowest_width(v, directions=2000):
    """Smallest extent of the vertices over a Fibonacci sphere of directions (m)."""
    i = np.arange(directions) + 0.5
    phi = np.arccos(1 - i / directions)  # hemisphere: widths are symmetric
    theta = np.pi * (1 + 5 ** 0.5) * i
    d = np.stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)], 1)
    p = v @ d.T
    return float((p.max(0) - p.min(0)).min())


def not_distinct(grasps):
    """Pairs (rank, rank) of the listed grasps that are near-duplicates by the suppression rule."""
    out = []
    for i, a in enumerate(grasps):
        for b in grasps[i + 1:]:
            ta, tb = np.array(a["tcp"]["position"]), np.array(b["tcp"]["position"])
            za = np.array(a["tcp"]["matrix"])[:3, 2]
            zb = np.array(b["tcp"]["matrix"])[:3, 2]
            angle = np.arccos(np.clip(za @ zb / np.linalg.norm(za) / np.linalg.norm(zb), -1, 1))
            if np.linalg.norm(ta - tb) <= DUPLICATE_DISTANCE and angle <= DUPLICATE_ANGLE:
                out.append((a["rank"], b["rank"]))
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quadgrasp", default="build/quadgrasp")
    p.add_argument("--ycb", default="/work/shared/data/meshes/ycb")
    p.add_argument("--gripper", default="franka")
    p.add_argument("extra", nargs="*")
    a = p.parse_args()
    masses = {}
    with open(os.path.join(a.ycb, "masses.csv")) as f:
        for row in csv.reader(line for line in f if not line.startswith("#")):
            if row and row[0] != "object":
                masses[row[0]] = float(row[1])
    opening = OPENING.get(a.gripper, 0.080)
    print("| object | mass g | narrowest mm | fits | feasible | distinct | top grasp | placement "
          "| width mm | hold class | holds g (every / down) | score |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    fitting = feasible_fitting = holding = 0
    duplicates = {}
    with tempfile.TemporaryDirectory() as tmp:
        for mesh in sorted(glob.glob(os.path.join(a.ycb, "*", "nontextured.stl"))):
            name = os.path.basename(os.path.dirname(mesh))
            if name not in masses:
                continue
            width = narrowest_width(stl_vertices(mesh))
            fits = width + MARGIN <= opening
            out = os.path.join(tmp, name + ".json")
            r = subprocess.run([a.quadgrasp, "plan", mesh, "--gripper", a.gripper, "--mass",
                                str(masses[name]), "--top", "5", "--out", out] + a.extra,
                               capture_output=True, text=True)
            if r.returncode not in (0, 5):
                sys.exit(f"{name}: quadgrasp plan exited {r.returncode}: {r.stderr}")
            j = json.load(open(out))
            duplicates[name] = not_distinct(j["grasps"][:5])
            s = j["summary"]
            fitting += fits
            row = [name, f"{masses[name] * 1000:.0f}", f"{width * 1000:.0f}", "yes" if fits else "no",
                   str(s["feasible"]), str(s["distinct"])]
            if j["grasps"]:
                g = j["grasps"][0]
                feasible_fitting += fits
                holds = g["hold_class"] != "none"
                holding += fits and holds
                row += [f"{g['kind']} {g['surfaces']}", g["placement"], f"{g['width'] * 1000:.1f}",
                        g["hold_class"],
                        f"{g['max_mass'] * 1000:.0f} / {g['max_mass_approach_down'] * 1000:.0f}",
                        f"{g['score']:.4f}"]
            else:
                row += ["none", "", "", "", "", ""]
            print("| " + " | ".join(row) + " |")
    print(f"\n{feasible_fitting} of {fitting} objects that fit the {opening * 1000:.0f} mm opening "
          f"have a feasible grasp; on {holding} the first-ranked grasp holds the weight.")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "demo.json")
        r = subprocess.run([a.quadgrasp, "plan", "--gripper", a.gripper, "--top", "5", "--out", out]
                           + a.extra, capture_output=True, text=True)
        if r.returncode not in (0, 5):
            sys.exit(f"demo: quadgrasp plan exited {r.returncode}: {r.stderr}")
        duplicates["demo"] = not_distinct(json.load(open(out))["grasps"][:5])
    bad = {k: v for k, v in duplicates.items() if v}
    print(f"Top 5 pairwise distinct (TCP >= 10 mm apart or approach >= 20 deg) on "
          f"{len(duplicates) - len(bad)} of {len(duplicates)} plans (the scans and the demo)"
          + (f"; not on: {bad}" if bad else "."))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
