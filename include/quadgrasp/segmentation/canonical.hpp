// The canonical form of a fitted quadric and its classification (method.md, section 3), and
// the principal curvatures of a surface at a point.
//
// Input: a Quadric in the object frame (metres), scaled so that |grad f| ~ 1 on the surface
// (segmentation's fits are), with grad f pointing out of the object. Output: CanonicalForm:
// centre, rotation, coefficients (a, b, c) of a x^2 + b y^2 + c z^2 = 1, semi-axes and the
// type, with the column order of Surface::rotation (surface.hpp).
#pragma once

#include <Eigen/Core>

#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// Scale-free tolerances of the classification.
struct ClassificationTolerances {
  /// An eigenvalue of A is ~0 when |lambda| <= this times the largest |lambda|.
  double zero_eigenvalue_ratio = 1e-3;
  /// The constant of the centred form is ~0 (a cone or a plane pair) when
  /// |k| * max |lambda| <= this.
  double zero_constant_ratio = 1e-4;
  /// grad f along an axis where A vanishes is significant (a paraboloid, not a cylinder) when
  /// its magnitude exceeds this (|grad f| ~ 1 on the surface).
  double linear_term = 0.1;
};

struct CanonicalForm {
  SurfaceType type = SurfaceType::kDegenerate;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< proper rotation
  Eigen::Vector3d coefficients = Eigen::Vector3d::Zero();  ///< 1/m^2
  Eigen::Vector3d radii = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  bool convex = true;  ///< the object is on the side of the quadric containing its centre
};

/// Canonical form of q. patch_centroid fixes the centre along axes where the quadric has no
/// centre (a cylinder's axis): it is projected onto the axis line. A q with A = 0 is a plane.
CanonicalForm canonical_form(const Quadric& q, const Eigen::Vector3d& patch_centroid,
                             const ClassificationTolerances& tolerances = {});

/// Principal curvatures at a point on (or near) a surface. Positive curvature bends away from
/// the outward normal (a ball: +1/r both), negative towards it (a bowl's inside).
struct PrincipalCurvatures {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();      ///< unit, outward
  Eigen::Vector3d direction1 = Eigen::Vector3d::UnitX();  ///< unit, tangent, of curvature1
  Eigen::Vector3d direction2 = Eigen::Vector3d::UnitY();  ///< unit, tangent, of curvature2
  double curvature1 = 0.0;                                ///< 1/m, the larger in magnitude
  double curvature2 = 0.0;                                ///< 1/m
  /// Radii of curvature 1/|curvature|, m; infinity where the curvature is 0.
  double radius1() const;
  double radius2() const;
};

/// Curvatures of the implicit surface q(x) = 0 at x (Goldman, "Curvature formulas for
/// implicit curves and surfaces", CAGD 22, 2005: the shape operator is the Hessian projected
/// on the tangent plane over |grad f|). Zero curvatures where grad f vanishes.
PrincipalCurvatures principal_curvatures(const Quadric& q, const Eigen::Vector3d& x);

/// The same for a segmented surface: planes have zero curvature, others use surface.quadric.
PrincipalCurvatures principal_curvatures(const Surface& surface, const Eigen::Vector3d& x);

}  // namespace quadgrasp
