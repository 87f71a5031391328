// JSON form of a plan (`quadgrasp plan`; field meanings in docs/readme/quality.md).
//
// Top level: mesh (the info report), gripper, tolerance, surfaces (as `segment` gives them),
// friction, torque_scale, center_of_mass, mass, limit_surface_samples (per contact) and
// limit_surface_sampling {azimuths, rings}, grasps (ranked), summary (counts by kind and by
// rejection), timing (seconds per stage). A grasp: rank, kind, surfaces, score, epsilon,
// feasible, rejection, width, tcp {position, quat_wxyz, matrix}, base, contacts [{surface,
// position, normal, pressure, torsion_radius, area, ...}], and what a person can act on:
// holds_weight, max_mass, com_offset, max_com_offset, hold_class ("every_orientation",
// "approach_down", "none"), max_mass_approach_down, placement ("paper" | "searched"),
// support_clearance (m, null without a support plane), alternatives (near-duplicates it
// stands for), duplicate_of (the kept grasp's rank, near-duplicates only). A rejected posture
// has score 0 and epsilon null and its contacts carry no pressure.
//
// Which postures `grasps` holds (PlanJsonOptions): by default the first `top` distinct
// feasible grasps (top < 0: all of them); with all_postures every posture, near-duplicates
// and rejected ones included. The summary always counts every posture (by kind, by
// rejection, by hold class).
#pragma once

#include <nlohmann/json.hpp>

#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/plan/plan.hpp"

namespace quadgrasp {

nlohmann::json to_json(const RatedContact& contact);
nlohmann::json to_json(const PlannedGrasp& grasp, const Gripper& gripper);
struct PlanJsonOptions {
  int top = -1;               ///< distinct grasps listed; < 0: all
  bool all_postures = false;  ///< list every posture (top ignored)
};

nlohmann::json to_json(const Plan& plan, const MeshReport& mesh, const Gripper& gripper,
                       const PlanJsonOptions& options = {});

}  // namespace quadgrasp
