// Internal: the compiled MuJoCo model of a validation scene and one simulation state, as
// RAII handles. Only src/simulation/ includes MuJoCo.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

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
  int object_geom = -1, pad_left = -1, pad_right = -1;
  int object_qpos = -1, object_qvel = -1;  // free joint addresses
  int hand_qpos = -1, hand_qvel = -1;
  int finger_left_qpos = -1, finger_right_qpos = -1;
  int finger_left_qvel = -1, finger_right_qvel = -1;
  int actuator_left = -1, actuator_right = -1;
};

struct ValidationScene::Impl {
  ModelPtr model;
  SceneIds ids;
  MeshBvh mesh;  // the mesh and its BVH, for the concave contact checks
  Gripper gripper;
  ValidationSettings settings;
  ConvexityAnalysis convexity;
  double object_mass = 0.0;
  double grip_force = 0.0;
  double finger_travel = 0.0;           // m per finger, from max_width to min_width
  double default_torsion_radius = 0.0;  // m, for a pad without a planned radius
};

struct SimulationState::Impl {
  ModelPtr model;  // a copy of the scene's: the pads' torsional friction is set per test
  DataPtr data;
};

/// The torsion radius for a pad without a planned one (ValidationSettings::torsion_radius).
double default_torsion_radius(const Gripper& gripper, const ValidationSettings& settings);

/// The MJCF text of the scene (the object mesh is the VFS file "object.stl").
std::string scene_xml(const Gripper& gripper, const MassProperties& mass,
                      const ValidationSettings& settings, double grip_force);

/// The mesh as binary STL bytes (MuJoCo 2.2.2 rejects ASCII STL).
std::string binary_stl(const TriangleMesh& mesh);

}  // namespace quadgrasp
