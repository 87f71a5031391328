// Winkler contact pressure: model choice, closed forms, and the switch to numerical
// integration when a closed form does not apply (see pressure.hpp).
#include "quadgrasp/quality/pressure.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "quadgrasp/quality/curvature.hpp"

namespace quadgrasp {
namespace {

// A principal direction this close to a pad side (|cos| >= 1 - x) counts as aligned with it.
constexpr double kAlignedCosine = 1e-9;
// kappa_2 / kappa_1 below this counts as a straight cylinder.
constexpr double kStraightRatio = 1e-9;
// Relative slack on "inside the region" (its gap at most delta) for the region's support.
constexpr double kRegionSlack = 1e-9;

// Half-extent of the ellipse with semi-axes a1, a2 along unit directions d1, d2 (in (u, v))
// projected onto coordinate axis `axis`.
double ellipse_extent(double a1, const Eigen::Vector2d& d1, double a2, const Eigen::Vector2d& d2,
                      int axis) {
  return std::hypot(a1 * d1(axis), a2 * d2(axis));
}

ContactPressure base(PressureModel model, double stiffness, double force,
                     const Eigen::Vector2d& curvatures) {
  ContactPressure p;
  p.model = model;
  p.stiffness = stiffness;
  p.force = force;
  p.curvatures = curvatures;
  return p;
}

ContactPressure uniform(const PadRectangle& pad, double stiffness, double force) {
  ContactPressure p = base(PressureModel::kUniform, stiffness, force, Eigen::Vector2d::Zero());
  const double area = pad.area();
  p.peak_pressure = force / area;
  p.delta = p.peak_pressure / stiffness;
  p.center = pad.center();
  p.area = area;
  const double a = 0.5 * (pad.u_max - pad.u_min), b = 0.5 * (pad.v_max - pad.v_min);
  p.semi_axes = Eigen::Vector2d(a, b);
  p.torsion_radius = torsion_radius_uniform_rectangle(a, b);
  return p;
}

ContactPressure paraboloid(const Eigen::Matrix2d& h, const Eigen::Vector2d& kappa,
                           const Eigen::Matrix2d& dirs, const PadRectangle& pad, double stiffness,
                           double force) {
  ContactPressure p = base(PressureModel::kParaboloid, stiffness, force, kappa);
  if (kappa(1) > 0.0) {
    const double r1 = 1.0 / kappa(0), r2 = 1.0 / kappa(1);
    // N = k pi delta^2 sqrt(R1 R2).
    const double delta = std::sqrt(force / (stiffness * std::numbers::pi * std::sqrt(r1 * r2)));
    const double a1 = std::sqrt(2.0 * delta * r1), a2 = std::sqrt(2.0 * delta * r2);
    const double eu = ellipse_extent(a1, dirs.col(0), a2, dirs.col(1), 0);
    const double ev = ellipse_extent(a1, dirs.col(0), a2, dirs.col(1), 1);
    p.semi_axes = Eigen::Vector2d(a1, a2);
    if (-eu >= pad.u_min && eu <= pad.u_max && -ev >= pad.v_min && ev <= pad.v_max) {
      p.delta = delta;
      p.peak_pressure = stiffness * delta;
      p.area = std::numbers::pi * a1 * a2;
      p.torsion_radius = torsion_radius_paraboloid_ellipse(a1, a2);
      return p;
    }
  }
  ContactPressure n =
      winkler_pressure_numeric(PressureModel::kParaboloid, h, pad, stiffness, force);
  n.curvatures = kappa;
  if (kappa(1) > 0.0) {
    n.semi_axes =
        Eigen::Vector2d(std::sqrt(2.0 * n.delta / kappa(0)), std::sqrt(2.0 * n.delta / kappa(1)));
    n.clipped = true;  // the ellipse did not fit
  } else {
    // Not convex (a hollow or a fit's noise): the region is whatever the pad covers.
    n.semi_axes = Eigen::Vector2d(0.5 * (pad.u_max - pad.u_min), 0.5 * (pad.v_max - pad.v_min));
    n.clipped = n.area < pad.area() * (1.0 - 1e-9);
  }
  return n;
}

ContactPressure parabolic_cylinder(const Eigen::Vector2d& kappa_in, const Eigen::Matrix2d& dirs,
                                   const PadRectangle& pad, double stiffness, double force) {
  // The model: curvature kappa_1 across the axis, straight along it.
  const double kappa = kappa_in(0);
  const Eigen::Vector2d d1 = dirs.col(0);
  const Eigen::Matrix2d h = kappa * d1 * d1.transpose();
  if (!(kappa > 0.0)) {
    // A hollow cylinder (or a flat fit): no strip; the pad's whole area may press.
    ContactPressure n =
        winkler_pressure_numeric(PressureModel::kParabolicCylinder, h, pad, stiffness, force);
    n.curvatures = Eigen::Vector2d(kappa, 0.0);
    n.semi_axes = Eigen::Vector2d(0.5 * (pad.u_max - pad.u_min), 0.5 * (pad.v_max - pad.v_min));
    n.clipped = n.area < pad.area() * (1.0 - 1e-9);
    return n;
  }
  ContactPressure p =
      base(PressureModel::kParabolicCylinder, stiffness, force, Eigen::Vector2d(kappa, 0.0));
  const double r = 1.0 / kappa;
  // Extent of the pad across the axis (along d1) and along it, seen from the contact point.
  const Eigen::Vector2d d2(-d1(1), d1(0));
  double across_lo = 1e300, across_hi = -1e300, along_lo = 1e300, along_hi = -1e300;
  for (double u : {pad.u_min, pad.u_max})
    for (double v : {pad.v_min, pad.v_max}) {
      const Eigen::Vector2d x(u, v);
      across_lo = std::min(across_lo, x.dot(d1));
      across_hi = std::max(across_hi, x.dot(d1));
      along_lo = std::min(along_lo, x.dot(d2));
      along_hi = std::max(along_hi, x.dot(d2));
    }
  const double b = 0.5 * (along_hi - along_lo);
  const bool aligned =
      std::abs(d1(0)) >= 1.0 - kAlignedCosine || std::abs(d1(1)) >= 1.0 - kAlignedCosine;
  if (aligned) {
    // N = (8/3) k delta a b with a = sqrt(2 R delta): delta^(3/2) = 3N / (8 k b sqrt(2R)).
    const double delta =
        std::cbrt(std::pow(3.0 * force / (8.0 * stiffness * b * std::sqrt(2.0 * r)), 2.0));
    const double a = std::sqrt(2.0 * r * delta);
    p.semi_axes = Eigen::Vector2d(a, b);
    if (-a >= across_lo && a <= across_hi) {
      p.delta = delta;
      p.peak_pressure = stiffness * delta;
      p.area = 4.0 * a * b;
      p.center = d2 * (0.5 * (along_lo + along_hi));
      p.torsion_radius = torsion_radius_parabolic_cylinder(a, b);
      return p;
    }
  }
  ContactPressure n =
      winkler_pressure_numeric(PressureModel::kParabolicCylinder, h, pad, stiffness, force);
  n.curvatures = p.curvatures;
  const double a = std::sqrt(2.0 * r * n.delta);
  n.semi_axes = Eigen::Vector2d(a, b);
  n.clipped = -a < across_lo || a > across_hi;
  return n;
}

void check_inputs(const Eigen::Matrix2d& hessian, const PadRectangle& pad, double stiffness,
                  double force) {
  if (!(stiffness > 0.0) || !std::isfinite(stiffness) || !(force > 0.0) || !std::isfinite(force))
    throw std::invalid_argument("pad stiffness and grip force must be positive and finite");
  if (!(pad.u_max > pad.u_min) || !(pad.v_max > pad.v_min))
    throw std::invalid_argument("pad rectangle is empty");
  if (!hessian.allFinite()) throw std::invalid_argument("surface curvature is not finite");
}

ContactPressure winkler_pressure_only(PressureModel model, const Eigen::Matrix2d& hessian,
                                      const PadRectangle& pad, double stiffness, double force) {
  check_inputs(hessian, pad, stiffness, force);
  Eigen::Vector2d kappa;
  Eigen::Matrix2d dirs;
  principal_decomposition(hessian, kappa, dirs);
  switch (model) {
    case PressureModel::kUniform:
      return uniform(pad, stiffness, force);
    case PressureModel::kParaboloid:
      return paraboloid(hessian, kappa, dirs, pad, stiffness, force);
    case PressureModel::kParabolicCylinder:
      if (std::abs(kappa(1)) > kStraightRatio * std::abs(kappa(0))) {
        // The gap is curved along the axis too: integrate the shape as it is.
        ContactPressure n = winkler_pressure_numeric(model, hessian, pad, stiffness, force);
        n.curvatures = kappa;
        n.semi_axes = kappa(0) > 0.0 ? Eigen::Vector2d(std::sqrt(2.0 * n.delta / kappa(0)), 0.0)
                                     : Eigen::Vector2d::Zero();
        return n;
      }
      return parabolic_cylinder(kappa, dirs, pad, stiffness, force);
    case PressureModel::kHyperbolicParaboloid: {
      ContactPressure n = winkler_pressure_numeric(model, hessian, pad, stiffness, force);
      n.curvatures = kappa;
      n.semi_axes = Eigen::Vector2d(0.5 * (pad.u_max - pad.u_min), 0.5 * (pad.v_max - pad.v_min));
      n.clipped = true;  // a saddle's region is unbounded: the pad always bounds it
      return n;
    }
    case PressureModel::kMesh:
      throw std::invalid_argument("the mesh pressure model needs the mesh (mesh_contact.hpp)");
  }
  return uniform(pad, stiffness, force);
}

// The quadratic form of the gap the model presses (z = 1/2 x^T form x): none for the uniform
// model, kappa_1 across the axis only for a straight parabolic cylinder, else the surface's.
Eigen::Matrix2d model_gap_form(PressureModel model, const Eigen::Matrix2d& hessian) {
  if (model == PressureModel::kUniform) return Eigen::Matrix2d::Zero();
  if (model == PressureModel::kParabolicCylinder) {
    Eigen::Vector2d kappa;
    Eigen::Matrix2d dirs;
    principal_decomposition(hessian, kappa, dirs);
    if (!(std::abs(kappa(1)) > kStraightRatio * std::abs(kappa(0))))
      return kappa(0) * dirs.col(0) * dirs.col(0).transpose();
  }
  return hessian;
}

}  // namespace

std::string to_string(PressureModel model) {
  switch (model) {
    case PressureModel::kParaboloid:
      return "paraboloid";
    case PressureModel::kParabolicCylinder:
      return "parabolic_cylinder";
    case PressureModel::kUniform:
      return "uniform";
    case PressureModel::kHyperbolicParaboloid:
      return "hyperbolic_paraboloid";
    case PressureModel::kMesh:
      return "mesh";
  }
  return "uniform";
}

PressureModel pressure_model_from_curvatures(const Eigen::Vector2d& k) {
  const bool flat1 = std::abs(k(0)) <= kFlatCurvature, flat2 = std::abs(k(1)) <= kFlatCurvature;
  if (flat1 && flat2) return PressureModel::kUniform;
  if (flat1 || flat2) return PressureModel::kParabolicCylinder;
  if (k(0) > 0.0 && k(1) < 0.0) return PressureModel::kHyperbolicParaboloid;
  return PressureModel::kParaboloid;
}

void RegionSupportAccumulator::add(const Eigen::Vector2d& x, int id) {
  // +u, +v, -u, -v. Of the points that reach equally far (a side of a grid), the one nearest
  // the direction's line through the origin. The reach along a unit axis direction d is
  // d . x, and the distance off its line |d x (x - origin)|: written out per direction (the
  // same values for finite points; only their zeros' signs may differ from the products',
  // which no comparison below sees).
  const Eigen::Vector2d y = x - origin;
  const std::array<double, kRegionSupportDirections> r{x(0), x(1), -x(0), -x(1)};
  const double off_u = std::abs(y(1)), off_v = std::abs(y(0));
  const std::array<double, kRegionSupportDirections> off{off_u, off_v, off_u, off_v};
  for (size_t i = 0; i < r.size(); ++i) {
    if (empty || r[i] > reach[i] || (r[i] == reach[i] && off[i] < off_axis[i])) {
      reach[i] = r[i];
      off_axis[i] = off[i];
      points[i] = x;
      index[i] = static_cast<int>(id);
    }
  }
  empty = false;
}

RegionSupport region_support(const Eigen::Matrix2d& gap, double delta, const PadRectangle& pad,
                             const Eigen::Vector2d& center) {
  // The bounding box of the region: the pad, cut to the ellipse's where the gap is convex
  // (extent sqrt(2 delta (gap^-1)_ii) along each axis).
  PadRectangle box = pad;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(gap);
  if (eig.eigenvalues().minCoeff() > 0.0) {
    const Eigen::Matrix2d inverse = gap.inverse();
    const double eu = std::sqrt(2.0 * delta * inverse(0, 0));
    const double ev = std::sqrt(2.0 * delta * inverse(1, 1));
    box = PadRectangle{std::max(pad.u_min, -eu), std::min(pad.u_max, eu), std::max(pad.v_min, -ev),
                       std::min(pad.v_max, ev)};
  }
  RegionSupportAccumulator acc;
  acc.origin = center;
  const double limit = delta * (1.0 + kRegionSlack);
  for (int i = 0; i <= kRegionSupportGrid; ++i)
    for (int j = 0; j <= kRegionSupportGrid; ++j) {
      const double s = static_cast<double>(i) / kRegionSupportGrid;
      const double t = static_cast<double>(j) / kRegionSupportGrid;
      const Eigen::Vector2d x(box.u_min + s * (box.u_max - box.u_min),
                              box.v_min + t * (box.v_max - box.v_min));
      if (0.5 * x.dot(gap * x) <= limit) acc.add(x, i * (kRegionSupportGrid + 1) + j);
    }
  return acc.points;
}

double indentation_upper_bound(PressureModel model, const Eigen::Matrix2d& hessian,
                               const PadRectangle& pad, double stiffness, double force) {
  check_inputs(hessian, pad, stiffness, force);
  const Eigen::Matrix2d z = model_gap_form(model, hessian);
  // int over [u0, u1] x [v0, v1] of 1/2 (z00 u^2 + 2 z01 u v + z11 v^2).
  const double u0 = pad.u_min, u1 = pad.u_max, v0 = pad.v_min, v1 = pad.v_max;
  const double gap_integral = 0.5 * (z(0, 0) * (u1 * u1 * u1 - u0 * u0 * u0) / 3.0 * (v1 - v0) +
                                     z(0, 1) * (u1 * u1 - u0 * u0) * (v1 * v1 - v0 * v0) / 2.0 +
                                     z(1, 1) * (u1 - u0) * (v1 * v1 * v1 - v0 * v0 * v0) / 3.0);
  return (force / stiffness + gap_integral) / pad.area();
}

ContactPressure winkler_pressure(PressureModel model, const Eigen::Matrix2d& hessian,
                                 const PadRectangle& pad, double stiffness, double force) {
  ContactPressure p = winkler_pressure_only(model, hessian, pad, stiffness, force);
  p.support = region_support(model_gap_form(model, hessian), p.delta, pad, p.center);
  return p;
}

double torsion_radius_uniform_disc(double a) { return 2.0 * a / 3.0; }

double torsion_radius_paraboloid_disc(double a) { return 8.0 * a / 15.0; }

double torsion_radius_paraboloid_ellipse(double a, double b) {
  if (a < b) std::swap(a, b);
  if (a == 0.0) return 0.0;
  const double modulus = std::sqrt(std::max(0.0, 1.0 - (b * b) / (a * a)));
  return 16.0 * a * std::comp_ellint_2(modulus) / (15.0 * std::numbers::pi);
}

double torsion_radius_uniform_rectangle(double a, double b) {
  const double d = std::hypot(a, b);
  return (d + a * a / (2.0 * b) * std::log((b + d) / a) +
          b * b / (2.0 * a) * std::log((a + d) / b)) /
         3.0;
}

double torsion_radius_parabolic_cylinder(double a, double b) {
  const double d = std::hypot(a, b);
  return 11.0 / 40.0 * d - 3.0 * b * b * d / (80.0 * a * a) +
         a * a / (10.0 * b) * std::log((b + d) / a) +
         (b * b / (4.0 * a) + 3.0 * b * b * b * b / (80.0 * a * a * a)) * std::log((a + d) / b);
}

}  // namespace quadgrasp
