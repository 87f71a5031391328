// Winkler contact pressure: closed forms against numerical integration, force balance,
// clipping.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "quadgrasp/quality/pressure.hpp"

using namespace quadgrasp;

namespace {

constexpr double kRel = 1e-6;  // closed form vs numerical integration, relative

Eigen::Matrix2d rotated(double k1, double k2, double angle) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(angle).toRotationMatrix();
  return r * Eigen::Vector2d(k1, k2).asDiagonal() * r.transpose();
}

PadRectangle square(double half) { return {-half, half, -half, half}; }

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST(TorsionRadius, UniformDiscMatchesIntegration) {
  const double kappa = 40.0, delta = 1e-4;  // disc radius sqrt(2 delta / kappa)
  const double a = std::sqrt(2.0 * delta / kappa);
  const RegionMoments m = integrate_region(rotated(kappa, kappa, 0.3), delta, square(0.05),
                                           RegionWeight::kUniform, Eigen::Vector2d::Zero());
  EXPECT_LT(rel(m.area, std::numbers::pi * a * a), kRel);
  EXPECT_LT(rel(m.distance / m.weight, torsion_radius_uniform_disc(a)), kRel);
}

TEST(TorsionRadius, ParaboloidDiscMatchesIntegration) {
  const double kappa = 25.0, delta = 3e-4;
  const double a = std::sqrt(2.0 * delta / kappa);
  const RegionMoments m = integrate_region(rotated(kappa, kappa, 0.0), delta, square(0.05),
                                           RegionWeight::kWinkler, Eigen::Vector2d::Zero());
  // Volume of the paraboloid cap: pi a^2 delta / 2.
  EXPECT_LT(rel(m.weight, 0.5 * std::numbers::pi * a * a * delta), kRel);
  EXPECT_LT(rel(m.distance / m.weight, torsion_radius_paraboloid_disc(a)), kRel);
  EXPECT_NEAR(torsion_radius_paraboloid_disc(a), torsion_radius_paraboloid_ellipse(a, a), 1e-15);
}

TEST(TorsionRadius, ParaboloidEllipseMatchesIntegrationAtManyAspects) {
  const double delta = 2e-4;
  for (double ratio : {1.0, 1.5, 3.0, 8.0, 30.0}) {
    for (double angle : {0.0, 0.4, std::numbers::pi / 2}) {
      const double k1 = 50.0 * ratio, k2 = 50.0;
      const double a1 = std::sqrt(2.0 * delta / k1), a2 = std::sqrt(2.0 * delta / k2);
      const RegionMoments m = integrate_region(rotated(k1, k2, angle), delta, square(0.1),
                                               RegionWeight::kWinkler, Eigen::Vector2d::Zero());
      EXPECT_LT(rel(m.area, std::numbers::pi * a1 * a2), kRel) << ratio << " " << angle;
      EXPECT_LT(rel(m.distance / m.weight, torsion_radius_paraboloid_ellipse(a1, a2)), kRel)
          << ratio << " " << angle;
      EXPECT_LT(m.first.norm() / m.weight, 1e-9 * a2);  // centred
    }
  }
  // An elongated ellipse's torsion radius is not that of the circle of radius sqrt(ab): the
  // ellipse's is more than 1.08 times the shortcut's at 3:1.
  EXPECT_GT(torsion_radius_paraboloid_ellipse(3.0, 1.0),
            1.08 * torsion_radius_paraboloid_disc(std::sqrt(3.0)));
}

