#pragma once
// rate_contact (rating.hpp) in its two steps, for the mesh contacts that may skip the second.

#include <Eigen/Core>

#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/quality/pressure.hpp"
#include "quadgrasp/quality/rating.hpp"

namespace quadgrasp::detail {

/// A contact before its pressure is solved: its position, normal, tangents and pad rectangle
/// (contact.pressure left default), and the model and local Hessian (1/m, in the tangent
/// coordinates) the pressure is solved with.
struct ContactSetup {
  RatedContact contact;
  PressureModel model = PressureModel::kUniform;
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
};

/// The first step; throws std::invalid_argument as rate_contact does.
ContactSetup contact_setup(const GraspContact& contact, const PadFrame& pad,
                           const Gripper& gripper);

/// The second: the Winkler pressure (winkler_pressure) and the centre of pressure from it.
RatedContact with_pressure(ContactSetup setup, const Gripper& gripper);

}  // namespace quadgrasp::detail
