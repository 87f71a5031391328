#include "quadgrasp/output/validation_json.hpp"

#include <algorithm>
#include <cmath>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/hash.hpp"
#include "quadgrasp/output/candidates_json.hpp"
#include "quadgrasp/output/json.hpp"

namespace quadgrasp {
namespace {

constexpr double kRotationOrthonormalTolerance = 1e-4;  // |R^T R - I| allowed in a plan's TCP

}  // namespace

nlohmann::json to_json(const DirectionResult& r) {
  nlohmann::json j;
  j["gravity"] = to_json(r.gravity);
  j["result"] = to_string(r.result);
  j["reason"] = r.reason;
  j["displacement"] = r.displacement;
  j["rotation_deg"] = r.rotation * kDegreesPerRadian;
  j["protocol"] = to_string(r.protocol);
  j["closed_width"] = r.closed_width ? nlohmann::json(*r.closed_width) : nlohmann::json(nullptr);
  j["contact_width"] = r.contact_width ? nlohmann::json(*r.contact_width) : nlohmann::json(nullptr);
  j["collision_model"] = r.collision_model;
  j["pad_part_distance"] = r.pad_part_distance;
  j["simulated_time"] = r.simulated_time;
  j["timestep"] = r.timestep;
  return j;
}

nlohmann::json to_json(const GraspValidation& v) {
  nlohmann::json directions = nlohmann::json::array();
  for (const DirectionResult& r : v.directions) directions.push_back(to_json(r));
  return {{"rank", v.rank},
          {"held_fraction", v.held_fraction},
          {"shake_held_fraction", v.shake_held_fraction},
          {"tug_held_fraction", v.tug_held_fraction},
          {"torsion_radius", {v.torsion_radius[0], v.torsion_radius[1]}},
          {"directions", directions}};
}

nlohmann::json to_json(const ValidationSettings& s) {
  return {{"timestep", s.timestep},
          {"impratio", s.impratio},
          {"solref_min_steps", s.solref_min_steps},
          {"noslip_iterations", s.noslip_iterations},
          {"torsion_radius", s.torsion_radius},
          {"pregrasp_clearance", s.pregrasp_clearance},
          {"close_speed", s.close_speed},
          {"close_duration", s.close_duration},
          {"release_duration", s.release_duration},
          {"lift_height", s.lift_height},
          {"lift_duration", s.lift_duration},
          {"hold_duration", s.hold_duration},
          {"shake_amplitude", s.shake_amplitude},
          {"shake_angle_deg", s.shake_angle * kDegreesPerRadian},
          {"shake_frequency", s.shake_frequency},
          {"shake_duration", s.shake_duration},
          {"shake_ramp", s.shake_ramp},
          {"settle_duration", s.settle_duration},
          {"penetration_tolerance", s.penetration_tolerance},
          {"width_tolerance", s.width_tolerance},
          {"max_displacement", s.max_displacement},
          {"max_rotation_deg", s.max_rotation * kDegreesPerRadian},
          {"lost_distance", s.lost_distance},
          {"concave_volume_ratio", s.concave_volume_ratio},
          {"part_tolerance", s.part_tolerance},
          {"protocol", to_string(s.protocol)},
          {"tug_hold_duration", s.tug_hold_duration},
          {"tug_duration", s.tug_duration},
          {"tug_factor", s.tug_factor}};
}

nlohmann::json validation_to_json(const std::vector<GraspValidation>& grasps,
                                  const ValidationContext& c) {
  nlohmann::json j;
  j["mesh"] = to_json(c.mesh);
  j["object"] = {{"mass", c.object_mass},
                 {"mesh_volume", c.convexity.mesh_volume},
                 {"hull_volume", c.convexity.hull_volume},
                 {"hull_volume_ratio", c.convexity.volume_ratio},
                 {"concave", c.convexity.concave},
                 {"coarse_parts", c.coarse_parts},
                 {"local_models", c.local_models}};
  j["held_limits"] = {{"displacement", c.held_displacement},
                      {"rotation_deg", c.held_rotation * kDegreesPerRadian}};
  j["gripper"] = to_json(c.gripper);
  j["settings"] = to_json(c.settings);
  j["grasps_source"] = c.grasps_source;
  nlohmann::json list = nlohmann::json::array();
  for (const GraspValidation& v : grasps) list.push_back(to_json(v));
  j["grasps"] = list;
  return j;
}

std::optional<PlanBinding> read_plan_binding(const std::string& text, const std::string& file) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains("binding")) return std::nullopt;
  const nlohmann::json& b = root["binding"];
  auto text_field = [&](const char* key) {
    if (!b.is_object() || !b.contains(key) || !b[key].is_string())
      throw InputError(file, std::string("\"binding\".\"") + key + "\" must be a string");
    return b[key].get<std::string>();
  };
  PlanBinding out;
  out.mesh_hash = text_field("mesh_hash");
  out.unit = text_field("unit");
  out.gripper = text_field("gripper");
  out.gripper_hash = text_field("gripper_hash");
  if (!b.contains("scale_to_metres") || !b["scale_to_metres"].is_number())
    throw InputError(file, "\"binding\".\"scale_to_metres\" must be a number");
  out.scale_to_metres = b["scale_to_metres"].get<double>();
  return out;
}

