"""quadgrasp: grasp planning for two-finger parallel grippers with soft pads.

Plans ranked grasps on object meshes by piecewise quadric approximation (the C++ library
behind the `quadgrasp` command, bound with pybind11). Everything is SI: metres, kilograms,
newtons; poses are 4x4 matrices in the object frame (the mesh file's frame, in metres).

    import quadgrasp
    mesh = quadgrasp.load_mesh("can.stl", unit="mm")
    plan = quadgrasp.plan(mesh, gripper="franka", hand_frame="panda_hand")
    plan.poses()          # (K, 4, 4) TCP poses, best first
    plan.save_npz("can_grasps.npz")

Errors raise one class per exit status of the CLI (all subclasses of quadgrasp.Error, with
`exit_status` and the CLI's message).
"""

from ._core import (
    ConfigError,
    Error,
    Grasp,
    InputError,
    InternalError,
    Mesh,
    NoGraspError,
    Plan,
    Surface,
    UsageError,
    Validation,
    WorkLimitError,
    gripper_presets,
    hand_frames,
    load_mesh,
    plan,
    segment,
    validate,
)

__all__ = [
    "ConfigError", "Error", "Grasp", "InputError", "InternalError", "Mesh", "NoGraspError",
    "Plan", "Surface", "UsageError", "Validation", "WorkLimitError", "gripper_presets", "hand_frames",
    "load_mesh", "plan", "segment", "validate",
]
__version__ = "0.1.0"
