// Contact pressure of a soft pad pressed on a gripped surface: the Winkler elastic
// foundation (K. L. Johnson, "Contact Mechanics", 1985, sec. 4.4 and 5.9): every point of the
// rubber layer (thickness h, modulus K) acts as an independent spring, so the pressure is
//   p(x) = k max(0, delta - z(x)),   k = K / h  (Pa/m),
// over the pad rectangle, z(x) = 1/2 x^T H x the surface's gap below the pad (curvature.hpp),
// and the indentation delta set so that the pressure integrates to the grip force N.
//
// By surface type (Uto et al., table 2; closed forms for an unclipped region):
//   paraboloid (ellipsoid):  N = k pi delta^2 sqrt(R1 R2), contact ellipse a_i = sqrt(2 delta R_i)
//   parabolic cylinder:      strip |x| <= a = sqrt(2 R delta) across the axis, the pad's half-
//                            length b along it: N = (8/3) k delta a b
//   uniform (plane):         p = N / pad area over the whole pad
//   hyperbolic paraboloid:   no closed form: integrated numerically over the pad
// A region that the pad rectangle cuts (stiff or strongly pressed contact, or a contact near
// the pad's edge), a strip not aligned with the pad, and a curvature that does not match the
// model are integrated numerically too, and delta re-solved so the pressure still sums to N.
//
// The torsion radius e = (integral of p r dA) / N, r the distance from the centre of
// pressure, bounds the friction torque about the normal by mu N e (Ciocarlie, Lackner, Allen,
// "Soft finger model with adaptive contact geometry for grasping and manipulation tasks",
// World Haptics 2007). Closed forms below; all are checked against the integrator in tests.
//
// Coordinates: (u, v) in metres along the contact's tangent basis, the contact point (where
// the pad first touches) at the origin. Pure functions, no state, SI units.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

namespace quadgrasp {

/// kMesh: sampled from the mesh under the pad (quality/mesh_contact.hpp), no fitted shape.
enum class PressureModel {
  kParaboloid,
  kParabolicCylinder,
  kUniform,
  kHyperbolicParaboloid,
  kMesh
};

/// "paraboloid", "parabolic_cylinder", "uniform", "hyperbolic_paraboloid", "mesh".
std::string to_string(PressureModel model);

/// Curvatures below this (1/m, a radius of a kilometre) count as flat when a model has to be
/// chosen from the curvature alone.
inline constexpr double kFlatCurvature = 1e-3;

/// The pad's contact rectangle in the contact's (u, v) coordinates, metres.
struct PadRectangle {
  double u_min = -0.01;
  double u_max = 0.01;
  double v_min = -0.01;
  double v_max = 0.01;