PlanBinding binding_of(const MeshReport& mesh, std::uint64_t mesh_hash, const Gripper& gripper) {
  return {hex_hash(mesh_hash), to_string(mesh.load.unit), mesh.load.scale_to_metres, gripper.name,
          hex_hash(gripper_hash(gripper))};
}

std::vector<std::string> binding_differences(const PlanBinding& plan, const PlanBinding& in) {
  constexpr double kScaleTolerance = 1e-12;  // relative: both are the same computed factor
  std::vector<std::string> out;
  if (plan.unit != in.unit) out.push_back("the unit (plan " + plan.unit + ", now " + in.unit + ")");
  if (std::abs(plan.scale_to_metres - in.scale_to_metres) >
      kScaleTolerance * std::max(std::abs(plan.scale_to_metres), std::abs(in.scale_to_metres)))
    out.push_back("the scale to metres (plan " + std::to_string(plan.scale_to_metres) + ", now " +
                  std::to_string(in.scale_to_metres) + ")");
  if (plan.mesh_hash != in.mesh_hash)
    out.push_back("the mesh (hash plan " + plan.mesh_hash + ", now " + in.mesh_hash + ")");
  if (plan.gripper != in.gripper)
    out.push_back("the gripper (plan " + plan.gripper + ", now " + in.gripper + ")");
  else if (plan.gripper_hash != in.gripper_hash)
    out.push_back("the gripper's parameters (hash plan " + plan.gripper_hash + ", now " +
                  in.gripper_hash + ")");
  return out;
}

std::vector<PlanEntry> read_planned_grasps(const std::string& text, const std::string& file) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains("grasps") || !root["grasps"].is_array())
    throw InputError(file, "no \"grasps\" array: not a `quadgrasp plan` result");
  std::vector<PlanEntry> out;
  int index = 0;
  for (const nlohmann::json& g : root["grasps"]) {
    const std::string where = "grasps[" + std::to_string(index++) + "]";
    auto fail = [&](const std::string& problem) { throw InputError(file, where + ": " + problem); };
    if (!g.is_object()) fail("not an object");
    PlanEntry p;
    if (!g.contains("rank") || !g["rank"].is_number_integer()) fail("missing integer \"rank\"");
    p.pose.rank = g["rank"].get<int>();
    if (!g.contains("width") || !g["width"].is_number()) fail("missing number \"width\"");
    p.pose.width = g["width"].get<double>();
    if (!std::isfinite(p.pose.width) || p.pose.width < 0.0) fail("\"width\" must be >= 0");
    if (g.contains("closing_width") && !g["closing_width"].is_null()) {
      if (!g["closing_width"].is_number()) fail("\"closing_width\" must be a number or null");
      const double closing = g["closing_width"].get<double>();
      if (!std::isfinite(closing) || closing < 0.0) fail("\"closing_width\" must be >= 0");
      p.pose.width = std::max(p.pose.width, closing);  // what the hand closes to
    }
    if (g.contains("feasible")) {
      if (!g["feasible"].is_boolean()) fail("\"feasible\" must be true or false");
      p.feasible = g["feasible"].get<bool>();
    }
    if (!g.contains("tcp") || !g["tcp"].is_object() || !g["tcp"].contains("matrix"))
      fail("missing \"tcp\".\"matrix\"");
    const nlohmann::json& m = g["tcp"]["matrix"];
    if (!m.is_array() || m.size() != 4) fail("\"tcp\".\"matrix\" must be 4 rows");
    Eigen::Matrix4d matrix;
    for (int r = 0; r < 4; ++r) {
      const nlohmann::json& row = m[static_cast<size_t>(r)];
      if (!row.is_array() || row.size() != 4) fail("\"tcp\".\"matrix\" rows must have 4 numbers");
      for (int k = 0; k < 4; ++k) {
        const nlohmann::json& v = row[static_cast<size_t>(k)];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          fail("\"tcp\".\"matrix\" holds a non-number");
        matrix(r, k) = v.get<double>();
      }
    }
    const Eigen::Matrix3d rotation = matrix.topLeftCorner<3, 3>();
    if ((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() >
            kRotationOrthonormalTolerance ||
        rotation.determinant() < 0.0)
      fail("\"tcp\".\"matrix\" is not a rigid transform");
    p.pose.tcp.linear() = rotation;
    p.pose.tcp.translation() = matrix.topRightCorner<3, 1>();
    if (g.contains("contacts")) {
      if (!g["contacts"].is_array()) fail("\"contacts\" must be an array");
      for (const nlohmann::json& c : g["contacts"]) {
        if (!c.is_object() || !c.contains("torsion_radius")) continue;  // an unrated contact
        const nlohmann::json& e = c["torsion_radius"];
        const nlohmann::json& q = c.contains("position") ? c["position"] : nlohmann::json();
        if (!e.is_number() || !std::isfinite(e.get<double>()) || e.get<double>() < 0.0)
          fail("\"contacts\"[].\"torsion_radius\" must be a number >= 0");
        if (!q.is_array() || q.size() != 3 ||
            !std::all_of(q.begin(), q.end(), [](const nlohmann::json& v) {
              return v.is_number() && std::isfinite(v.get<double>());
            }))
          fail("\"contacts\"[].\"position\" must be 3 numbers");
        const Eigen::Vector3d position(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
        p.pose.torsion_radius[static_cast<size_t>(pad_side(p.pose.tcp, position))] =
            e.get<double>();
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace quadgrasp
