"""The Python module against the CLI and against analytic meshes."""

import json
import threading
import time

import numpy as np
import pytest

import quadgrasp
from conftest import (DEMO, SOUP_CAN, box_arrays, cli_error, run_cli, without_timing)


def test_presets_and_hand_frames_are_listed():
    assert quadgrasp.gripper_presets() == ["franka", "generic", "robotiq_2f85"]
    assert "panda_hand" in quadgrasp.hand_frames()
    assert "fr3_hand" in quadgrasp.hand_frames()


def test_mesh_from_arrays_has_the_box_mass_properties():
    v, f = box_arrays((0.04, 0.03, 0.06))
    mesh = quadgrasp.Mesh(v, f, density=500.0)
    info = mesh.info()
    assert info["faces"] == 12 and info["vertices"] == 8
    assert info["watertight"]
    assert info["volume"] == pytest.approx(0.04 * 0.03 * 0.06, rel=1e-12)
    assert info["mass"] == pytest.approx(500.0 * 0.04 * 0.03 * 0.06, rel=1e-12)
    # Inertia of a solid box about its centre: m (b^2 + c^2) / 12 on the diagonal.
    m = info["mass"]
    assert info["inertia"][0][0] == pytest.approx(m * (0.03**2 + 0.06**2) / 12, rel=1e-9)
    assert mesh.vertices.shape == (8, 3) and mesh.faces.shape == (12, 3)


def test_bad_arrays_raise_the_documented_classes():
    v, f = box_arrays((0.04, 0.03, 0.06))
    with pytest.raises(quadgrasp.UsageError):
        quadgrasp.Mesh(v[:, :2], f)
    with pytest.raises(ValueError):  # UsageError is also a ValueError
        quadgrasp.Mesh(v, f[:, :2])
    with pytest.raises(quadgrasp.InputError) as e:
        quadgrasp.Mesh(v, np.array([[0, 1, 99]]))
    assert e.value.exit_status == 3
    assert isinstance(e.value, quadgrasp.Error)


def test_missing_file_raises_input_error_with_the_cli_message(tmp_path):
    missing = tmp_path / "missing.stl"
    status, _, stderr = run_cli("info", missing, check=False)
    assert status == 3
    with pytest.raises(quadgrasp.InputError) as e:
        quadgrasp.load_mesh(str(missing))
    assert str(e.value) == cli_error(stderr)
    assert e.value.exit_status == status


def test_unknown_gripper_raises_config_error_with_the_cli_message():
    status, _, stderr = run_cli("plan", DEMO, "--gripper", "no_such_gripper", check=False)
    assert status == 4
    with pytest.raises(quadgrasp.ConfigError) as e:
        quadgrasp.plan(quadgrasp.load_mesh(str(DEMO)), "no_such_gripper")
    assert str(e.value) == cli_error(stderr)
    assert e.value.exit_status == status


def test_gripper_dict_is_checked_like_a_file():
    mesh = quadgrasp.load_mesh(str(DEMO))
    franka = quadgrasp.plan(mesh).gripper
    as_dict = {k: v for k, v in franka.items() if k != "name"}
    p = quadgrasp.plan(mesh, as_dict)
    assert p.gripper["max_width"] == franka["max_width"]
    bad = dict(as_dict, max_width=-1.0)
    with pytest.raises(quadgrasp.ConfigError, match="max_width"):
        quadgrasp.plan(mesh, bad)


def test_segment_a_box_gives_six_planes():
    v, f = box_arrays((0.04, 0.03, 0.06))
    surfaces = quadgrasp.segment(quadgrasp.Mesh(v, f))
    assert [s.type for s in surfaces] == ["plane"] * 6
    normals = sorted(tuple(np.round(s.normal, 12)) for s in surfaces)
    expected = sorted(tuple(float(x) for x in r) for r in np.vstack([np.eye(3), -np.eye(3)]))
    assert normals == expected
    assert sorted(len(s.faces) for s in surfaces) == [2] * 6


