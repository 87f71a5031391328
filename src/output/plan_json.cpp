#include "quadgrasp/output/plan_json.hpp"

#include <cmath>
#include <map>

#include "quadgrasp/gripper/hash.hpp"
#include "quadgrasp/output/candidates_json.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/segmentation_json.hpp"

namespace quadgrasp {
namespace {

nlohmann::json vec2(const Eigen::Vector2d& v) { return nlohmann::json::array({v(0), v(1)}); }

// What a robot needs to read the numbers right: the unit of every kind of quantity and the
// frame of every pose.
nlohmann::json units_json() {
  return {{"length", "m"},
          {"mass", "kg"},
          {"force", "N"},
          {"pressure", "Pa"},
          {"stiffness", "Pa/m"},
          {"time", "s"},
          {"angle", "rad (keys ending in _deg: degrees)"},
          {"area", "m^2"},
          {"acceleration", "m/s^2"},
          {"torque", "N m"}};
}

nlohmann::json frames_json(const PlanJsonOptions& options) {
  nlohmann::json j;
  j["object"] =
      "the mesh file's frame scaled to metres; every position, direction and pose is in it";
  j["tcp"] =
      "grasp pose: origin midway between the pad surfaces, +z the approach (palm toward "
      "object), +x the closing axis, y = z x x";
  j["base"] = "the gripper's flange / coupling: the TCP axes, origin at z = -tcp_offset";
  if (options.hand_frame)
    j["hand"] = options.hand_frame->name + ": the URDF link (" + options.hand_frame->source +
                "), origin at the base frame's";
  j["quaternions"] = "unit, w >= 0; quat_wxyz = [w, x, y, z], quat_xyzw = [x, y, z, w] (ROS)";
  return j;
}

}  // namespace

nlohmann::json to_json(const RatedContact& c) {
  const ContactPressure& p = c.pressure;
  nlohmann::json j;
  j["surface"] = c.surface_id;
  j["position"] = to_json(c.position);
  j["normal"] = to_json(c.normal);
  j["pressure"] = to_string(p.model);
  j["torsion_radius"] = p.torsion_radius;
  j["area"] = p.area;
  j["center_of_pressure"] = to_json(c.center_of_pressure);
  j["tangent_u"] = to_json(c.tangent_u);
  j["tangent_v"] = to_json(c.tangent_v);
  j["pad"] = {{"u_min", c.pad.u_min},
              {"u_max", c.pad.u_max},
              {"v_min", c.pad.v_min},
              {"v_max", c.pad.v_max}};
  j["curvatures"] = vec2(p.curvatures);
  j["semi_axes"] = vec2(p.semi_axes);
  j["delta"] = p.delta;
  j["stiffness"] = p.stiffness;
  j["normal_force"] = p.force;
  j["peak_pressure"] = p.peak_pressure;
  j["closed_form"] = p.closed_form;
  j["clipped"] = p.clipped;
  return j;
}

nlohmann::json to_json(const PlannedGrasp& g, const Gripper& gripper,
                       const PlanJsonOptions& options) {
  // The candidate's own fields (kind, surfaces, poses, width, contacts, screening), then the
  // rating: rated contacts replace the bare ones.
  nlohmann::json j = to_json(g.candidate, gripper);
  j["rank"] = g.rank;
  j["placement"] = to_string(g.candidate.placement);
  j["support_clearance"] = std::isnan(g.candidate.support_clearance)
                               ? nlohmann::json(nullptr)
                               : nlohmann::json(g.candidate.support_clearance);
  j["alternatives"] = g.alternatives;
  if (g.duplicate_of > 0) j["duplicate_of"] = g.duplicate_of;
  j["score"] = g.score();
  j["epsilon"] = g.rating ? nlohmann::json(g.rating->epsilon) : nlohmann::json(nullptr);
  if (options.hand_frame) {
    j["hand"] = pose_to_json(hand_pose(*options.hand_frame, gripper, g.candidate.tcp));
    j["hand"]["frame"] = options.hand_frame->name;
  }
  if (g.rating) {
    nlohmann::json contacts = nlohmann::json::array();
    for (const RatedContact& k : g.rating->contacts) contacts.push_back(to_json(k));
    j["contacts"] = contacts;
    const GraspRating& r = *g.rating;
    j["force_closure"] = r.force_closure;
    j["holds_weight"] = r.holds_weight;
    j["max_mass"] = r.max_mass;
    j["hold_class"] = to_string(r.hold_class);
    j["max_mass_approach_down"] = r.max_mass_approach_down;
    j["weight_exact"] = r.weight_exact;
    // Only grasps past those plan reports carry the soft contacts' figures (plan.hpp).
    if (r.weight_from_soft) j["weight_from_soft"] = true;
    j["com_offset"] = r.com_offset;
    j["max_com_offset"] = r.max_com_offset;
    j["hull_facets"] = r.hull_facets;
    j["total_normal_force"] = r.total_normal_force;
  }
  return j;
}

nlohmann::json to_json(const Plan& plan, const MeshReport& mesh, const Gripper& gripper,
                       const PlanJsonOptions& options) {
  nlohmann::json j;
  j["schema_version"] = kPlanSchemaVersion;
  j["units"] = units_json();
  j["frames"] = frames_json(options);
  j["mesh"] = to_json(mesh);
  j["gripper"] = to_json(gripper);
  j["tolerance"] = plan.segmentation.tolerance;
  nlohmann::json surfaces = nlohmann::json::array();
  for (const Surface& s : plan.segmentation.surfaces) surfaces.push_back(to_json(s));
  j["surfaces"] = surfaces;
  j["friction"] = plan.friction;
  j["torque_scale"] = plan.torque_scale;
  j["center_of_mass"] = to_json(plan.center_of_mass);
  j["mass"] = plan.mass;
  j["gravity"] = kStandardGravity;
  j["limit_surface_samples"] = plan.sampling.count();
  j["limit_surface_sampling"] = {{"azimuths", plan.sampling.azimuths},
                                 {"rings", plan.sampling.rings}};
  nlohmann::json grasps = nlohmann::json::array();
  std::map<std::string, int> by_kind, by_rejection, by_hold_class, by_placement;
  int listed = 0;
  for (const PlannedGrasp& g : plan.grasps) {
    const bool wanted =
        options.all_postures || (g.distinct() && (options.top < 0 || listed < options.top));
    if (wanted) {
      grasps.push_back(to_json(g, gripper, options));
      ++listed;
    }
    ++by_kind[to_string(g.candidate.kind)];
    if (!g.candidate.feasible()) ++by_rejection[to_string(g.candidate.rejection)];
    if (g.distinct() && g.rating) ++by_hold_class[to_string(g.rating->hold_class)];
    if (g.candidate.feasible()) ++by_placement[to_string(g.candidate.placement)];
  }
  j["grasps"] = grasps;
  if (options.mesh_hash) j["binding"] = plan_binding(mesh, *options.mesh_hash, gripper);
  j["summary"] = {{"candidates", plan.grasps.size()},
                  {"feasible", plan.feasible_count()},
                  {"distinct", plan.distinct_count()},
                  {"listed", listed},
                  {"by_kind", by_kind},
                  {"by_rejection", by_rejection},
                  {"distinct_by_hold_class", by_hold_class},
                  {"feasible_by_placement", by_placement},
                  {"placements_screened", plan.placements_screened},
                  {"placements_rated", plan.placements_rated},
                  {"contacts_rated", plan.contacts_rated},
                  {"contact_pairs_rated", plan.pairs_rated}};
  j["timing"] = {{"load_s", plan.timing.load_s},       {"model_s", plan.timing.model_s},
                 {"segment_s", plan.timing.segment_s}, {"candidates_s", plan.timing.candidates_s},
                 {"rating_s", plan.timing.rating_s},   {"total_s", plan.timing.total_s}};
  return j;
}

nlohmann::json plan_binding(const MeshReport& mesh, std::uint64_t mesh_hash,
                            const Gripper& gripper) {
  return {{"mesh_hash", hex_hash(mesh_hash)},
          {"unit", to_string(mesh.load.unit)},
          {"scale_to_metres", mesh.load.scale_to_metres},
          {"gripper", gripper.name},
          {"gripper_hash", hex_hash(gripper_hash(gripper))}};
}

}  // namespace quadgrasp
