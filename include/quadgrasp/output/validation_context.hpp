// The context a validation JSON reports beside its results, from the scene that ran them:
// the gripper as simulated (its grip force the scene's), the object's mass and convexity
// (without the hull's planes), the settings and where the grasps came from.
#pragma once

#include <string>

#include "quadgrasp/output/validation_json.hpp"

namespace quadgrasp {

ValidationContext make_validation_context(const MeshReport& mesh, const Gripper& gripper,
                                          const ValidationScene& scene,
                                          const ValidationSettings& settings,
                                          const std::string& grasps_source);

}  // namespace quadgrasp