def test_python_plan_of_the_soup_can_equals_the_cli_json(tmp_path):
    out = tmp_path / "can.json"
    run_cli("plan", SOUP_CAN, "--out", out)
    cli = json.loads(out.read_text())
    plan = quadgrasp.plan(quadgrasp.load_mesh(str(SOUP_CAN)))
    assert without_timing(plan.to_json()) == without_timing(cli)  # every grasp, every number
    feasible = [g for g in cli["grasps"] if g["feasible"]]
    assert plan.feasible_count == cli["summary"]["feasible"] and len(feasible) > 0
    np.testing.assert_array_equal(plan.poses(), np.array([g["tcp"]["matrix"] for g in feasible]))
    np.testing.assert_array_equal(plan.poses("base"),
                                  np.array([g["base"]["matrix"] for g in feasible]))
    np.testing.assert_array_equal(plan.scores(), [g["score"] for g in feasible])
    np.testing.assert_array_equal(plan.widths(), [g["width"] for g in feasible])
    best = plan.grasps[0]
    assert best.tcp.shape == (4, 4) and best.base.shape == (4, 4)
    assert best.to_dict() == cli["grasps"][0]
    assert len(best.contacts) == 2


def quat_matrix_xyzw(q):
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def test_every_pose_gives_both_quaternion_orders_and_the_json_says_its_units():
    d = quadgrasp.plan(quadgrasp.load_mesh(str(DEMO)), hand_frame="panda_hand").to_dict()
    assert d["schema_version"] == 2
    assert d["units"]["length"] == "m" and d["units"]["mass"] == "kg"
    assert {"object", "tcp", "base", "hand", "quaternions"} <= set(d["frames"])
    assert "unit" not in d["mesh"] and d["mesh"]["file_unit"] == "m"
    for g in d["grasps"]:
        for key in ("tcp", "base", "hand"):
            pose = g[key]
            w, x, y, z = pose["quat_wxyz"]
            assert pose["quat_xyzw"] == [x, y, z, w]
            rot = np.array(pose["matrix"])[:3, :3]
            np.testing.assert_allclose(quat_matrix_xyzw(pose["quat_xyzw"]), rot, atol=1e-12)


@pytest.mark.parametrize("frame", ["panda_hand", "fr3_hand"])
def test_franka_hand_frame_is_the_urdf_link(frame):
    # franka_hand.xacro: <arm>_hand_tcp = <arm>_hand + 0.1034 m along z, fingers along y.
    plan = quadgrasp.plan(quadgrasp.load_mesh(str(DEMO)), hand_frame=frame)
    for g in plan.grasps[:5]:
        tcp, hand = g.tcp, g.hand
        np.testing.assert_allclose(np.linalg.inv(hand) @ tcp[:, 3], [0, 0, 0.1034, 1], atol=1e-12)
        np.testing.assert_allclose(hand[:3, 2], tcp[:3, 2], atol=1e-12)   # approach
        np.testing.assert_allclose(hand[:3, 1], -tcp[:3, 0], atol=1e-12)  # leftfinger's +y
    np.testing.assert_array_equal(plan.poses("hand")[0], plan.grasps[0].hand)


def test_a_hand_frame_of_another_gripper_is_refused():
    status, _, stderr = run_cli("plan", DEMO, "--hand-frame", "panda_hand", "--gripper",
                                "robotiq_2f85", check=False)
    assert status == 4
    with pytest.raises(quadgrasp.ConfigError) as e:
        quadgrasp.plan(quadgrasp.load_mesh(str(DEMO)), "robotiq_2f85", hand_frame="panda_hand")
    assert str(e.value) == cli_error(stderr)


