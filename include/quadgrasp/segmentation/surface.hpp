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
#include <variant>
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

/// What a surface fitted as a plane has besides the common fields.
struct PlanePart {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward unit normal (= rotation.col(2))
  double offset = 0.0;                                ///< m: normal . x = offset
  BoundaryEllipse boundary_ellipse;                   ///< fitted to the patch's extent
};

/// What a surface fitted as a quadric has besides the common fields.
struct QuadricPart {
  /// (a, b, c) of a x^2 + b y^2 + c z^2 = 1 in the canonical frame, 1/m^2.
  Eigen::Vector3d coefficients = Eigen::Vector3d::Zero();
  /// Semi-axes 1/sqrt(|coefficient|), m; infinity where the coefficient is ~0.
  Eigen::Vector3d radii = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  /// Elliptic cylinder and hyperboloid of one sheet: the patch's extent along the axis
  /// (Surface::axis()), as signed distances from Surface::center, m; 0 for the other types.
  double axis_min = 0.0;
  double axis_max = 0.0;
  /// True when the object lies inside the quadric over this patch (a ball, a can's side);
  /// false for a concave patch (a bowl's inner face).
  bool convex = true;
};

struct Surface {
  int id = 0;
  SurfaceType type = SurfaceType::kDegenerate;
  std::vector<int> faces;  ///< indices into the segmented mesh's faces, ascending
  double area = 0.0;       ///< m^2
  double rms_error = 0.0;  ///< m, geometric distance of the faces to the fitted surface
  double max_error = 0.0;  ///< m

  Quadric quadric;  ///< the fit in general form, object frame (a plane: A = 0)

  /// Canonical frame: x_object = center + rotation * x_canonical. For quadrics the surface
  /// is a x^2 + b y^2 + c z^2 = 1 there, (a, b, c) = QuadricPart::coefficients. Column
  /// order: ellipsoid, radii decreasing; elliptic cylinder, columns 0 and 1 the cross-section
  /// (radii decreasing), column 2 the axis; hyperboloid of one sheet, columns 0 and 1 the
  /// positive coefficients (radii decreasing), column 2 the negative one (the axis). For a
  /// plane: center is the area centroid of the patch, columns 0 and 1 its in-plane principal
  /// axes (major first), column 2 the normal.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns: principal axes

  /// The plane's or the quadric's own fields: a plane fit (type kPlane, or kDegenerate for a
  /// patch without area) holds a PlanePart, every other fit a QuadricPart.
  std::variant<PlanePart, QuadricPart> part = PlanePart{};

  /// Vertices on the border between this surface and others (or on the mesh boundary).
  std::vector<Eigen::Vector3d> boundary_points;
  Eigen::Vector3d boundary_centroid = Eigen::Vector3d::Zero();
  std::vector<int> neighbors;  ///< ids of adjacent surfaces, ascending

  bool is_plane_fit() const { return std::holds_alternative<PlanePart>(part); }
  /// The plane's fields; throws std::bad_variant_access for a quadric.
  const PlanePart& plane() const { return std::get<PlanePart>(part); }
  PlanePart& plane() { return std::get<PlanePart>(part); }
  /// The quadric's fields; throws std::bad_variant_access for a plane.
  const QuadricPart& quadric_part() const { return std::get<QuadricPart>(part); }
  QuadricPart& quadric_part() { return std::get<QuadricPart>(part); }
  /// Cylinder and hyperboloid: the unit axis; a plane: the normal (rotation.col(2) both).
  Eigen::Vector3d axis() const { return rotation.col(2); }
  /// True when the object lies inside the surface over the patch (QuadricPart::convex); a
  /// plane is convex.
  bool convex() const { return is_plane_fit() || quadric_part().convex; }
  /// Semi-axes, m; a plane's are infinite.
  Eigen::Vector3d radii() const {
    return is_plane_fit() ? Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())
                          : quadric_part().radii;
  }
  /// Canonical coefficients, 1/m^2; a plane's are 0.
  Eigen::Vector3d canonical_coefficients() const {
    return is_plane_fit() ? Eigen::Vector3d::Zero() : quadric_part().coefficients;
  }
};

}  // namespace quadgrasp
