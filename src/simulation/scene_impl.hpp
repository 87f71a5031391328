// Internal: the compiled MuJoCo models of a validation scene and one simulation state, as
// RAII handles. Only src/simulation/ includes MuJoCo.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/simulation/decomposition.hpp"
#include "quadgrasp/simulation/validate.hpp"

namespace quadgrasp {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Ids of what the simulation reads and drives.
struct SceneIds {
  int object_body = -1, hand_body = -1;
  int pad_left = -1, pad_right = -1, palm = -1;
  int object_qpos = -1, object_qvel = -1;  // free joint addresses
  int hand_qpos = -1, hand_qvel = -1;
  int finger_left_qpos = -1, finger_right_qpos = -1;
  int finger_left_qvel = -1, finger_right_qvel = -1;
  int actuator_left = -1, actuator_right = -1;
};

/// The object's collision geometry at one level: the mesh itself (a convex object: MuJoCo's
/// hull of it is the object) or the parts of a convex decomposition (model null for the
/// coarse level, which is only a base).
struct CollisionLevel {
  std::shared_ptr<const ConvexDecomposition> parts;  // null: the mesh itself
  ModelPtr model;
  SceneIds ids;
};

/// The object's collision geometry: the mesh itself (MuJoCo's hull of it), where a convex
/// object's grasps are tried first; the coarse decomposition's parts (no model: the base of
/// the levels built around grasps, local_parts.hpp: the coarse parts that do not stand out
/// near the fingers, and convex pieces of the mesh under the pads). A grasp whose pads or
/// contacts are off the mesh's hull goes to the level built around it; the coarse parts of a
/// convex object are computed for the first grasp that needs them.
inline constexpr int kHullLevel = 0;
inline constexpr int kCoarseLevel = 1;
inline constexpr int kLevels = 2;

/// The collision level built around one grasp (its TCP pose and width), once.
struct LocalLevel {
  std::once_flag built;
  CollisionLevel level;
};

struct ValidationScene::Impl {
  MeshBvh mesh;  // the object's surface, for the faithfulness checks
  std::uint64_t mesh_hash = 0;
  MassProperties mass;
  Gripper gripper;
  ValidationSettings settings;
  ConvexityAnalysis convexity;
  double object_mass = 0.0;
  double grip_force = 0.0;
  double finger_travel = 0.0;           // m per finger, from max_width to min_width
  double default_torsion_radius = 0.0;  // m, for a pad without a planned radius
  double max_displacement = 0.0;        // m, as judged (settings or the pad default)
  double max_rotation = 0.0;            // rad, as judged
  std::shared_ptr<DecompositionCache> cache;
  int first_level = kHullLevel;  // kCoarseLevel for a concave object (no grasp on its hull)
  // levels[first_level] is built with the scene, the coarse parts of a convex object on
  // first use (once each).
  mutable std::array<CollisionLevel, kLevels> levels;
  mutable std::array<std::once_flag, kLevels> built;
  /// The level, building it on first use (thread-safe).
  const CollisionLevel& level(int index) const;
  // Levels built around grasps, by a hash of the TCP pose, opening and width.
  mutable std::mutex local_mutex;
  mutable std::map<std::uint64_t, std::shared_ptr<LocalLevel>> local_levels;
  /// The level built around the grasp, building it on first use (thread-safe).
  const CollisionLevel& local_level(const GraspPose& grasp, double opening) const;
  // MuJoCo 2.2.2's compiler swaps process-wide error handlers while it runs: this scene's
  // compiles (levels built inside validate_grasps' workers) take turns.
  mutable std::mutex compile_mutex;
};

struct SimulationState::Impl {
  const ValidationScene::Impl* scene = nullptr;
  // Per level, copies of the scene's model (each test sets its pads' torsional friction)
  // and their data, made on first use by this state's thread.
  std::array<ModelPtr, kLevels> models;
  std::array<DataPtr, kLevels> data;
  void ensure(int level);
  // A copy of the last local level used (its source, the scene's) and its data.
  const CollisionLevel* local_source = nullptr;
  ModelPtr local_model;
  DataPtr local_data;
  void ensure_local(const CollisionLevel& level);
};

/// The torsion radius for a pad without a planned one (ValidationSettings::torsion_radius).
double default_torsion_radius(const Gripper& gripper, const ValidationSettings& settings);
// s, MuJoCo's contact time constant (solref[0]) for an object of `mass` at `timestep`: the
// pad's Winkler stiffness against the mass, at least settings.solref_min_steps steps.
double contact_time_constant(const Gripper& gripper, double mass,
                             const ValidationSettings& settings, double timestep);

/// The MJCF text of the scene: the object as one mesh geom per entry of `object_meshes`
/// (VFS file names), with the mesh's own mass and inertia as an explicit inertial.
std::string scene_xml(const Gripper& gripper, const MassProperties& mass,
                      const ValidationSettings& settings, double grip_force,
                      const std::vector<std::string>& object_meshes);

/// The mesh as binary STL bytes (MuJoCo 2.2.2 rejects ASCII STL).
std::string binary_stl(const TriangleMesh& mesh);

/// MuJoCo 2.2.2 prints a warning (stdout and MUJOCO_LOG.TXT) only while its counter is 0:
/// after mj_resetData every counter is armed at this value, so nothing prints and no
/// process-wide hook is needed; a count above it means the warning happened.
inline constexpr int kArmedWarningCount = 1;
void reset_quietly(const mjModel* m, mjData* d);

}  // namespace quadgrasp
