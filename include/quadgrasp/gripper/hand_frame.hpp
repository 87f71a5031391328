// Hand frames of real robot descriptions, so a grasp can be given as the pose of the link a
// motion planner (MoveIt) moves, without a hand-made rotation.
//
// Input: a frame name (hand_frame_names()) and the gripper the plan used. Output: the
// HandFrame (its pose in quadgrasp's base frame, the gripper preset it belongs to, the
// source it was read from) and, for a TCP pose, the hand link's pose in the same frame.
//
// quadgrasp's base frame (gripper.hpp): origin at the flange / coupling, +z the approach, x
// the closing axis, "left" finger at -x. Each URDF's link has its origin at the same flange
// or coupling face, so a hand frame differs from the base frame by a rotation about z only
// (the fingers' axis and which finger the URDF calls left); docs/hand-frames.md cites the
// URDF lines.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "quadgrasp/gripper/gripper.hpp"

namespace quadgrasp {

struct HandFrame {
  std::string name;     ///< the URDF link, e.g. "panda_hand"
  std::string gripper;  ///< the preset it belongs to, e.g. "franka"
  Eigen::Isometry3d base_to_hand = Eigen::Isometry3d::Identity();  ///< hand pose, base frame
  std::string source;                                              ///< repository and file
};

/// The known frames, sorted: fr3_hand, panda_hand, robotiq_85_base_link,
/// robotiq_arg2f_base_link.
std::vector<std::string> hand_frame_names();

/// The frame by name, checked against the gripper: throws ConfigError for an unknown name or
/// a frame of another gripper (a Franka frame on a Robotiq plan would be off by centimetres).
HandFrame hand_frame(const std::string& name, const Gripper& gripper);

/// The hand link's pose for a grasp whose TCP pose is `tcp` (both in the object frame).
Eigen::Isometry3d hand_pose(const HandFrame& frame, const Gripper& gripper,
                            const Eigen::Isometry3d& tcp);

}  // namespace quadgrasp
