// JSON forms of the gripper and the grasp posture candidates (field meanings: README.md,
// `quadgrasp candidates`).
//
// Pose: {"position": [x, y, z], "quat_wxyz": [w, x, y, z], "quat_xyzw": [x, y, z, w] (the
// same quaternion in ROS / Eigen-coeffs / scipy order), "matrix": 4x4 rows}, the quaternion
// normalised with w >= 0. Candidate: {"kind", "surfaces", "tcp", "base", "width",
// "contacts": [{"surface", "position", "normal"}], "feasible", "rejection" (null when
// feasible), "colliding_parts"}.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/gripper/gripper.hpp"

namespace quadgrasp {

nlohmann::json pose_to_json(const Eigen::Isometry3d& pose);

/// All fields of the gripper, SI.
nlohmann::json to_json(const Gripper& gripper);

/// One candidate; the gripper gives the base (flange) pose.
nlohmann::json to_json(const Candidate& candidate, const Gripper& gripper);

nlohmann::json candidates_to_json(const std::vector<Candidate>& candidates, const Gripper& gripper);

}  // namespace quadgrasp
