// A surface of the piecewise quadric approximation: one cluster of faces with its fitted
// plane or quadric, its canonical form and the boundary features grasp generation needs.
//
// This is the contract between segmentation (which produces surfaces) and the grasp stages
// (which consume them). All lengths in metres, all positions and directions in the object
// frame (the mesh's frame).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

namespace quadgrasp {

/// What a fitted surface is. Only planes, ellipsoids, elliptic cylinders and hyperboloids of
/// one sheet take part in grasp generation; the rest are reported for what they are.
enum class SurfaceType {
  kPlane,
  kEllipsoid,
  kEllipticCylinder,
  kHyperboloidOneSheet,
  kHyperboloidTwoSheets,
  kCone,
  kEllipticParaboloid,
  kHyperbolicParaboloid,
  kParabolicCylinder,
  kHyperbolicCylinder,
  kDegenerate,  ///< plane pairs, lines, points, imaginary or unclassifiable fits
};

/// "plane", "ellipsoid", "elliptic_cylinder", "hyperboloid_one_sheet",
/// "hyperboloid_two_sheets", "cone", "elliptic_paraboloid", "hyperbolic_paraboloid",
/// "parabolic_cylinder", "hyperbolic_cylinder", "degenerate".
std::string to_string(SurfaceType type);

/// True for the four types grasp generation uses.
bool is_graspable(SurfaceType type);

/// An implicit quadric f(x) = x^T A x + b^T x + c = 0 in the object frame (metres). A plane
/// has A = 0. The sign convention: f < 0 inside the object near the patch, f > 0 outside,
/// so grad f points outward.
struct Quadric {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double c = 0.0;

  double value(const Eigen::Vector3d& x) const { return x.dot(A * x) + b.dot(x) + c; }
  Eigen::Vector3d gradient(const Eigen::Vector3d& x) const { return 2.0 * A * x + b; }
};

/// The ellipse fitted to a plane's boundary points, in the plane.
struct BoundaryEllipse {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d major_axis = Eigen::Vector3d::UnitX();  ///< unit, in the plane
  Eigen::Vector3d minor_axis = Eigen::Vector3d::UnitY();  ///< unit, in the plane
  double major_radius = 0.0;                              ///< m
  double minor_radius = 0.0;                              ///< m
};

struct Surface {
  int id = 0;
  SurfaceType type = SurfaceType::kDegenerate;
  std::vector<int> faces;  ///< indices into the segmented mesh's faces, ascending
  double area = 0.0;       ///< m^2
  double rms_error = 0.0;  ///< m, geometric distance of the faces to the fitted surface
  double max_error = 0.0;  ///< m

  Quadric quadric;  ///< the fit in general form, object frame

  /// Canonical frame: x_object = center + rotation * x_canonical. For quadrics the surface
  /// is a x^2 + b y^2 + c z^2 = 1 there, (a, b, c) = canonical_coefficients (1/m^2).
  /// Column order: ellipsoid, radii decreasing; elliptic cylinder, columns 0 and 1 the
  /// cross-section (radii decreasing), column 2 the axis; hyperboloid of one sheet, columns
  /// 0 and 1 the positive coefficients (radii decreasing), column 2 the negative one (the
  /// axis). For a plane: center is the area centroid of the patch, column 2 the normal.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns: principal axes
  Eigen::Vector3d canonical_coefficients = Eigen::Vector3d::Zero();
  /// Semi-axes 1/sqrt(|coefficient|), m; infinity where the coefficient is ~0.
  Eigen::Vector3d radii = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());

  /// Cylinder and hyperboloid: unit axis (= rotation.col(2)) and the patch's extent along
  /// it, as signed distances from center.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double axis_min = 0.0;
  double axis_max = 0.0;

  /// Plane: outward unit normal and offset, normal . x = offset.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;

  /// True when the object lies inside the quadric over this patch (a ball, a can's side);
  /// false for a concave patch (a bowl's inner face). Planes: true.
  bool convex = true;

  /// Vertices on the border between this surface and others (or on the mesh boundary).
  std::vector<Eigen::Vector3d> boundary_points;
  Eigen::Vector3d boundary_centroid = Eigen::Vector3d::Zero();
  BoundaryEllipse boundary_ellipse;  ///< planes only
  std::vector<int> neighbors;        ///< ids of adjacent surfaces, ascending
};

}  // namespace quadgrasp
