// JSON of `quadgrasp validate`, and reading the grasps of a `quadgrasp plan` result.
//
// Output (validation_to_json): top-level `grasps`, each {`rank`, `held_fraction`,
// `directions`: [{`gravity` (unit vector, object frame), `result`, `reason`, `displacement`
// (m), `rotation_deg`, `closed_width` (m, null before the close)}]}, plus `mesh`, `object`
// (mass, volumes, concavity), `gripper` (every field, as simulated) and `settings`. Deterministic:
// no timings.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/simulation/validate.hpp"

namespace quadgrasp {

/// What the validate command reports besides the results.
struct ValidationContext {
  MeshReport mesh;
  Gripper gripper;           ///< as simulated (grip_force: the one used)
  double object_mass = 0.0;  ///< kg
  ConvexityAnalysis convexity;
  ValidationSettings settings;
  std::string grasps_source;       ///< the plan file the grasps came from
  double held_displacement = 0.0;  ///< m, the limit judged
  double held_rotation = 0.0;      ///< rad, the limit judged
  int coarse_parts = 0;            ///< convex parts of the coarse decomposition (0: the mesh)
  int local_models = 0;            ///< collision models built around a grasp
};

nlohmann::json to_json(const DirectionResult& result);
nlohmann::json to_json(const GraspValidation& validation);
nlohmann::json to_json(const ValidationSettings& settings);

nlohmann::json validation_to_json(const std::vector<GraspValidation>& grasps,
                                  const ValidationContext& context);

/// A grasp of a plan result as validate uses it.
/// One grasp of a plan's JSON (not the library's PlannedGrasp: only what validate reads).
struct PlanEntry {
  GraspPose pose;
  bool feasible = true;
};

/// What a plan was made for (its "binding" object, output/plan_json.cpp).
struct PlanBinding {
  std::string mesh_hash;  ///< hex, mesh/hash.hpp
  std::string unit;
  double scale_to_metres = 1.0;
  std::string gripper;       ///< name
  std::string gripper_hash;  ///< hex, gripper/hash.hpp
};

/// The plan's binding; nullopt when the plan has none (written before bindings existed).
/// Throws InputError naming `file` for a malformed one.
std::optional<PlanBinding> read_plan_binding(const std::string& text, const std::string& file);

/// The binding of a loaded mesh (its report and mesh_hash) and gripper, as a plan of them
/// records it.
PlanBinding binding_of(const MeshReport& mesh, std::uint64_t mesh_hash, const Gripper& gripper);

/// What differs between a plan's binding and the inputs' ("the mesh (hash a != b)", "the
/// unit (mm != m)", ...); empty when they match. Scales compare to a relative 1e-12.
std::vector<std::string> binding_differences(const PlanBinding& plan, const PlanBinding& inputs);

/// Parses the JSON text of a `quadgrasp plan` result: grasps[].rank, .tcp.matrix (4x4 rows,
/// object frame, metres), .width (m), .feasible (default true) and, when present,
/// .contacts[].position and .torsion_radius (m; each assigned to the pad on its side of the
/// TCP frame, pose.torsion_radius; absent: 0, the settings' default), in file order. Throws
/// InputError naming `file` and the problem for invalid JSON or a missing/invalid field.
std::vector<PlanEntry> read_planned_grasps(const std::string& text, const std::string& file);

}  // namespace quadgrasp
