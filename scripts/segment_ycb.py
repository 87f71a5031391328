#!/usr/bin/env python3
"""Segment the shared YCB scans; print the table of docs/measurements.md ("Segmentation").

Usage: scripts/segment_ycb.py [--quadgrasp build/quadgrasp] [--ycb DIR] [--tolerance METRES]
                              [--largest N]

For each DIR/*/nontextured.stl: `quadgrasp segment MESH [--tolerance T]`, then one Markdown
row: the object, its surface count and its N largest surfaces (type, radii in mm for quadrics,
area in cm^2 in parentheses).
"""
import argparse
import glob
import json
import os
import subprocess
import sys

SHORT = {
    "plane": "plane",
    "ellipsoid": "ellipsoid",
    "elliptic_cylinder": "cylinder",
    "hyperboloid_one_sheet": "hyperboloid-1",
    "hyperboloid_two_sheets": "hyperboloid-2",
}


def describe(surface):
    kind = SHORT.get(surface["type"], surface["type"])
    radii = surface.get("radii")
    shape = kind
    if radii:
        shape += " " + "/".join(f"{1000 * r:.1f}" for r in radii)
    if surface["type"] != "plane" and not surface["convex"]:
        shape += " concave"
    return f"{shape} ({1e4 * surface['area']:.0f})"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quadgrasp", default="build/quadgrasp")
    p.add_argument("--ycb", default="/work/shared/data/meshes/ycb")
    p.add_argument("--tolerance", type=float, default=None)
    p.add_argument("--largest", type=int, default=4)
    a = p.parse_args()
    meshes = sorted(glob.glob(os.path.join(a.ycb, "*", "nontextured.stl")))
    if not meshes:
        sys.exit(f"segment_ycb.py: no {a.ycb}/*/nontextured.stl")
    print("| object | surfaces | largest surfaces (radii mm, area cm^2) |")
    print("| --- | --- | --- |")
    for mesh in meshes:
        command = [a.quadgrasp, "segment", mesh]
        if a.tolerance is not None:
            command += ["--tolerance", str(a.tolerance)]
        out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
        result = json.loads(out)
        surfaces = result["surfaces"]  # by decreasing area
        largest = ", ".join(describe(s) for s in surfaces[: a.largest])
        name = os.path.basename(os.path.dirname(mesh))
        print(f"| {name} | {result['surface_count']} | {largest} |")


if __name__ == "__main__":
    main()
