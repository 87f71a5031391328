"""`quadgrasp batch`: shards, resume, failures, any --jobs; and the Dask example."""

import csv
import json
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import GARBAGE, SHARED_MESHES, SOURCE, cli_path, run_cli, without_timing

TIMING_FIELDS = {"load_s", "plan_s", "validate_s", "total_s"}


def rows(path):
    return [json.loads(line) for line in pathlib.Path(path).read_text().splitlines()]


def untimed(row):
    return {k: v for k, v in row.items() if k not in TIMING_FIELDS}


def test_any_jobs_gives_the_same_files_and_a_corrupt_mesh_is_reported(tmp_path, small_meshes):
    folder, paths = small_meshes
    bad = tmp_path / "corrupt.stl"
    bad.write_bytes(GARBAGE.read_bytes())
    outs = {}
    for jobs in (1, 2):
        out = tmp_path / f"out{jobs}"
        status, _, stderr = run_cli("batch", folder, bad, "--out", out, "--jobs", jobs,
                                    check=False)
        assert status == 7, stderr  # one object failed, the others finished
        assert "1 of 5 objects failed" in stderr
        outs[jobs] = out
    r1, r2 = rows(outs[1] / "summary.jsonl"), rows(outs[2] / "summary.jsonl")
    assert [untimed(r) for r in r1] == [untimed(r) for r in r2]
    by_name = {r["name"]: r for r in r1}
    # Two folders: names are paths below their common folder, '/' -> '__'.
    assert sorted(n.split("__")[-1] for n in by_name) == sorted(
        ["box_40x30x60", "box_50x50x20", "demo_bottle", "005_tomato_soup_can", "corrupt"])
    failed = [r for r in r1 if r["status"] == "failed"]
    assert len(failed) == 1 and failed[0]["file"] == str(bad)
    assert str(bad) in failed[0]["error"]
    ok = [r for r in r1 if r["status"] == "ok"]
    assert len(ok) == 4 and all(r["feasible"] > 0 and r["top_score"] > 0 for r in ok)
    for r in ok:
        a = (outs[1] / f"{r['name']}.plan.json").read_text()
        b = (outs[2] / f"{r['name']}.plan.json").read_text()
        assert without_timing(a) == without_timing(b)
    with open(outs[1] / "summary.csv") as f:
        table = list(csv.DictReader(f))
    assert [row["name"] for row in table] == [r["name"] for r in r1]
    assert [row["status"] for row in table] == [r["status"] for r in r1]


def test_a_batch_plan_equals_the_cli_plan(tmp_path):
    out = tmp_path / "out"
    run_cli("batch", SOURCE / "data" / "models" / "demo_bottle.stl", "--out", out,
            "--hand-frame", "panda_hand")
    cli = tmp_path / "cli.json"
    run_cli("plan", SOURCE / "data" / "models" / "demo_bottle.stl", "--hand-frame", "panda_hand",
            "--out", cli)
    assert without_timing((out / "demo_bottle.plan.json").read_text()) == \
        without_timing(cli.read_text())


def test_resume_redoes_nothing_already_done(tmp_path, small_meshes):
    folder, _ = small_meshes
    out = tmp_path / "out"
    run_cli("batch", folder, "--out", out)
    first = {r["name"]: r for r in rows(out / "summary.jsonl")}
    # An interrupted run: one object never finished (its result file is written last).
    lost = "demo_bottle"
    (out / f"{lost}.result.json").unlink()
    kept = {n: (out / f"{n}.plan.json").stat().st_mtime_ns for n in first if n != lost}
    _, _, stderr = run_cli("batch", folder, "--out", out, "--resume")
    second = {r["name"]: r for r in rows(out / "summary.jsonl")}
    assert {n for n, r in second.items() if r["resumed"]} == set(first) - {lost}
    assert not second[lost]["resumed"] and second[lost]["status"] == "ok"
    for n, mtime in kept.items():
        assert (out / f"{n}.plan.json").stat().st_mtime_ns == mtime  # not rewritten
        assert untimed(second[n]) == dict(untimed(first[n]), resumed=True)
    # A changed setting changes every object's hash: nothing is resumed.
    run_cli("batch", folder, "--out", out, "--resume", "--tolerance", "0.002")
    assert not any(r["resumed"] for r in rows(out / "summary.jsonl"))


def test_shards_of_the_shared_scans_cover_each_object_exactly_once(tmp_path):
    ycb = SHARED_MESHES / "ycb"
    if not ycb.is_dir():
        pytest.skip(f"the shared meshes are absent ({ycb})")
    out = tmp_path / "out"
    for shard in ("0/2", "1/2"):
        run_cli("batch", ycb, "--out", out, "--shard", shard, "--jobs", 2)
    s0 = rows(out / "summary.shard-0-of-2.jsonl")
    s1 = rows(out / "summary.shard-1-of-2.jsonl")
    names0, names1 = {r["name"] for r in s0}, {r["name"] for r in s1}
    meshes = sorted(p for p in ycb.rglob("*") if p.suffix.lower() in {".stl", ".ply", ".obj"})
    assert not names0 & names1
    assert len(s0) + len(s1) == len(meshes)
    assert sorted(r["file"] for r in s0 + s1) == sorted(str(p) for p in meshes)
    assert all(r["status"] == "ok" for r in s0 + s1)
    assert abs(len(s0) - len(s1)) <= 1


def test_bad_shard_is_a_usage_error(tmp_path):
    status, _, stderr = run_cli("batch", GARBAGE, "--out", tmp_path, "--shard", "2/2",
                                check=False)
    assert status == 2 and "--shard" in stderr


def test_dask_example_equals_batch(tmp_path, small_meshes):
    pytest.importorskip("distributed")
    folder, paths = small_meshes
    batch_out, dask_out = tmp_path / "batch", tmp_path / "dask"
    run_cli("batch", *paths, "--out", batch_out)
    env = dict(os.environ)
    r = subprocess.run([sys.executable, str(SOURCE / "examples" / "dask_batch.py"), *map(str, paths),
                        "--out", str(dask_out), "--workers", "2"],
                       capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0, r.stderr
    summary = json.loads((dask_out / "dask_summary.json").read_text())
    batch_rows = {row["name"]: row for row in rows(batch_out / "summary.jsonl")}
    assert set(summary) == set(batch_rows) and len(summary) == 4
    for name, row in summary.items():
        assert row["feasible"] == batch_rows[name]["feasible"]
        assert row["top_score"] == batch_rows[name]["top_score"]
        assert without_timing((dask_out / f"{name}.plan.json").read_text()) == \
            without_timing((batch_out / f"{name}.plan.json").read_text())


def test_batch_validate_equals_the_cli_validation(tmp_path):
    demo = SOURCE / "data" / "models" / "demo_bottle.stl"
    out = tmp_path / "out"
    run_cli("batch", demo, "--out", out, "--validate", "--directions", 1)
    cli = tmp_path / "v.json"
    run_cli("validate", demo, "--top", 1, "--directions", 1, "--out", cli)
    assert json.loads((out / "demo_bottle.validation.json").read_text()) == \
        json.loads(cli.read_text())
    (row,) = rows(out / "summary.jsonl")
    held = json.loads(cli.read_text())["grasps"][0]["directions"][0]["result"] == "held"
    assert row["verdict"] == f"held {int(held)}/1"
    assert row["validate_s"] > 0
