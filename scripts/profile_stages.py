#!/usr/bin/env python3
"""Instruction counts per stage of `quadgrasp plan`, from valgrind's callgrind.

    /usr/bin/python3 scripts/profile_stages.py MESH [PLAN OPTIONS...]

Runs build/quadgrasp plan MESH ... under callgrind (instruction counts do not depend on the
machine's load: the same binary and input give the same count) and prints a Markdown table of
the inclusive count of each stage's function, in millions and as a share of the whole process.
A stage missing from the table was inlined into its caller. Needs valgrind.
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = os.path.join(ROOT, "build", "quadgrasp")

# (stage, function as callgrind names it), in pipeline order; indented rows are parts of the
# row above them.
STAGES = [
    ("load (read, weld, clean, orient)", "quadgrasp::load_mesh("),
    ("  weld", "quadgrasp::weld_vertices("),
    ("  drop bad faces", "quadgrasp::drop_bad_faces("),
    ("  orient", "quadgrasp::orient_outward("),
    ("topology", "quadgrasp::compute_topology("),
    ("mass properties", "quadgrasp::compute_mass_properties("),
    ("object model", "quadgrasp::build_object_model("),
    ("  ray-cast BVH (Embree)", "quadgrasp::build_mesh_bvh("),
    ("convex hulls (Qhull: the object's and the wrench spaces')", "quadgrasp::convex_hull("),
    ("segmentation", "quadgrasp::segment("),
    ("  face moments", "quadgrasp::segmentation::face_moments("),
    ("  clustering", "quadgrasp::segmentation::cluster_faces("),
    ("  describe surfaces", "quadgrasp::segmentation::describe_clusters("),
    ("posture search (screening inside)", "quadgrasp::PostureSearch::search("),
    ("screening (all placements)", "quadgrasp::screen_candidate("),
    ("  collision (gripper boxes)", "quadgrasp::box_intersects_solid("),
    ("  pads closing on the mesh", "quadgrasp::pad_gap_field("),
    ("rating", "quadgrasp::rate_posture("),
    ("  contacts on the mesh", "quadgrasp::rate_contact_on_mesh("),
    ("JSON", "quadgrasp::to_json("),
    ("whole plan command", "quadgrasp::cli::register_plan_command("),
]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out, BINARY, "plan",
               sys.argv[1], *sys.argv[2:], "-o", os.path.join(tmp, "plan.json")]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if run.returncode not in (0, 5):
            sys.exit("plan failed:\n" + run.stderr[-2000:])
        total = int(re.search(r"Collected : (\d+)", run.stderr).group(1))
        annotated = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100",
                                    out], capture_output=True, text=True).stdout
    counts = {}
    for line in annotated.splitlines():
        m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+\S*?:(.*)$", line)
        if not m:
            continue
        n = int(m.group(1).replace(",", ""))
        for _, fn in STAGES:
            if fn in m.group(2) and "'" not in m.group(2).split("(")[0]:
                counts[fn] = max(counts.get(fn, 0), n)
    print(f"`quadgrasp plan {' '.join(sys.argv[1:])}`: {total / 1e6:.0f} M instructions\n")
    print("| stage | M instructions | share |")
    print("|---|---|---|")
    for stage, fn in STAGES:
        if fn in counts:
            print(f"| {stage} | {counts[fn] / 1e6:.1f} | {100.0 * counts[fn] / total:.1f}% |")


if __name__ == "__main__":
    main()
