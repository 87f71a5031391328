// Local shape of a gripped surface at a contact: the gap between a flat pad lying in the
// tangent plane and the surface, to second order.
//
// For an implicit surface F(x) = 0 with gradient g and Hessian H at a surface point p, and a
// unit normal n (outward, along +-g), a point p + t - z n on the surface (t tangent) satisfies
// F(p) + g.(t - z n) + 1/2 t^T H t = 0 to second order, so z = t^T H t / (2 g.n): the second
// fundamental form II = T^T H T / (g.n) on a tangent basis T (R. Goldman, "Curvature formulas
// for implicit curves and surfaces", Computer Aided Geometric Design 22 (2005) 632-658,
// eq. (4.1)-(4.4); do Carmo, "Differential Geometry of Curves and Surfaces", 3-2). Its
// eigenvalues are the principal curvatures kappa_1 >= kappa_2 (1/m; positive where the
// surface bends away from the pad, i.e. a convex patch), their inverses the principal radii.
//
// Input: a Surface (its Quadric, type and axis), the contact point and outward normal, two
// pad axes (object frame). Output: a LocalShape in the pad's coordinates. Pure, no state.
#pragma once

#include <Eigen/Core>

#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// The gap z(x) = 1/2 x^T hessian x between the tangent plane at the contact and the
/// surface, x = (u, v) the coordinates along the tangent basis (metres), z measured into the
/// object (metres). hessian = II, the second fundamental form, 1/m.
struct LocalShape {
  Eigen::Vector3d tangent_u = Eigen::Vector3d::UnitX();  ///< unit, object frame
  Eigen::Vector3d tangent_v = Eigen::Vector3d::UnitY();  ///< unit, object frame, u x v = n
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();     ///< 1/m, in (u, v)
  Eigen::Vector2d curvatures = Eigen::Vector2d::Zero();  ///< kappa_1 >= kappa_2, 1/m
  /// Columns: principal directions of kappa_1 and kappa_2 in (u, v) coordinates.
  Eigen::Matrix2d directions = Eigen::Matrix2d::Identity();
};

/// Second fundamental form of the quadric at `point` for the given outward normal, on the
/// tangent basis obtained from `pad_u`, `pad_v` by projecting them onto the tangent plane
/// (Gram-Schmidt, u first; v flipped if needed so that u x v = normal).
/// Throws std::invalid_argument when the gradient is zero or orthogonal to the normal, or the
/// pad axes are parallel to the normal.
LocalShape quadric_local_shape(const Quadric& quadric, const Eigen::Vector3d& point,
                               const Eigen::Vector3d& normal, const Eigen::Vector3d& pad_u,
                               const Eigen::Vector3d& pad_v);

/// The local shape the contact model of the surface's type uses: a plane is flat (II = 0);
/// an elliptic cylinder is straight along its axis (the quadric's Hessian is projected onto
/// the plane across surface.axis, so a fit's small residual curvature along the axis is
/// dropped); every other type uses the quadric's curvature as it is.
LocalShape surface_local_shape(const Surface& surface, const Eigen::Vector3d& point,
                               const Eigen::Vector3d& normal, const Eigen::Vector3d& pad_u,
                               const Eigen::Vector3d& pad_v);

/// Principal curvatures (descending) and directions of a symmetric 2x2 form.
void principal_decomposition(const Eigen::Matrix2d& form, Eigen::Vector2d& curvatures,
                             Eigen::Matrix2d& directions);

}  // namespace quadgrasp
