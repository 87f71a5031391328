#include "quadgrasp/output/validation_context.hpp"

namespace quadgrasp {

ValidationContext make_validation_context(const MeshReport& mesh, const Gripper& gripper,
                                          const ValidationScene& scene,
                                          const ValidationSettings& settings,
                                          const std::string& grasps_source) {
  ValidationContext context;
  context.mesh = mesh;
  context.gripper = gripper;
  context.gripper.grip_force = scene.grip_force();
  context.object_mass = scene.object_mass();
  context.convexity = scene.convexity();
  context.convexity.hull_planes.clear();
  context.settings = settings;
  context.grasps_source = grasps_source;
  context.held_displacement = scene.held_displacement();
  context.held_rotation = scene.held_rotation();
  context.coarse_parts = scene.coarse_parts();
  context.local_models = scene.local_models();
  return context;
}

}  // namespace quadgrasp
