// What a grasp's wrench space means for a person: can it hold the object's weight in every
// orientation, and how far from the grasp line may the centre of mass lie.
//
// Input: the grasp wrench space's hull (L1, unit total normal force, torques about the
// centre of mass c divided by the torque scale rho; wrench_space.hpp), the total normal
// force the fingers apply (N), the weight m g (N), c, two points on the grasp line and rho.
// Output: a WeightCheck. The condition per facet (n_f, n_tau; d) for gravity along any unit u
// with the centre of mass at q:  m g |n_f + n_tau x (q - c) / rho| <= F d  (see rating.hpp).
#pragma once

#include <Eigen/Core>

#include "quadgrasp/geometry/convex_hull.hpp"

namespace quadgrasp {

struct WeightCheck {
  bool holds_weight = false;    ///< holds m g in every orientation with the CoM at c
  double max_weight = 0.0;      ///< N, the largest weight it so holds (0 without force closure)
  double com_offset = 0.0;      ///< m, distance of c from the grasp line
  double max_com_offset = 0.0;  ///< m, the largest distance of the CoM from the line it holds
};

/// Evaluates the conditions above. offset_directions (>= 8) directions about the line are
/// sampled for max_com_offset, and the worst refined by golden-section search, so the
/// result is exact up to about 1e-9 relative for the facet that limits it.
/// weight > 0, total_normal_force > 0, torque_scale > 0, line_a != line_b.
WeightCheck check_weight(const HalfspaceHull& hull, double total_normal_force, double weight,
                         const Eigen::Vector3d& center_of_mass, const Eigen::Vector3d& line_a,
                         const Eigen::Vector3d& line_b, double torque_scale,
                         int offset_directions = 36);

}  // namespace quadgrasp
