// JSON form of a plan (`quadgrasp plan`; field meanings in README.md, `quadgrasp plan`).
//
// Top level: schema_version (kPlanSchemaVersion), units (every quantity's unit), frames
// (what each pose is relative to), mesh (the info report; `file_unit` is the input file's
// unit, every number is in metres), gripper, tolerance, surfaces (as `segment` gives them),
// friction, torque_scale, center_of_mass, mass, limit_surface_samples (per contact) and
// limit_surface_sampling {azimuths, rings}, grasps (ranked), summary (counts by kind and by
// rejection), timing (seconds per stage). A grasp: rank, kind, surfaces, score, epsilon,
// feasible, rejection, width, tcp {position, quat_wxyz, matrix}, base, contacts [{surface,
// position, normal, pressure, torsion_radius, area, ...}], and what a person can act on:
// holds_weight, max_mass, com_offset, max_com_offset, hold_class ("every_orientation",
// "approach_down", "none"), max_mass_approach_down, placement ("paper" | "searched"),
// support_clearance (m, null without a support plane), alternatives (near-duplicates it
// stands for), duplicate_of (the kept grasp's rank, near-duplicates only). A rejected posture
// has score 0 and epsilon null and its contacts carry no pressure. With a hand frame, every
// grasp also has `hand` {frame, position, quat_wxyz, quat_xyzw, matrix}: the pose of that
// URDF link (hand_frame.hpp) in the object frame.
//
// Which postures `grasps` holds (PlanJsonOptions): by default the first `top` distinct
// feasible grasps (top < 0: all of them); with all_postures every posture, near-duplicates
// and rejected ones included. The summary always counts every posture (by kind, by
// rejection, by hold class).
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include <optional>

#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/gripper/hand_frame.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/plan/plan.hpp"

namespace quadgrasp {

/// The version of the plan JSON's layout: raised when a key changes meaning or goes away.
inline constexpr int kPlanSchemaVersion = 2;

/// Distinct grasps a plan JSON lists by default (`quadgrasp plan --top`).
inline constexpr int kDefaultListedGrasps = 5;

struct PlanJsonOptions {
  std::optional<HandFrame> hand_frame;  ///< also write each grasp's pose of this link
  int top = kDefaultListedGrasps;       ///< distinct grasps listed; < 0: all
  bool all_postures = false;            ///< list every posture (top ignored)
  /// mesh/hash.hpp's hash of the loaded mesh: when set, the JSON has the plan's "binding".
  std::optional<std::uint64_t> mesh_hash;
};

nlohmann::json to_json(const RatedContact& contact);
nlohmann::json to_json(const PlannedGrasp& grasp, const Gripper& gripper,
                       const PlanJsonOptions& options = {});
nlohmann::json to_json(const Plan& plan, const MeshReport& mesh, const Gripper& gripper,
                       const PlanJsonOptions& options = {});

/// What a plan is bound to, the plan JSON's "binding": {mesh_hash (hex of mesh/hash.hpp's
/// hash of the loaded mesh, after unit and scale), unit, scale_to_metres, gripper (name),
/// gripper_hash (hex, gripper/hash.hpp)}. `validate --grasps` refuses a plan whose binding
/// differs from its inputs (output/validation_json.hpp).
nlohmann::json plan_binding(const MeshReport& mesh, std::uint64_t mesh_hash,
                            const Gripper& gripper);

}  // namespace quadgrasp
