#include "quadgrasp/gripper/hand_frame.hpp"

#include <algorithm>
#include <numbers>

#include "quadgrasp/core/error.hpp"

namespace quadgrasp {
namespace {

// The rotation about z (rad) from quadgrasp's base frame to each link, read from the URDFs
// (docs/hand-frames.md): where their fingers move and which one they call left.
struct KnownFrame {
  const char* name;
  const char* gripper;
  double yaw;  ///< rad, about the approach axis
  const char* source;
};

// franka_hand.xacro: panda_finger_joint1 (leftfinger) slides along +y of <arm_id>_hand,
// joint2 along -y; the TCP is 0.1034 m along +z (= franka.yaml tcp_offset). quadgrasp's left
// finger is at -x, so hand +y = base -x: a +90 degree turn about z.
constexpr double kFrankaYaw = std::numbers::pi / 2.0;
// ros2_robotiq_gripper robotiq_2f_85_macro.urdf.xacro: the left knuckle at x = +0.0306 m,
// the right at -0.0306 m (fingers close along x): hand +x = base -x, a half turn.
constexpr double kRobotiq85Yaw = std::numbers::pi;
// ros-industrial-attic/robotiq robotiq_arg2f_85_model_macro.xacro: robotiq_arg2f_base_link
// at the coupling face, +z toward the fingers, the left outer knuckle (finger_joint) at
// y = -0.0306 m: hand -y = base -x, a -90 degree turn.
constexpr double kRobotiqArg2fYaw = -std::numbers::pi / 2.0;

constexpr KnownFrame kFrames[] = {
    {"fr3_hand", "franka", kFrankaYaw,
     "frankaemika/franka_ros franka_description/robots/common/franka_hand.xacro (arm_id fr3)"},
    {"panda_hand", "franka", kFrankaYaw,
     "frankaemika/franka_ros franka_description/robots/common/franka_hand.xacro (arm_id panda)"},
    {"robotiq_85_base_link", "robotiq_2f85", kRobotiq85Yaw,
     "PickNikRobotics/ros2_robotiq_gripper robotiq_description/urdf/"
     "robotiq_2f_85_macro.urdf.xacro"},
    {"robotiq_arg2f_base_link", "robotiq_2f85", kRobotiqArg2fYaw,
     "ros-industrial-attic/robotiq (kinetic-devel) robotiq_2f_85_gripper_visualization/urdf/"
     "robotiq_arg2f_85_model_macro.xacro"},
};

}  // namespace

std::vector<std::string> hand_frame_names() {
  std::vector<std::string> names;
  for (const KnownFrame& f : kFrames) names.emplace_back(f.name);
  std::sort(names.begin(), names.end());
  return names;
}

HandFrame hand_frame(const std::string& name, const Gripper& gripper) {
  for (const KnownFrame& f : kFrames) {
    if (name != f.name) continue;
    if (gripper.name != f.gripper)
      throw ConfigError("hand frame '" + name + "' belongs to the gripper '" + f.gripper +
                        "', the plan uses '" + gripper.name + "'");
    HandFrame frame;
    frame.name = f.name;
    frame.gripper = f.gripper;
    frame.base_to_hand = Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ());
    frame.source = f.source;
    return frame;
  }
  std::string known;
  for (const std::string& n : hand_frame_names()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("unknown hand frame '" + name + "' (known: " + known + ")");
}

Eigen::Isometry3d hand_pose(const HandFrame& frame, const Gripper& gripper,
                            const Eigen::Isometry3d& tcp) {
  return base_from_tcp(gripper, tcp) * frame.base_to_hand;
}

}  // namespace quadgrasp