  double area() const { return (u_max - u_min) * (v_max - v_min); }
  Eigen::Vector2d center() const { return {0.5 * (u_min + u_max), 0.5 * (v_min + v_max)}; }
  bool contains(const Eigen::Vector2d& x) const {
    return x(0) >= u_min && x(0) <= u_max && x(1) >= v_min && x(1) <= v_max;
  }
};

/// The directions in the (u, v) plane along which a contact region's farthest points are
/// kept (RegionSupport): +u, +v, -u, -v. Four, not more: the weight check's 6-D hulls grow
/// with the cube of their points.
inline constexpr int kRegionSupportDirections = 4;

/// A contact region's farthest point along each direction (m, (u, v)): points of the region,
/// so their convex hull lies inside the region's. Where the centre of pressure can move when
/// a moment tilts the pad (the weight check, rating.hpp).
using RegionSupport = std::array<Eigen::Vector2d, kRegionSupportDirections>;

/// Collects RegionSupport from sampled points of a region: per direction, the point added
/// that reaches farthest along it (of equals, the nearest the direction's line through
/// `origin`, then the first), with the caller's index of that point. With the centre of
/// pressure as the origin, a rectangle's support is its sides' midpoints.
struct RegionSupportAccumulator {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  RegionSupport points{};
  std::array<int, kRegionSupportDirections> index{};
  std::array<double, kRegionSupportDirections> reach{};
  std::array<double, kRegionSupportDirections> off_axis{};
  bool empty = true;
  void add(const Eigen::Vector2d& x, int id);
};

/// The pressure distribution of one contact.
struct ContactPressure {
  PressureModel model = PressureModel::kUniform;
  bool closed_form = true;     ///< false: delta and the moments come from numerical integration
  bool clipped = false;        ///< the pad outline cuts the model's contact region
  double stiffness = 0.0;      ///< k = K/h, Pa/m
  double force = 0.0;          ///< N, the normal force the pressure integrates to
  double delta = 0.0;          ///< m, indentation of the pad at the contact point
  double peak_pressure = 0.0;  ///< Pa
  /// 1/m: kappa_1 >= kappa_2 of the local shape the model used (0 along a cylinder's axis,
  /// both 0 on a plane).
  Eigen::Vector2d curvatures = Eigen::Vector2d::Zero();
  /// m, the model's region before clipping: paraboloid, the ellipse semi-axes along the
  /// kappa_1 and kappa_2 directions; parabolic cylinder, the strip's half-width across the
  /// axis and the pad's half-length along it; uniform, the pad's half-sides (u, v);
  /// hyperbolic paraboloid, the pad's half-sides (u, v).
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Zero();
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< m, centre of pressure in (u, v)
  double area = 0.0;                                 ///< m^2, where p > 0
  double torsion_radius = 0.0;  ///< e, m: mean distance from `center`, weighted by p
  /// m, (u, v): the region's farthest points (RegionSupport). Closed forms and numerical
  /// integration: sampled on a grid over the region; the mesh model: its touched cells.
  RegionSupport support{};
};

/// Solves the Winkler contact: the model's closed form when it applies (region inside the pad,
/// strip aligned with a pad side, curvature of the model's kind), numerical integration
/// otherwise. hessian: the gap's second derivative in (u, v), 1/m (the model decides which
/// parts it uses: uniform ignores it, parabolic cylinder keeps kappa_1 and drops kappa_2).
/// stiffness k = K/h (Pa/m) > 0, force N > 0. Throws std::invalid_argument on bad input.
ContactPressure winkler_pressure(PressureModel model, const Eigen::Matrix2d& hessian,
                                 const PadRectangle& pad, double stiffness, double force);

/// An upper bound (m) on winkler_pressure's indentation delta, without solving for it: with
/// z the gap the model presses, the pressed volume int_pad max(0, delta - z) dA is at least
/// int_pad (delta - z) dA = A delta - int_pad z dA, so the delta that presses force /
/// stiffness is at most (force / stiffness + int_pad z dA) / A (A: the pad's area). Exact for
/// the uniform model. The same input checks as winkler_pressure.
double indentation_upper_bound(PressureModel model, const Eigen::Matrix2d& hessian,
                               const PadRectangle& pad, double stiffness, double force);

/// The support of the region {x in pad : 1/2 x^T gap x <= delta} (ties broken about
/// `center`, the centre of pressure): its points on a
/// (kRegionSupportGrid + 1)^2 grid (edges included) over the region's bounding box, so each is
/// within one grid step of the region's true extreme and never outside the region.
inline constexpr int kRegionSupportGrid = 32;
RegionSupport region_support(const Eigen::Matrix2d& gap, double delta, const PadRectangle& pad,
                             const Eigen::Vector2d& center);

/// The model the paper's table assigns by curvature when the surface type does not say:
/// both curvatures positive, paraboloid; one flat, parabolic cylinder; opposite signs,
/// hyperbolic paraboloid; both flat, uniform; both negative (a hollow), paraboloid.
PressureModel pressure_model_from_curvatures(const Eigen::Vector2d& curvatures);

// --- Numerical integration over the pad -------------------------------------------------

/// What is integrated over the region {delta - z > 0} clipped by the pad.
enum class RegionWeight {
  kWinkler,  ///< w = delta - z (the pressure divided by k)
  kUniform,  ///< w = 1
};

/// Moments of w over the region: integral of w (m^3 for kWinkler, m^2 for kUniform), of w u and
/// w v, of w |x - distance_center| (when asked), and the region's area (m^2).
struct RegionMoments {
  double weight = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  double distance = 0.0;
  double area = 0.0;
};

/// Integrates over the pad: inner integrals across v in closed form (polynomials, and
/// polynomial times sqrt((v - c_v)^2 + d^2) by their antiderivatives), outer integral along u
/// by tanh-sinh quadrature (Boost.Math) between the breakpoints where the integrand is not
/// smooth (the region's tangents, its crossings of the pad's edges, u = c_u). Relative
/// accuracy about 1e-10.
RegionMoments integrate_region(const Eigen::Matrix2d& hessian, double delta,
                               const PadRectangle& pad, RegionWeight weight,
                               const std::optional<Eigen::Vector2d>& distance_center);

/// The indentation delta with integral over the pad of max(0, delta - z) dA = volume (m^3),
/// by TOMS 748 bracketing (Boost.Math) to about 1e-13 relative. volume > 0.
double solve_indentation(const Eigen::Matrix2d& hessian, const PadRectangle& pad, double volume);

/// Winkler pressure by numerical integration alone, whatever the model (used for clipped and
/// saddle contacts, and as the reference in tests). `model` is copied into the result.
ContactPressure winkler_pressure_numeric(PressureModel model, const Eigen::Matrix2d& hessian,
                                         const PadRectangle& pad, double stiffness, double force);

// --- Closed-form torsion radii (mean distance from the centre, weighted by pressure) --------

/// Uniform pressure on a disc of radius a: 2a/3.
double torsion_radius_uniform_disc(double a);
/// Paraboloid p ~ 1 - r^2/a^2 on a disc of radius a: 8a/15.
double torsion_radius_paraboloid_disc(double a);
/// Paraboloid on an ellipse with semi-axes a, b (any order): 16 a E(m) / (15 pi), a the larger,
/// m = 1 - b^2/a^2, E the complete elliptic integral of the second kind (std::comp_ellint_2,
/// which takes the modulus k = sqrt(m)).
double torsion_radius_paraboloid_ellipse(double a, double b);
/// Uniform pressure on a rectangle with half-sides a, b, d = sqrt(a^2 + b^2):
/// (1/3) [d + (a^2 / 2b) ln((b + d)/a) + (b^2 / 2a) ln((a + d)/b)].
double torsion_radius_uniform_rectangle(double a, double b);
/// Parabolic cylinder p ~ 1 - x^2/a^2 over |x| <= a, |y| <= b, d = sqrt(a^2 + b^2):
/// (11/40) d - 3 b^2 d / (80 a^2) + (a^2 / 10 b) ln((b + d)/a)
///   + (b^2 / 4a + 3 b^4 / (80 a^3)) ln((a + d)/b).
double torsion_radius_parabolic_cylinder(double a, double b);

}  // namespace quadgrasp
