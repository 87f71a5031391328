#!/usr/bin/env python3
"""Plan and validate the shared YCB scans; print the tables of docs/measurements.md ("Validation").

Usage: scripts/validate_ycb.py [--quadgrasp build/quadgrasp] [--ycb DIR] [--top K] [--jobs N]
                              [--grip-force NEWTONS]

For each DIR/*/nontextured.stl: `quadgrasp plan MESH --gripper franka --out PLAN`, and, if the
plan has a feasible grasp, `quadgrasp validate MESH --grasps PLAN --top K --jobs N` (default
6 directions). Prints per object the plan's score and the held fraction of each tested grasp,
the fraction of objects whose best grasp holds in every direction, the tests per second
(validate's own timing: scene build + simulation) and Spearman's rank correlation between the
rating and the held fraction (ties: average ranks), pooled and per object.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return r


def spearman(x, y):
    """Pearson correlation of the ranks; None when either side is constant."""
    if len(x) < 2:
        return None
    rx, ry = ranks(x), ranks(y)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    if sxx == 0 or syy == 0:
        return None
    return sxy / (sxx * syy) ** 0.5


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quadgrasp", default="build/quadgrasp")
    p.add_argument("--ycb", default="/work/shared/data/meshes/ycb")
    p.add_argument("--top", type=int, default=5)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--grip-force", type=float, default=None,
                   help="passed to validate (default: the gripper's, franka 20 N)")
    a = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="quadgrasp_ycb_")
    rows, pooled_s, pooled_h, per_object = [], [], [], []
    valid_s, valid_h, best_outcomes = [], [], {}
    tests_total, seconds_total, best_all, objects = 0, 0.0, 0, 0
    for mesh in sorted(glob.glob(os.path.join(a.ycb, "*", "nontextured.stl"))):
        name = os.path.basename(os.path.dirname(mesh))
        plan_path = os.path.join(tmp, name + ".json")
        plan = subprocess.run([a.quadgrasp, "plan", mesh, "--gripper", "franka", "--out", plan_path],
                              capture_output=True, text=True)
        if plan.returncode != 0:
            rows.append((name, "no feasible grasp (plan exit %d)" % plan.returncode))
            continue
        scores = {g["rank"]: g["score"] for g in json.load(open(plan_path))["grasps"]}
        v = subprocess.run([a.quadgrasp, "validate", mesh, "--gripper", "franka", "--grasps",
                            plan_path, "--top", str(a.top), "--jobs", str(a.jobs)] +
                           ([] if a.grip_force is None else ["--grip-force", str(a.grip_force)]),
                           capture_output=True, text=True)
        if v.returncode != 0:
            rows.append((name, "validate exit %d: %s" % (v.returncode, v.stderr.strip()[-200:])))
            continue
        m = re.search(r"(\d+) tests in ([0-9.e+-]+) s", v.stderr)
        tests_total += int(m.group(1))
        seconds_total += float(m.group(2))
        out = json.loads(v.stdout)
        objects += 1
        grasps = out["grasps"]
        if grasps and grasps[0]["held_fraction"] == 1.0:
            best_all += 1
        if grasps:
            kinds = sorted({d["result"] for d in grasps[0]["directions"]})
            key = "+".join(kinds)
            best_outcomes[key] = best_outcomes.get(key, 0) + 1
        for g in grasps:
            if all(d["result"] != "not_validated" for d in g["directions"]):
                valid_s.append(scores[g["rank"]])
                valid_h.append(g["held_fraction"])
        s = [scores[g["rank"]] for g in grasps]
        h = [g["held_fraction"] for g in grasps]
        pooled_s += s
        pooled_h += h
        rho = spearman(s, h)
        per_object.append(rho)
        results = {}
        for g in grasps:
            for d in g["directions"]:
                results[d["result"]] = results.get(d["result"], 0) + 1
        cells = ", ".join("#%d %.3f/%.2f" % (g["rank"], scores[g["rank"]], g["held_fraction"])
                          for g in grasps)
        rows.append((name, "concave" if out["object"]["concave"] else "convex", cells,
                     " ".join("%s %d" % kv for kv in sorted(results.items())),
                     "n/a" if rho is None else "%.2f" % rho))
    print("| object | hull | rank score/held fraction (top %d) | test results | Spearman |" % a.top)
    print("| --- | --- | --- | --- | --- |")
    for r in rows:
        print("| " + " | ".join(list(r) + [""] * (5 - len(r))) + " |")
    print()
    print("objects with a feasible grasp: %d; best grasp held in all directions: %d (%.0f%%)"
          % (objects, best_all, 100.0 * best_all / max(1, objects)))
    print("tests: %d in %.1f s wall (validate's timing, --jobs %d): %.2f tests/s"
          % (tests_total, seconds_total, a.jobs, tests_total / max(1e-9, seconds_total)))
    rho = spearman(pooled_s, pooled_h)
    print("Spearman(score, held fraction), pooled over %d grasps: %s"
          % (len(pooled_s), "n/a" if rho is None else "%.3f" % rho))
    print("best grasp's direction results, by object: " +
          ", ".join("%s %d" % kv for kv in sorted(best_outcomes.items())))
    rho = spearman(valid_s, valid_h)
    print("Spearman over the %d grasps with no not_validated direction: %s (held fractions: %s)"
          % (len(valid_s), "n/a" if rho is None else "%.3f" % rho,
             ", ".join("%.2f" % h for h in sorted(set(valid_h)))))
    defined = [r for r in per_object if r is not None]
    print("per object: defined for %d of %d objects, mean %s" %
          (len(defined), len(per_object),
           "n/a" if not defined else "%.3f" % (sum(defined) / len(defined))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