TEST(TorsionRadius, UniformRectangleMatchesIntegration) {
  for (const auto& [a, b] : {std::pair{0.01, 0.01}, {0.01, 0.003}, {0.002, 0.02}}) {
    // Flat surface: the whole (off-centre) pad presses uniformly.
    const PadRectangle pad{0.004 - a, 0.004 + a, -0.002 - b, -0.002 + b};
    const RegionMoments m =
        integrate_region(Eigen::Matrix2d::Zero(), 1e-4, pad, RegionWeight::kUniform, pad.center());
    EXPECT_LT(rel(m.area, 4 * a * b), kRel);
    EXPECT_LT(rel(m.distance / m.weight, torsion_radius_uniform_rectangle(a, b)), kRel) << a << b;
  }
  // Square of half-side 1: mean distance from the centre (sqrt 2 + asinh 1) / 3.
  EXPECT_NEAR(torsion_radius_uniform_rectangle(1, 1), (std::sqrt(2.0) + std::asinh(1.0)) / 3,
              1e-14);
}

TEST(TorsionRadius, ParabolicCylinderMatchesIntegration) {
  const double delta = 1e-4;
  for (const auto& [kappa, b] :
       {std::pair{30.0, 0.01}, {200.0, 0.01}, {5.0, 0.002}, {60.0, 0.03}}) {
    const double a = std::sqrt(2.0 * delta / kappa);
    const PadRectangle pad{-0.2, 0.2, -b, b};  // the strip |u| <= a, pad half-length b along v
    const RegionMoments m = integrate_region(rotated(kappa, 0.0, 0.0), delta, pad,
                                             RegionWeight::kWinkler, Eigen::Vector2d::Zero());
    EXPECT_LT(rel(m.weight, 8.0 / 3.0 * delta * a * b), kRel);
    EXPECT_LT(rel(m.distance / m.weight, torsion_radius_parabolic_cylinder(a, b)), kRel)
        << kappa << " " << b;
  }
}

TEST(WinklerPressure, ClosedFormsMatchTheNumericalSolution) {
  const double k = 1e6 / 0.003, force = 20.0;
  struct Case {
    PressureModel model;
    Eigen::Matrix2d h;
    PadRectangle pad;
  };
  const Case cases[] = {
      {PressureModel::kParaboloid, rotated(1 / 0.03, 1 / 0.03, 0.0), square(0.01)},
      {PressureModel::kParaboloid, rotated(1 / 0.02, 1 / 0.08, 0.7), square(0.015)},
      {PressureModel::kParabolicCylinder,
       rotated(1 / 0.033, 0.0, 0.0),
       {-0.01, 0.01, -0.004, 0.012}},
      {PressureModel::kParabolicCylinder, rotated(1 / 0.05, 0.0, std::numbers::pi / 2),
       square(0.01)},
      {PressureModel::kUniform, Eigen::Matrix2d::Zero(), {-0.003, 0.017, -0.01, 0.01}},
  };
  for (const Case& c : cases) {
    const ContactPressure closed = winkler_pressure(c.model, c.h, c.pad, k, force);
    const ContactPressure numeric = winkler_pressure_numeric(c.model, c.h, c.pad, k, force);
    SCOPED_TRACE(to_string(c.model));
    ASSERT_TRUE(closed.closed_form);
    EXPECT_FALSE(closed.clipped);
    EXPECT_LT(rel(closed.delta, numeric.delta), kRel);
    EXPECT_LT(rel(closed.area, numeric.area), kRel);
    EXPECT_LT(rel(closed.torsion_radius, numeric.torsion_radius), kRel);
    EXPECT_LT((closed.center - numeric.center).norm(), 1e-9);
    EXPECT_LT(rel(closed.peak_pressure, numeric.peak_pressure), kRel);
  }
}

TEST(WinklerPressure, ParaboloidOnASphereHasTheHertzLikeClosedForm) {
  // R = 30 mm, 20 N on a 3 mm rubber of 1 MPa: delta = sqrt(N / (k pi R)), a = sqrt(2 R delta).
  const double k = 1e6 / 0.003, force = 20.0, r = 0.03;
  const ContactPressure p = winkler_pressure(PressureModel::kParaboloid, rotated(1 / r, 1 / r, 0),
                                             square(0.01), k, force);
  const double delta = std::sqrt(force / (k * std::numbers::pi * r));
  EXPECT_NEAR(p.delta, delta, 1e-15);
  EXPECT_NEAR(p.semi_axes(0), std::sqrt(2 * r * delta), 1e-15);
  EXPECT_NEAR(p.torsion_radius, 8.0 / 15.0 * std::sqrt(2 * r * delta), 1e-15);
  EXPECT_NEAR(p.peak_pressure, k * delta, 1e-6);
}

