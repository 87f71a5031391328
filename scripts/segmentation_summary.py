#!/usr/bin/python3
"""Per-scan summary of `quadgrasp segment` on the shared YCB scans (docs/segmentation.md).

usage: scripts/segmentation_summary.py BINARY [MESH_DIR]
Prints a Markdown table row per scan: surfaces, planes, quadrics (graspable non-planes),
surfaces of at least 3 cm^2 (a pad's area) and the largest max error among those, mm.
"""
import glob
import json
import os
import subprocess
import sys

PAD_AREA = 3e-4  # m^2

binary = sys.argv[1]
mesh_dir = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data", "meshes", "ycb")
print("| scan | surfaces | planes | graspable quadrics | >= 3 cm^2 | worst max error >= 3 cm^2 (mm) |")
print("|---|---|---|---|---|---|")
for path in sorted(glob.glob(os.path.join(mesh_dir, "*", "nontextured.stl"))):
    out = subprocess.run([binary, "segment", path], capture_output=True, text=True, check=True)
    surfaces = json.loads(out.stdout)["surfaces"]
    planes = sum(s["type"] == "plane" for s in surfaces)
    quadrics = sum(s["graspable"] and s["type"] != "plane" for s in surfaces)
    large = [s for s in surfaces if s["area"] >= PAD_AREA]
    worst = max((s["max_error"] for s in large), default=0.0)
    name = os.path.basename(os.path.dirname(path))
    print(f"| {name} | {len(surfaces)} | {planes} | {quadrics} | {len(large)} | {worst * 1e3:.2f} |")
