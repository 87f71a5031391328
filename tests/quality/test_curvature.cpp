// Principal curvatures of quadrics from the gradient and Hessian (Goldman 2005), against
// the classical closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "quadgrasp/quality/curvature.hpp"

using namespace quadgrasp;

namespace {

Quadric ellipsoid(double a, double b, double c) {
  Quadric q;
  q.A = Eigen::Vector3d(1 / (a * a), 1 / (b * b), 1 / (c * c)).asDiagonal();
  q.c = -1.0;
  return q;
}

}  // namespace

TEST(Curvature, SphereHasCurvatureOneOverRadiusEverywhere) {
  Quadric q;
  q.A = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d center(0.01, -0.02, 0.03);
  const double r = 0.04;
  q.b = -2.0 * center;
  q.c = center.squaredNorm() - r * r;
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d p = center + r * n;
  const LocalShape s =
      quadric_local_shape(q, p, n, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  EXPECT_NEAR(s.curvatures(0), 1 / r, 1e-10);
  EXPECT_NEAR(s.curvatures(1), 1 / r, 1e-10);
  EXPECT_NEAR(s.tangent_u.dot(n), 0.0, 1e-15);
  EXPECT_NEAR(s.tangent_u.cross(s.tangent_v).dot(n), 1.0, 1e-15);
}

TEST(Curvature, EllipsoidVertexHasTheClassicalCurvatures) {
  // At (a, 0, 0) of x^2/a^2 + y^2/b^2 + z^2/c^2 = 1: kappa = a/b^2 along y, a/c^2 along z.
  const double a = 0.05, b = 0.03, c = 0.02;
  const LocalShape s = quadric_local_shape(ellipsoid(a, b, c), {a, 0, 0}, {1, 0, 0},
                                           Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(s.hessian(0, 0), a / (b * b), 1e-9);
  EXPECT_NEAR(s.hessian(1, 1), a / (c * c), 1e-9);
  EXPECT_NEAR(s.hessian(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(s.curvatures(0), a / (c * c), 1e-9);
  EXPECT_NEAR(s.curvatures(1), a / (b * b), 1e-9);
}

TEST(Curvature, EllipsoidGaussianCurvatureMatchesTheClosedFormAtAnyPoint) {
  // K = 1 / (a^2 b^2 c^2 (x^2/a^4 + y^2/b^4 + z^2/c^4)^2)  (e.g. Goldman 2005, sec. 4).
  const double a = 0.05, b = 0.03, c = 0.02;
  const Quadric q = ellipsoid(a, b, c);
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-0.2, 0.7, 0.4),
                                     Eigen::Vector3d(0.9, -0.1, -0.6)}) {
    // The point on the ellipsoid along dir.
    const Eigen::Vector3d d = dir.normalized();
    const Eigen::Vector3d p = d / std::sqrt(d.dot(q.A * d));
    const Eigen::Vector3d n = q.gradient(p).normalized();
    const LocalShape s =
        quadric_local_shape(q, p, n, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
    const double h = p.x() * p.x() / std::pow(a, 4) + p.y() * p.y() / std::pow(b, 4) +
                     p.z() * p.z() / std::pow(c, 4);
    const double gauss = 1.0 / (a * a * b * b * c * c * h * h);
    EXPECT_NEAR(s.curvatures.prod() / gauss, 1.0, 1e-9);
    EXPECT_GT(s.curvatures(1), 0.0);
  }
}

TEST(Curvature, ScalingTheQuadricOrFlippingItsSignChangesNothing) {
  const Quadric q = ellipsoid(0.05, 0.03, 0.02);
  Quadric flipped = q;
  flipped.A *= -7.0;
  flipped.b *= -7.0;
  flipped.c *= -7.0;
  const Eigen::Vector3d p(0.05, 0, 0), n(1, 0, 0);
  const LocalShape s1 =
      quadric_local_shape(q, p, n, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  const LocalShape s2 =
      quadric_local_shape(flipped, p, n, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_LT((s1.hessian - s2.hessian).norm(), 1e-9);
  // Seen from inside (a hollow), the same surface bends toward the pad: negative curvature.
  const LocalShape inside =
      quadric_local_shape(q, p, -n, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(inside.curvatures(0), -s1.curvatures(1), 1e-9);
}

TEST(Curvature, HyperboloidWaistIsASaddle) {
  // x^2/a^2 + y^2/b^2 - z^2/c^2 = 1 at (a, 0, 0): kappa = a/b^2 around, -a/c^2 along z.
  const double a = 0.03, b = 0.04, c = 0.05;
  Quadric q;
  q.A = Eigen::Vector3d(1 / (a * a), 1 / (b * b), -1 / (c * c)).asDiagonal();
  q.c = -1;
  const LocalShape s = quadric_local_shape(q, {a, 0, 0}, {1, 0, 0}, Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(s.curvatures(0), a / (b * b), 1e-9);
  EXPECT_NEAR(s.curvatures(1), -a / (c * c), 1e-9);
}

TEST(Curvature, CylinderModelDropsTheFitsCurvatureAlongTheAxis) {
  Surface cyl;
  cyl.type = SurfaceType::kEllipticCylinder;
  const double r = 0.033;
  // A fit with a small spurious coefficient along z.
  cyl.quadric.A = Eigen::Vector3d(1 / (r * r), 1 / (r * r), 1e-3).asDiagonal();
  cyl.quadric.c = -1;
  cyl.axis() = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d p(r, 0, 0), n(1, 0, 0);
  const LocalShape raw =
      quadric_local_shape(cyl.quadric, p, n, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_GT(std::abs(raw.curvatures(1)), 1e-6);
  const LocalShape s =
      surface_local_shape(cyl, p, n, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(s.curvatures(0), 1 / r, 1e-9);
  EXPECT_EQ(s.curvatures(1), 0.0);
  EXPECT_NEAR(std::abs(s.directions(0, 0)), 1.0, 1e-12);  // across the axis = pad u (y)
}

TEST(Curvature, PlaneIsFlatAndRejectsDegenerateAxes) {
  Surface plane;
  plane.type = SurfaceType::kPlane;
  plane.quadric.b = Eigen::Vector3d::UnitZ();
  const LocalShape s = surface_local_shape(plane, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
                                           Eigen::Vector3d(1, 0, 0.3), Eigen::Vector3d::UnitY());
  EXPECT_EQ(s.hessian.norm(), 0.0);
  EXPECT_NEAR(s.tangent_u.z(), 0.0, 1e-15);  // projected onto the tangent plane
  EXPECT_THROW(quadric_local_shape(ellipsoid(1, 1, 1), {1, 0, 0}, {1, 0, 0},
                                   Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()),
               std::invalid_argument);
}