TEST(WinklerPressure, ClippedRegionIsResolvedSoThePressureStillSumsToTheForce) {
  const double k = 1e6 / 0.003, force = 60.0;
  const Eigen::Matrix2d h = rotated(1 / 0.2, 1 / 0.1, 0.2);  // flat-ish: a large contact
  const PadRectangle pad = square(0.008);
  const ContactPressure p = winkler_pressure(PressureModel::kParaboloid, h, pad, k, force);
  EXPECT_FALSE(p.closed_form);
  EXPECT_TRUE(p.clipped);
  // The natural ellipse would be larger than the pad...
  EXPECT_GT(p.semi_axes.maxCoeff(), 0.008);
  // ...and the clipped pressure still integrates to N.
  const RegionMoments m = integrate_region(h, p.delta, pad, RegionWeight::kWinkler, std::nullopt);
  EXPECT_LT(rel(k * m.weight, force), 1e-9);
  // Clipping the region needs a deeper indentation than the unclipped closed form.
  const double r1 = 0.1, r2 = 0.2;
  EXPECT_GT(p.delta, std::sqrt(force / (k * std::numbers::pi * std::sqrt(r1 * r2))));
  EXPECT_LE(p.area, pad.area() * (1 + 1e-12));
}

TEST(WinklerPressure, OffCentrePadMovesTheCentreOfPressure) {
  // The contact point near the pad's edge: the ellipse is cut on one side.
  const double k = 1e6 / 0.003, force = 20.0;
  const PadRectangle pad{-0.002, 0.018, -0.01, 0.01};
  const ContactPressure p =
      winkler_pressure(PressureModel::kParaboloid, rotated(1 / 0.03, 1 / 0.03, 0), pad, k, force);
  EXPECT_TRUE(p.clipped);
  EXPECT_GT(p.center(0), 0.0);
  EXPECT_NEAR(p.center(1), 0.0, 1e-12);
}

TEST(WinklerPressure, SaddleIsIntegratedOverThePad) {
  const double k = 1e6 / 0.003, force = 20.0;
  const Eigen::Matrix2d h = rotated(1 / 0.03, -1 / 0.08, 0.0);
  const PadRectangle pad = square(0.01);
  const ContactPressure p =
      winkler_pressure(PressureModel::kHyperbolicParaboloid, h, pad, k, force);
  EXPECT_FALSE(p.closed_form);
  EXPECT_TRUE(p.clipped);
  EXPECT_LT(p.center.norm(), 1e-10);  // symmetric
  const RegionMoments m = integrate_region(h, p.delta, pad, RegionWeight::kWinkler, p.center);
  EXPECT_LT(rel(k * m.weight, force), 1e-9);
  EXPECT_LT(rel(p.torsion_radius, m.distance / m.weight), 1e-9);
  // The saddle presses along its straight-ish direction (v) more than a sphere would.
  const ContactPressure sphere =
      winkler_pressure(PressureModel::kParaboloid, rotated(1 / 0.03, 1 / 0.03, 0), pad, k, force);
  EXPECT_GT(p.torsion_radius, sphere.torsion_radius);
}

TEST(WinklerPressure, RotatedStripIsIntegratedNumerically) {
  const double k = 1e6 / 0.003, force = 20.0;
  const ContactPressure p = winkler_pressure(PressureModel::kParabolicCylinder,
                                             rotated(1 / 0.03, 0.0, 0.5), square(0.01), k, force);
  EXPECT_FALSE(p.closed_form);
  EXPECT_FALSE(p.clipped);
  EXPECT_NEAR(p.curvatures(1), 0.0, 0.0);
  const RegionMoments m = integrate_region(rotated(1 / 0.03, 0.0, 0.5), p.delta, square(0.01),
                                           RegionWeight::kWinkler, std::nullopt);
  EXPECT_LT(rel(k * m.weight, force), 1e-9);
}

