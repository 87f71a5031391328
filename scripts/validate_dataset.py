#!/usr/bin/env python3
"""The truth study: plan and validate every mesh of any folders, with both protocols, at the
gripper's grip force and at a weak one; print Markdown tables per object and in total.

Usage: scripts/validate_dataset.py FOLDER... [--quadgrasp build/quadgrasp] [--gripper franka]
           [--top 5] [--directions 1] [--weak-force 2] [--masses CSV] [--jobs 1] [--out FILE]

Meshes: every *.stl, *.obj, *.ply, *.off under each FOLDER (recursively); where one directory
holds several, the first of its *.stl (else the first file) in name order, so a YCB folder
(OBJECT/nontextured.stl + textured.obj) counts each object once. An object is named by its
file's stem, or by its directory when the stem is generic (nontextured, textured, model, mesh).
Masses: CSV lines `object,mass_kg` (comment lines start with #) from --masses, else from a
masses.csv in the FOLDER; an object listed there is validated with --mass, others at the
planner's density (1000 kg/m^3).

Per object: `quadgrasp plan MESH --gripper G --out PLAN`, then for each force (the gripper's,
then --weak-force) `quadgrasp validate MESH --grasps PLAN --top K --directions D --protocol
both [--grip-force F] [--mass M]`. A grasp's verdict under a protocol is `held` when every
direction held, else its first other result; "judged" counts held, slipped, dropped and on_palm.
Spearman's rank correlation (average ranks for ties) between the plan's score and each grasp's
held fraction, within each object and pooled over all.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from validate_ycb import spearman  # noqa: E402  (one definition of the statistic)

MESH_EXTENSIONS = (".stl", ".obj", ".ply", ".off")
GENERIC_STEMS = {"nontextured", "textured", "model", "mesh", "google_16k"}
JUDGED = {"held", "slipped", "dropped", "on_palm"}
PROTOCOLS = ("shake", "tug")


def find_meshes(folder):
    found = {}
    for root, _dirs, files in os.walk(folder):
        meshes = sorted(f for f in files if f.lower().endswith(MESH_EXTENSIONS))
        if not meshes:
            continue
        stl = [f for f in meshes if f.lower().endswith(".stl")]
        chosen = (stl or meshes)[0]
        stem = os.path.splitext(chosen)[0]
        name = os.path.basename(root) if stem.lower() in GENERIC_STEMS else stem
        if len(meshes) > 1 and stem.lower() not in GENERIC_STEMS:
            # several distinct meshes in one directory: each is an object
            for f in meshes:
                found[os.path.splitext(f)[0]] = os.path.join(root, f)
            continue
        found[name] = os.path.join(root, chosen)
    return [(k, found[k]) for k in sorted(found)]


def read_masses(path):
    masses = {}
    if not path or not os.path.exists(path):
        return masses
    with open(path) as f:
        for row in csv.reader(line for line in f if not line.startswith("#")):
            if len(row) >= 2:
                try:
                    masses[row[0].strip()] = float(row[1])
                except ValueError:
                    pass  # the header
    return masses


def run(command):
    r = subprocess.run(command, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def verdict(directions, protocol):
    results = [d["result"] for d in directions if d.get("protocol", "shake") == protocol]
    if not results:
        return None
    others = [r for r in results if r != "held"]
    return others[0] if others else "held"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folders", nargs="+")
    p.add_argument("--quadgrasp", default="build/quadgrasp")
    p.add_argument("--gripper", default="franka")
    p.add_argument("--top", type=int, default=5)
    p.add_argument("--directions", type=int, default=1)
    p.add_argument("--weak-force", type=float, default=2.0)
    p.add_argument("--masses", default=None)
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--out", default=None)
    a = p.parse_args()

    out = open(a.out, "w") if a.out else sys.stdout
    forces = [None, a.weak_force]
    force_label = {None: "gripper's", a.weak_force: f"{a.weak_force:g} N"}
    rows = []           # per object and force
    pooled = {f: ([], []) for f in forces}  # score, held fraction over all grasps
    per_object_rho = {f: [] for f in forces}
    totals = {f: {p: {"tests": 0, "judged": 0, "held": 0, "failed": 0, "not_validated": 0,
                      "other": 0} for p in PROTOCOLS} for f in forces}
    reasons = {}
    tmp = tempfile.mkdtemp(prefix="validate_dataset_")
    for folder in a.folders:
        masses = read_masses(a.masses or os.path.join(folder, "masses.csv"))
        for name, mesh in find_meshes(folder):
            plan_path = os.path.join(tmp, name + ".plan.json")
            code, _, err = run([a.quadgrasp, "plan", mesh, "--gripper", a.gripper,
                                "--out", plan_path])
            if code != 0:
                rows.append({"object": name, "force": None, "note": f"plan exit {code}"})
                continue
            plan = json.load(open(plan_path))
            scores = {g["rank"]: g["score"] for g in plan["grasps"] if g.get("feasible", True)}
            if not scores:
                rows.append({"object": name, "force": None, "note": "no feasible grasp"})
                continue
            mass = masses.get(name)
            for force in forces:
                command = [a.quadgrasp, "validate", mesh, "--grasps", plan_path, "--gripper",
                           a.gripper, "--top", str(a.top), "--directions", str(a.directions),
                           "--protocol", "both", "--jobs", str(a.jobs)]
                if force is not None:
                    command += ["--grip-force", str(force)]
                if mass is not None:
                    command += ["--mass", str(mass)]
                code, stdout, err = run(command)
                if code != 0:
                    rows.append({"object": name, "force": force, "note": f"validate exit {code}: "
                                 + err.strip().splitlines()[-1] if err.strip() else ""})
                    continue
                v = json.loads(stdout)
                row = {"object": name, "force": force, "mass": v["object"]["mass"],
                       "mass_source": "masses.csv" if mass is not None else "density",
                       "grasps": len(v["grasps"]), "note": ""}
                held_by = {}
                every = [d for g in v["grasps"] for d in g["directions"]]
                judged = [d for d in every if d["result"] in JUDGED]
                row["judged"] = len(judged) / len(every) if every else 0.0
                row["gap_mm"] = (max(d.get("pad_part_distance", 0.0) for d in judged) * 1e3
                                 if judged else None)
                for protocol in PROTOCOLS:
                    tests = [d for g in v["grasps"] for d in g["directions"]
                             if d.get("protocol", "shake") == protocol]
                    t = totals[force][protocol]
                    for d in tests:
                        t["tests"] += 1
                        r = d["result"]
                        if r in JUDGED:
                            t["judged"] += 1
                            t["held" if r == "held" else "failed"] += 1
                        elif r == "not_validated":
                            t["not_validated"] += 1
                            reasons.setdefault(name, set()).add(
                                f"{force_label[force]}, {protocol}: {r}: {d['reason']}")
                        else:
                            t["other"] += 1
                            reasons.setdefault(name, set()).add(
                                f"{force_label[force]}, {protocol}: {r}: {d['reason']}")
                    row[protocol + "_top1"] = verdict(v["grasps"][0]["directions"], protocol)
                    held = sum(d["result"] == "held" for d in tests)
                    row[protocol + "_held"] = held / len(tests) if tests else 0.0
                    held_by[protocol] = held
                xs = [scores[g["rank"]] for g in v["grasps"]]
                ys = [g["held_fraction"] for g in v["grasps"]]
                pooled[force][0].extend(xs)
                pooled[force][1].extend(ys)
                rho = spearman(xs, ys)
                row["rho"] = rho
                if rho is not None:
                    per_object_rho[force].append(rho)
                rows.append(row)

    def fmt(x, digits=2):
        return "-" if x is None else (f"{x:.{digits}f}" if isinstance(x, float) else str(x))

    print(f"Gripper {a.gripper}; top {a.top} grasps, {a.directions} gravity direction(s) each,"
          f" protocols shake and tug.\n", file=out)
    for force in forces:
        print(f"### Grip force: {force_label[force]}\n", file=out)
        print("| object | mass kg (source) | judged (top 5, both) | parts-mesh gap under pads, "
              "max mm | shake top-1 | shake held (top 5) | tug top-1 | tug held (top 5) | "
              "Spearman score vs held |", file=out)
        print("|---|---|---|---|---|---|---|---|---|", file=out)
        for r in rows:
            if r.get("force", force) != force and r["force"] is not None:
                continue
            if r.get("note") and "mass" not in r:
                if r["force"] is None or r["force"] == force:
                    print(f"| {r['object']} | - | {r['note']} | | | | | | |", file=out)
                continue
            if r["force"] != force:
                continue
            print(f"| {r['object']} | {r['mass']:.3f} ({r['mass_source']}) | {r['judged']:.0%} | "
                  f"{fmt(r['gap_mm'], 1)} | {fmt(r['shake_top1'])}"
                  f" | {r['shake_held']:.0%} | {fmt(r['tug_top1'])} | {r['tug_held']:.0%} | "
                  f"{fmt(r['rho'])} |", file=out)
        print("", file=out)
        print("| protocol | tests | judged | held | failed (slipped, dropped, on_palm) | "
              "not_validated | collision / shape_mismatch |", file=out)
        print("|---|---|---|---|---|---|---|", file=out)
        for protocol in PROTOCOLS:
            t = totals[force][protocol]
            print(f"| {protocol} | {t['tests']} | {t['judged']} | {t['held']} | {t['failed']} | "
                  f"{t['not_validated']} | {t['other']} |", file=out)
        xs, ys = pooled[force]
        within = per_object_rho[force]
        mean_within = sum(within) / len(within) if within else None
        print(f"\nSpearman score vs held fraction: pooled over {len(xs)} grasps "
              f"{fmt(spearman(xs, ys))}; mean within objects {fmt(mean_within)} "
              f"({len(within)} objects with varying held fractions).\n", file=out)
    if reasons:
        print("Results other than a verdict (not_validated, shape_mismatch, collision) and "
              "why:\n", file=out)
        for name in sorted(reasons):
            for reason in sorted(reasons[name]):
                print(f"- {name}: {reason}", file=out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
