#!/usr/bin/env python3
"""Do the planner's hold classes hold in the simulation, at rest and under the shake?

Usage: scripts/hold_classes_at_rest.py [--quadgrasp build/quadgrasp] [--ycb DIR] [--top K]

For each DIR/*/nontextured.stl with its mass from DIR/masses.csv: `quadgrasp plan MESH --mass M`,
then `quadgrasp validate MESH --mass M --grasps PLAN --top K` (6 gravity directions, the
approach pointing down first) three times: at rest (`--shake-amplitude 0 --shake-angle 0`: lift
and hold), with the linear shake only (`--shake-angle 0`) and with the default shake (also
5 degrees about the closing axis). Prints each grasp's class, its margin (the planner's
`max_mass` over the mass) and its held fractions, then per class the tests held and, for the
first direction (approach down), the grasps held. Results: docs/validation.md, "The hold
classes at rest".
"""
import argparse
import collections
import csv
import glob
import json
import os
import subprocess
import sys
import tempfile

SETTINGS = [
    ("at rest", ["--shake-amplitude", "0", "--shake-angle", "0"]),
    ("linear shake", ["--shake-angle", "0"]),
    ("shake", []),
]


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--quadgrasp", default=os.path.join(here, "..", "build", "quadgrasp"))
    ap.add_argument("--ycb", default=os.path.join(here, "..", "..", "shared", "data", "meshes", "ycb"))
    ap.add_argument("--top", type=int, default=5)
    a = ap.parse_args()
    masses = {row[0]: row[1] for row in csv.reader(open(os.path.join(a.ycb, "masses.csv")))
              if len(row) >= 2 and not row[0].startswith("#")}
    totals = collections.defaultdict(lambda: [0, 0, 0, 0])  # tests, held, grasps, first held
    with tempfile.TemporaryDirectory() as tmp:
        for mesh in sorted(glob.glob(os.path.join(a.ycb, "*", "nontextured.stl"))):
            name = os.path.basename(os.path.dirname(mesh))
            if name not in masses:
                continue
            mass = masses[name]
            plan_path = os.path.join(tmp, name + "_plan.json")
            if run([a.quadgrasp, "plan", mesh, "--mass", mass, "-o", plan_path]) != 0:
                print(f"{name}: no feasible grasp")
                continue
            plan = json.load(open(plan_path))
            results = []
            for label, extra in SETTINGS:
                out = os.path.join(tmp, name + "_validate.json")
                run([a.quadgrasp, "validate", mesh, "--mass", mass, "--grasps", plan_path,
                     "--top", str(a.top), "-o", out] + extra)
                results.append(json.load(open(out))["grasps"])
            for i, g in enumerate(plan["grasps"][: a.top]):
                if i >= len(results[0]):
                    break
                margin = g["max_mass"] / plan["mass"]
                fractions = " ".join(f"{r[i]['held_fraction']:.2f}" for r in results)
                print(f"{name:26s} #{i + 1} {g['hold_class']:18s} margin {margin:6.2f}  held {fractions}")
                for (label, _), r in zip(SETTINGS, results):
                    d = r[i]["directions"]
                    t = totals[(g["hold_class"], label)]
                    t[0] += len(d)
                    t[1] += sum(x["result"] == "held" for x in d)
                    t[2] += 1
                    t[3] += d[0]["result"] == "held"
    print()
    for (cls, label), t in sorted(totals.items()):
        print(f"{cls:18s} {label:13s} tests {t[0]:4d} held {t[1]:4d}   "
              f"approach down: {t[3]} of {t[2]} grasps held")
    return 0


if __name__ == "__main__":
    sys.exit(main())