// The bound (V + int z) / A is at least the solved indentation, and equals it where the whole
// pad presses (there max(0, delta - z) = delta - z everywhere).
TEST(IndentationUpperBound, BoundsTheIndentationAndIsExactWhereTheWholePadPresses) {
  const double k = 1e6 / 0.003;
  struct Case {
    PressureModel model;
    Eigen::Matrix2d h;
    PadRectangle pad;
    double force;
  };
  const std::vector<Case> partial = {
      {PressureModel::kParaboloid, rotated(1 / 0.03, 1 / 0.03, 0), square(0.01), 20.0},
      {PressureModel::kParaboloid, rotated(1 / 0.2, 1 / 0.1, 0.2), square(0.008), 5.0},
      {PressureModel::kParaboloid,
       rotated(1 / 0.03, 1 / 0.05, 0.4),
       {-0.002, 0.018, -0.01, 0.01},
       20.0},
      {PressureModel::kHyperbolicParaboloid, rotated(1 / 0.03, -1 / 0.08, 0.3), square(0.01), 20.0},
      {PressureModel::kParabolicCylinder, rotated(1 / 0.03, 0.0, 0.5), square(0.01), 20.0},
      {PressureModel::kParabolicCylinder,
       rotated(1 / 0.02, 0.0, 0.0),
       {-0.004, 0.016, -0.01, 0.01},
       20.0}};
  for (const Case& c : partial) {
    const ContactPressure p = winkler_pressure(c.model, c.h, c.pad, k, c.force);
    const double bound = indentation_upper_bound(c.model, c.h, c.pad, k, c.force);
    EXPECT_GE(bound, p.delta * (1 - 1e-12)) << to_string(c.model);
    EXPECT_LT(p.area, c.pad.area() * (1 - 1e-3)) << "a case where part of the pad presses";
  }
  // A nearly flat sphere (R = 5 m) under 20 x 20 mm pressed by 200 N: all of the pad touches.
  const Eigen::Matrix2d flat = rotated(1 / 5.0, 1 / 5.0, 0);
  const ContactPressure whole =
      winkler_pressure(PressureModel::kParaboloid, flat, square(0.01), k, 200.0);
  ASSERT_NEAR(whole.area, square(0.01).area(), 1e-12);
  EXPECT_NEAR(indentation_upper_bound(PressureModel::kParaboloid, flat, square(0.01), k, 200.0),
              whole.delta, 1e-9 * whole.delta);
  // The same with a turned, unequal curvature (the form's cross term) on an off-centre pad.
  const Eigen::Matrix2d turned = rotated(1 / 4.0, 1 / 9.0, 0.6);
  const PadRectangle off{-0.004, 0.016, -0.012, 0.006};
  const ContactPressure pressed =
      winkler_pressure(PressureModel::kParaboloid, turned, off, k, 300.0);
  ASSERT_NEAR(pressed.area, off.area(), 1e-12);
  EXPECT_NEAR(indentation_upper_bound(PressureModel::kParaboloid, turned, off, k, 300.0),
              pressed.delta, 1e-9 * pressed.delta);
  // Uniform: the bound is the indentation, force / (k A).
  EXPECT_DOUBLE_EQ(indentation_upper_bound(PressureModel::kUniform, flat, square(0.01), k, 20.0),
                   winkler_pressure(PressureModel::kUniform, flat, square(0.01), k, 20.0).delta);
  EXPECT_THROW(indentation_upper_bound(PressureModel::kParaboloid, flat, square(0.01), k, 0.0),
               std::invalid_argument);
}

