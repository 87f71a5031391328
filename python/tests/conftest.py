"""Shared fixtures: the CLI the module is compared with, the repository's data, meshes."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("QUADGRASP_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
SHARED_MESHES = pathlib.Path(
    os.environ.get("QUADGRASP_SHARED_MESH_DIR", SOURCE.parent / "shared" / "data" / "meshes"))
SOUP_CAN = SOURCE / "tests" / "data" / "ycb" / "005_tomato_soup_can.ply"
DEMO = SOURCE / "data" / "models" / "demo_bottle.stl"
GARBAGE = SOURCE / "tests" / "data" / "bad" / "garbage.stl"


def cli_path():
    path = os.environ.get("QUADGRASP_CLI", str(SOURCE / "build" / "quadgrasp"))
    if not pathlib.Path(path).exists():
        pytest.skip(f"the quadgrasp program is not built ({path})")
    return path


def run_cli(*args, check=True):
    """Runs the CLI: (exit status, stdout, stderr)."""
    r = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode not in (0, 5):
        raise AssertionError(f"quadgrasp {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}")
    return r.returncode, r.stdout, r.stderr


def cli_error(stderr):
    """The message of the CLI's `quadgrasp: error: MESSAGE` line."""
    for line in stderr.splitlines():
        if line.startswith("quadgrasp: error: "):
            return line[len("quadgrasp: error: "):]
    raise AssertionError(f"no error line in: {stderr}")


def without_timing(plan_json):
    """A plan JSON without its wall-clock times (the only part two runs may differ in)."""
    d = json.loads(plan_json) if isinstance(plan_json, str) else dict(plan_json)
    d.pop("timing", None)
    return d


def box_arrays(size):
    """An axis-aligned box centred at the origin: (8, 3) vertices, (12, 3) outward faces."""
    hx, hy, hz = (s / 2 for s in size)
    v = np.array([[x, y, z] for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)])
    # Vertex index = 4 i + 2 j + k for x, y, z = (-, +)[i], [j], [k].
    f = np.array([
        [0, 1, 3], [0, 3, 2],  # -x
        [4, 6, 7], [4, 7, 5],  # +x
        [0, 4, 5], [0, 5, 1],  # -y
        [2, 3, 7], [2, 7, 6],  # +y
        [0, 2, 6], [0, 6, 4],  # -z
        [1, 5, 7], [1, 7, 3],  # +z
    ])
    return v, f


def write_ascii_stl(path, vertices, faces):
    with open(path, "w") as out:
        out.write("solid box\n")
        for tri in faces:
            a, b, c = (vertices[i] for i in tri)
            n = np.cross(b - a, c - a)
            n = n / np.linalg.norm(n)
            out.write(f"facet normal {n[0]:.9g} {n[1]:.9g} {n[2]:.9g}\n outer loop\n")
            for p in (a, b, c):
                out.write(f"  vertex {p[0]:.9g} {p[1]:.9g} {p[2]:.9g}\n")
            out.write(" endloop\nendfacet\n")
        out.write("endsolid box\n")


@pytest.fixture(scope="session")
def small_meshes(tmp_path_factory):
    """A folder of four quick meshes (the demo bottle, two boxes, the soup can) with distinct
    stems, and the list of their paths."""
    d = tmp_path_factory.mktemp("meshes")
    paths = []
    for name, size in (("box_40x30x60", (0.04, 0.03, 0.06)), ("box_50x50x20", (0.05, 0.05, 0.02))):
        v, f = box_arrays(size)
        write_ascii_stl(d / f"{name}.stl", v, f)
        paths.append(d / f"{name}.stl")
    for src in (DEMO, SOUP_CAN):
        dst = d / src.name
        dst.write_bytes(src.read_bytes())
        paths.append(dst)
    return d, sorted(paths)
