#!/usr/bin/env python3
"""Plan grasps for many meshes on a Dask cluster through the Python API.

    PYTHONPATH=build/python /usr/bin/python3 examples/dask_batch.py MESH... --out DIR [--workers N]

Starts a dask.distributed LocalCluster with N worker processes (one thread each), plans every
mesh on it (quadgrasp.load_mesh + quadgrasp.plan, one task per mesh) and writes
DIR/<stem>.plan.json (the JSON `quadgrasp plan` writes) and DIR/dask_summary.json
({stem: {"feasible": K, "top_score": s | null, "error": message | null}}). For a real
cluster, replace LocalCluster by the scheduler's address (dask.distributed.Client("tcp://...")):
every worker needs the module importable (PYTHONPATH or an install).
"""

import argparse
import json
import pathlib
import sys


def plan_one(path, gripper, tolerance):
    """One task: returns (stem, plan JSON text or None, summary)."""
    import quadgrasp  # imported in the worker process

    stem = pathlib.Path(path).stem
    try:
        plan = quadgrasp.plan(quadgrasp.load_mesh(path), gripper, tolerance=tolerance)
    except quadgrasp.Error as e:
        return stem, None, {"feasible": 0, "top_score": None, "error": str(e)}
    scores = plan.scores()
    summary = {
        "feasible": plan.feasible_count,
        "top_score": float(scores[0]) if len(scores) else None,
        "error": None,
    }
    return stem, plan.to_json(), summary


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--out", required=True)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--gripper", default="franka")
    parser.add_argument("--tolerance", type=float, default=0.0015)
    args = parser.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        futures = [client.submit(plan_one, m, args.gripper, args.tolerance, pure=False)
                   for m in args.meshes]
        summary = {}
        for stem, text, row in client.gather(futures):
            if text is not None:
                (out / f"{stem}.plan.json").write_text(text)
            summary[stem] = row
    (out / "dask_summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    failed = sum(1 for r in summary.values() if r["error"])
    print(f"dask_batch: {len(summary) - failed} of {len(summary)} meshes planned", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
