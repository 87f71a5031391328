#!/usr/bin/env python3
"""Summarise a plan's rim (wall) postures by the closing axis's tilt and the TCP's height.

Usage: /usr/bin/python3 scripts/wall_postures.py MESH.stl PLAN.json
  (PLAN.json from `quadgrasp plan MESH --mass KG --all-postures -o PLAN.json`)

The object's axis is vertical through its rim circle (wall_section.py). Per tilt (the outward
closing axis's elevation, degrees, rounded) the feasible and force-closure counts; per (tilt,
TCP height mm) the best rated posture: mass held approaching down and in every orientation (g),
width (mm), force closure, and each contact's centre of pressure (radius, height mm) with its
normal's angle to the closing axis (degrees).
"""
import collections
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wall_section import load_stl, rim_circle  # noqa: E402


def main():
    mesh, plan = sys.argv[1], sys.argv[2]
    centre, _ = rim_circle(load_stl(mesh))
    grasps = json.load(open(plan))["grasps"]
    counts = collections.defaultdict(lambda: [0, 0])
    best = {}
    for g in grasps:
        if g.get("kind") != "wall" or g["rejection"] is not None or "epsilon" not in g:
            continue
        tcp = np.array(g["tcp"]["matrix"])
        x, t = tcp[:3, 0], tcp[:3, 3]
        radial = np.r_[t[:2] - centre, 0.0]
        radial /= np.linalg.norm(radial)
        outward = x if x @ radial > 0 else -x
        tilt = round(np.degrees(np.arcsin(outward[2])))
        counts[tilt][0] += 1
        counts[tilt][1] += bool(g.get("force_closure"))
        key = (tilt, round(t[2] * 1e3))
        held = (g["max_mass_approach_down"] * 1e3, g["max_mass"] * 1e3)
        if key not in best or held > best[key][0]:
            cops = []
            for c in g["contacts"]:
                p = np.array(c["center_of_pressure"])
                angle = np.degrees(np.arccos(min(1.0, abs(np.array(c["normal"]) @ x))))
                cops.append(f"r {np.linalg.norm(p[:2] - centre) * 1e3:.1f} z {p[2] * 1e3:.1f} n {angle:.0f}")
            best[key] = (held, g["width"] * 1e3, bool(g.get("force_closure")), cops)
    for tilt in sorted(counts):
        print(f"tilt {tilt:+d} deg: {counts[tilt][0]} feasible, {counts[tilt][1]} force closure")
    for (tilt, z), (held, width, fc, cops) in sorted(best.items()):
        print(f"  tilt {tilt:+d} tcp z {z} mm: holds {held[0]:.0f} g down / {held[1]:.0f} g every, "
              f"width {width:.2f} mm, fc {fc}; " + "; ".join(cops))


if __name__ == "__main__":
    main()