TEST(WinklerPressure, ModelFromCurvatures) {
  EXPECT_EQ(pressure_model_from_curvatures({30, 20}), PressureModel::kParaboloid);
  EXPECT_EQ(pressure_model_from_curvatures({30, 0}), PressureModel::kParabolicCylinder);
  EXPECT_EQ(pressure_model_from_curvatures({30, -5}), PressureModel::kHyperbolicParaboloid);
  EXPECT_EQ(pressure_model_from_curvatures({0, 0}), PressureModel::kUniform);
  EXPECT_EQ(to_string(PressureModel::kHyperbolicParaboloid), "hyperbolic_paraboloid");
}

TEST(WinklerPressure, RejectsBadInput) {
  EXPECT_THROW(
      winkler_pressure(PressureModel::kUniform, Eigen::Matrix2d::Zero(), square(0.01), 0, 1),
      std::invalid_argument);
  EXPECT_THROW(
      winkler_pressure(PressureModel::kUniform, Eigen::Matrix2d::Zero(), {0, 0, 0, 1}, 1, 1),
      std::invalid_argument);
}

// The region's support: points of the region, each within one grid step of the region's
// farthest point along its direction.
TEST(RegionSupport, SphereContactReachesItsDiscAlongEveryDirection) {
  const double k = 1e6 / 0.003, force = 20.0, r = 0.03;
  const ContactPressure p = winkler_pressure(PressureModel::kParaboloid, rotated(1 / r, 1 / r, 0),
                                             square(0.01), k, force);
  const double a = std::sqrt(2 * r * p.delta);  // the contact disc's radius, about 1.9 mm
  const double step = std::sqrt(2.0) * 2 * a / kRegionSupportGrid;  // a grid cell's diagonal
  for (int d = 0; d < kRegionSupportDirections; ++d) {
    const double angle = 2 * std::numbers::pi * d / kRegionSupportDirections;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d x = p.support[static_cast<size_t>(d)];
    EXPECT_LE(x.norm(), a * (1 + 1e-9)) << d;  // inside the disc
    EXPECT_GE(x.dot(dir), a - step) << d;      // and reaching its edge
  }
}

TEST(RegionSupport, FlatPadReachesThePadsSidesAndAStripItsWidth) {
  const double k = 1e6 / 0.003, force = 20.0;
  const PadRectangle pad{-0.01, 0.012, -0.008, 0.009};
  const ContactPressure flat =
      winkler_pressure(PressureModel::kUniform, Eigen::Matrix2d::Zero(), pad, k, force);
  // +u reaches the side u = u_max at the grid point nearest the centre of pressure's v (the
  // pad's centre; within half a grid step), +v the side v = v_max nearest its u.
  const double step_v = (pad.v_max - pad.v_min) / kRegionSupportGrid;
  const double step_u = (pad.u_max - pad.u_min) / kRegionSupportGrid;
  EXPECT_NEAR(flat.support[0](0), pad.u_max, 1e-15);
  EXPECT_LE(std::abs(flat.support[0](1) - pad.center()(1)), 0.5 * step_v);
  EXPECT_NEAR(flat.support[1](1), pad.v_max, 1e-15);
  EXPECT_LE(std::abs(flat.support[1](0) - pad.center()(0)), 0.5 * step_u);
  EXPECT_NEAR(flat.support[2](0), pad.u_min, 1e-15);
  EXPECT_NEAR(flat.support[3](1), pad.v_min, 1e-15);
  // A cylinder of R = 30 mm across u: the strip |u| <= a = sqrt(2 R delta), the pad's length
  // along v.
  const double r = 0.03;
  const ContactPressure strip =
      winkler_pressure(PressureModel::kParabolicCylinder, rotated(1 / r, 0, 0), pad, k, force);
  const double a = std::sqrt(2 * r * strip.delta);
  EXPECT_LE(strip.support[0](0), a * (1 + 1e-9));
  EXPECT_GE(strip.support[0](0), a * (1 - 2.0 / kRegionSupportGrid));
  EXPECT_NEAR(strip.support[1](1), 0.009, 1e-15);   // +v: the pad's top edge
  EXPECT_NEAR(strip.support[3](1), -0.008, 1e-15);  // -v: its bottom edge
}
