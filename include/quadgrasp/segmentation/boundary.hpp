// Boundary features of a planar surface: the ellipse of its region (method.md 4.1, 4.3: its
// axes are the approach axes of plane grasps).
//
// Input: the patch's area centroid and covariance (object frame, metres) and the plane's unit
// normal. Output: BoundaryEllipse: centre, major/minor axes in the plane and semi-axes.
#pragma once

#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// The ellipse of a planar region from its area moments (the Legendre ellipse: a filled
/// ellipse of semi-axes (a, b) has variances a^2/4 and b^2/4 along its axes, so the semi-axes
/// are 2 sqrt(variance)): exact for an elliptical patch whatever its meshing, and what
/// segmentation reports as a plane's boundary ellipse. covariance: the area covariance of
/// the patch (m^2); center: its area centroid.
BoundaryEllipse region_ellipse(const Eigen::Vector3d& center, const Eigen::Matrix3d& covariance,
                               const Eigen::Vector3d& normal);

}  // namespace quadgrasp