def test_npz_export_holds_the_plan_arrays(tmp_path):
    plan = quadgrasp.plan(quadgrasp.load_mesh(str(DEMO)), hand_frame="panda_hand")
    path = tmp_path / "grasps.npz"
    plan.save_npz(str(path))
    with np.load(path) as data:
        k = len(json.loads(plan.to_json())["grasps"])  # the listed (best distinct) grasps
        assert 0 < k <= plan.feasible_count
        assert data["poses"].shape == (k, 4, 4)
        np.testing.assert_array_equal(data["poses"], plan.poses())
        np.testing.assert_array_equal(data["hand_poses"], plan.poses("hand"))
        np.testing.assert_array_equal(data["widths"], plan.widths())
        np.testing.assert_array_equal(data["scores"], plan.scores())
        np.testing.assert_array_equal(data["ranks"], np.arange(1, k + 1))


def test_planning_releases_the_gil():
    # While a plan runs on another thread this thread must run Python code: with the GIL held
    # for the whole call, no stamp could fall in the middle half of the call's interval.
    mesh = quadgrasp.load_mesh(str(SOUP_CAN))
    span = []

    def work():
        t0 = time.monotonic()
        quadgrasp.plan(mesh)
        span.extend([t0, time.monotonic()])

    t = threading.Thread(target=work)
    stamps = []
    t.start()
    while t.is_alive():
        stamps.append(time.monotonic())
        time.sleep(0.001)
    t.join()
    t0, t1 = span
    quarter = (t1 - t0) / 4
    assert any(t0 + quarter < s < t1 - quarter for s in stamps)


def test_validate_equals_the_cli(tmp_path):
    out = tmp_path / "v.json"
    run_cli("validate", DEMO, "--top", 1, "--directions", 1, "--out", out)
    mesh = quadgrasp.load_mesh(str(DEMO))
    v = quadgrasp.validate(mesh, quadgrasp.plan(mesh), top=1, directions=1)
    assert json.loads(v.to_json()) == json.loads(out.read_text())
    assert v.held_fractions().shape == (1,)


def test_validate_without_a_grasp_raises_no_grasp_error():
    v, f = box_arrays((0.2, 0.2, 0.2))  # wider than any gripper opens
    mesh = quadgrasp.Mesh(v, f)
    plan = quadgrasp.plan(mesh)
    assert plan.feasible_count == 0
    with pytest.raises(quadgrasp.NoGraspError) as e:
        quadgrasp.validate(mesh, plan)
    assert e.value.exit_status == 5


def test_python_plan_options_equal_the_cli_options(tmp_path):
    # The CLI's --postures, --contacts, --weight-model, --support, --support-clearance and
    # --jobs as keywords: the same JSON, every grasp and every number.
    mesh = quadgrasp.load_mesh(str(SOUP_CAN))
    cases = [
        ({"postures": "paper"}, ["--postures", "paper"]),
        ({"contacts": "fitted", "weight_model": "point"},
         ["--contacts", "fitted", "--weight-model", "point"]),
        ({"support": "lowest", "support_clearance": 0.004},
         ["--support", "lowest", "--support-clearance", 0.004]),
        ({"support": (0, 0, 2, -0.1)}, ["--support", "0,0,2,-0.1"]),
        ({"jobs": 2}, []),  # threads do not change the plan
    ]
    for i, (keywords, flags) in enumerate(cases):
        out = tmp_path / f"can{i}.json"
        run_cli("plan", SOUP_CAN, *flags, "--out", out)
        cli = json.loads(out.read_text())
        plan = quadgrasp.plan(mesh, **keywords)
        assert without_timing(plan.to_json()) == without_timing(cli), keywords
    with pytest.raises(quadgrasp.UsageError):
        quadgrasp.plan(mesh, weight_model="area")
    with pytest.raises(quadgrasp.UsageError):
        quadgrasp.plan(mesh, jobs=0)
    with pytest.raises(quadgrasp.UsageError):
        quadgrasp.plan(mesh, support=(0, 0, 0, 1))
