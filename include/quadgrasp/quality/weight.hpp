// What a grasp's wrench space means for a person: can it hold the object's weight in every
// orientation, and how far from the grasp line may the centre of mass lie.
//
// Input: the grasp wrench space's hull (L1, unit total normal force, torques about the
// centre of mass c divided by the torque scale rho; wrench_space.hpp), the total normal
// force the fingers apply (N), the weight m g (N), c, two points on the grasp line and rho.
// Output: a WeightCheck. The condition per facet (n_f, n_tau; d) for gravity along any unit u
// with the centre of mass at q:  m g |n_f + n_tau x (q - c) / rho| <= F d  (see rating.hpp).
//
// Per finger: each finger presses with a normal force between 0 and the grip force N, so the
// wrenches the grasp can apply are N (K_1 + K_2), K_i = conv({0} u W_i) the i-th contact's
// unit-normal-force wrenches W_i with the origin, "+" the Minkowski sum (its vertices are
// among 0, w_1i, w_2j and w_1i + w_2j). The pooled L1 space 2N conv(W_1 u W_2) lets one finger
// carry the whole 2N and so can overstate the held weight up to 2x; per_finger_hull gives
// the per-finger set, which check_weight then takes with F = N.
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

/// The hull of conv({0} u W_1) + conv({0} u W_2) (unit normal force per finger; see the top).
/// Throws HullError if Qhull fails.
HalfspaceHull per_finger_hull(const Eigen::Matrix<double, 6, Eigen::Dynamic>& first,
                              const Eigen::Matrix<double, 6, Eigen::Dynamic>& second);

/// N, the largest weight held with gravity along the unit direction `down` (object frame) and
/// the centre of mass at c: the grasp must apply -m g [down; 0], so per facet
/// m g (-n_f . down) <= F d. Infinite when no facet limits it; 0 without force closure.
double max_weight_along(const HalfspaceHull& hull, double force, const Eigen::Vector3d& down);

/// N, upper bounds of the figures of check_weight (max_weight) and max_weight_along (along
/// `down` and along -`down`) for the hull of `points`, from the hull of a subset of them:
/// each facet n . x <= d of `inner`, moved out to the farthest of the points
/// (n . x <= max_i n . p_i), is a halfspace holding the whole hull, so the figures it allows
/// bound the whole hull's from above (the same per-facet conditions as above). Where a moved
/// facet leaves the origin outside, every bound is 0; where `inner` has no facets (not full
/// dimensional), every bound is infinite. Costs a product of the facets with the points, not
/// a hull.
struct WeightUpperBounds {
  double max_weight = 0.0;
  double along_down = 0.0;
  double along_up = 0.0;
};
WeightUpperBounds weight_upper_bounds(const HalfspaceHull& inner,
                                      const Eigen::Matrix<double, 6, Eigen::Dynamic>& points,
                                      double force, const Eigen::Vector3d& down);
}  // namespace quadgrasp
