#include "quadgrasp/output/candidates_json.hpp"

#include "quadgrasp/output/json.hpp"

namespace quadgrasp {

nlohmann::json pose_to_json(const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.linear());
  q.normalize();
  // q and -q are the same rotation: pick w >= 0 so the output is unique.
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  nlohmann::json j;
  j["position"] = to_json(Eigen::Vector3d(pose.translation()));
  j["quat_wxyz"] = nlohmann::json::array({q.w(), q.x(), q.y(), q.z()});
  j["quat_xyzw"] = nlohmann::json::array({q.x(), q.y(), q.z(), q.w()});  // ROS order
  j["matrix"] = to_json(Eigen::Matrix4d(pose.matrix()));
  return j;
}

nlohmann::json to_json(const Gripper& g) {
  nlohmann::json j;
  j["name"] = g.name;
  j["min_width"] = g.min_width;
  j["max_width"] = g.max_width;
  j["pad_width"] = g.pad_width;
  j["pad_height"] = g.pad_height;
  j["finger_length"] = g.finger_length;
  j["finger_thickness"] = g.finger_thickness;
  j["palm_size"] = to_json(g.palm_size);
  j["tcp_offset"] = g.tcp_offset;
  j["friction"] = g.friction;
  j["pad_thickness"] = g.pad_thickness;
  j["pad_modulus"] = g.pad_modulus;
  j["grip_force"] = g.grip_force;
  return j;
}

nlohmann::json to_json(const Candidate& c, const Gripper& gripper) {
  nlohmann::json j;
  j["kind"] = to_string(c.kind);
  j["surfaces"] = c.surfaces;
  j["tcp"] = pose_to_json(c.tcp);
  j["base"] = pose_to_json(base_from_tcp(gripper, c.tcp));
  j["width"] = c.width;
  j["closing_width"] = c.screened ? nlohmann::json(c.closing_width) : nlohmann::json(nullptr);
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& k : c.contacts) {
    contacts.push_back(
        {{"surface", k.surface}, {"position", to_json(k.position)}, {"normal", to_json(k.normal)}});
  }
  j["contacts"] = contacts;
  j["feasible"] = c.feasible();
  j["rejection"] = c.rejection == Rejection::kNone ? nlohmann::json(nullptr)
                                                   : nlohmann::json(to_string(c.rejection));
  j["colliding_parts"] = c.colliding_parts;
  return j;
}

nlohmann::json candidates_to_json(const std::vector<Candidate>& candidates,
                                  const Gripper& gripper) {
  nlohmann::json list = nlohmann::json::array();
  for (const Candidate& c : candidates) list.push_back(to_json(c, gripper));
  return list;
}

}  // namespace quadgrasp
