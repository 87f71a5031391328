// Unit tests of the moment accumulator, the fits and the quadric geometry.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/segmentation/canonical.hpp"
#include "quadgrasp/segmentation/fit.hpp"
#include "quadgrasp/segmentation/moments.hpp"

using namespace quadgrasp;
using namespace quadgrasp::segmentation;

namespace {

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

QuadricMoments mesh_moments(const TriangleMesh& mesh) {
  QuadricMoments m;
  for (int f = 0; f < mesh.face_count(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    m += triangle_moments(a, b, c, face_normal(mesh, f));
  }
  return m;
}

}  // namespace

TEST(Moments, ExactMonomialIntegralsOnTheUnitTriangle) {
  // int over {x, y >= 0, x + y <= 1} of x^i y^j = i! j! / (i + j + 2)!.
  const QuadricMoments m = triangle_moments({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; i + j <= 4; ++j) {
      const double exact = factorial(i) * factorial(j) / factorial(i + j + 2);
      EXPECT_NEAR(m.monomial[monomial_index(i, j, 0)], exact, 1e-14) << i << " " << j;
      if (i + j < 4) {
        EXPECT_NEAR(m.monomial[monomial_index(i, j, 1)], 0.0, 1e-15);
      }
    }
  EXPECT_NEAR(m.area(), 0.5, 1e-15);
  EXPECT_NEAR(m.normal[2], 0.5, 1e-15);                  // int n_z dA
  EXPECT_NEAR(m.normal[3 + 3 * 2 + 0], 1.0 / 6, 1e-15);  // int n_z x dA
}

TEST(Moments, AreAdditiveOverASplitTriangle) {
  const Eigen::Vector3d a(0.1, -0.2, 0.3), b(0.7, 0.1, -0.2), c(-0.3, 0.5, 0.4);
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d mid = 0.5 * (b + c);
  QuadricMoments halves = triangle_moments(a, b, mid, n);
  halves += triangle_moments(a, mid, c, n);
  const QuadricMoments whole = triangle_moments(a, b, c, n);
  for (int k = 0; k < kMonomialCount; ++k)
    EXPECT_NEAR(halves.monomial[k], whole.monomial[k], 1e-15);
  for (int k = 0; k < kNormalMomentCount; ++k)
    EXPECT_NEAR(halves.normal[k], whole.normal[k], 1e-15);
  // Zero-area faces contribute nothing (and no NaN).
  const QuadricMoments zero =
      triangle_moments({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, Eigen::Vector3d::Zero());
  for (double v : zero.monomial) EXPECT_EQ(v, 0.0);
}

TEST(Fit, PlaneOfOneFaceIsExact) {
  const Eigen::Vector3d a(0, 0, 0.2), b(0.3, 0, 0.2), c(0, 0.3, 0.2);
  const QuadricMoments m = triangle_moments(a, b, c, {0, 0, 1});
  const PlaneFit p = fit_plane(m);
  EXPECT_NEAR(p.normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(p.offset, 0.2, 1e-12);
  EXPECT_NEAR(p.rms(), 0.0, 1e-8);  // rounding of the closed-form eigenvalues
  EXPECT_NEAR(plane_mean_squared_distance(m), 0.0, 1e-15);
}

TEST(Fit, PlaneErrorOfACreaseMatchesTheEigenSolver) {
  const QuadricMoments m = triangle_moments({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}) +
                           triangle_moments({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});
  EXPECT_GT(fit_plane(m).mean_squared_distance, 1e-3);
  EXPECT_NEAR(plane_mean_squared_distance(m), fit_plane(m).mean_squared_distance, 1e-12);
}

TEST(Fit, QuadricRecoversASphereAsADistance) {
  // Unit-scale sphere of radius 0.6 at (0.1, 0, 0): f ~ (|x - c|^2 - r^2) / (2 r).
  TriangleMesh sphere = make_ellipsoid({0.6, 0.6, 0.6}, 64, 32);
  for (Eigen::Vector3d& v : sphere.vertices) v.x() += 0.1;
  const QuadricFit fit = fit_quadric(assemble_system(mesh_moments(sphere)), 1e-3);
  ASSERT_TRUE(fit.solved);
  EXPECT_LT(fit.rms(), 1e-3);          // faceting only
  EXPECT_LT(fit.normal_misfit, 3e-3);  // face normals of the faceted sphere
  const Quadric q = to_quadric(fit.coefficients);
  const CanonicalForm form = canonical_form(q, {0.1, 0, 0.6});
  EXPECT_EQ(form.type, SurfaceType::kEllipsoid);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(form.radii[i], 0.6, 0.006);
  EXPECT_NEAR(form.center.x(), 0.1, 1e-3);
  EXPECT_TRUE(form.convex);
  // The gradient has unit length on the surface, so |f| is a distance.
  EXPECT_NEAR(q.gradient({0.7, 0, 0}).norm(), 1.0, 0.01);
  EXPECT_NEAR(q.value({0.8, 0, 0}), (0.7 * 0.7 - 0.6 * 0.6) / 1.2, 0.002);
}

TEST(Fit, CylinderFitAlongTheAxis) {
  const TriangleMesh can = make_elliptic_cylinder(0.5, 0.3, 1.0, 64, 8);
  QuadricMoments side;
  for (int f = 0; f < can.face_count(); ++f) {
    if (std::abs(face_normal(can, f).z()) > 0.5) continue;  // caps out
    const auto [a, b, c] = can.corners(f);
    side += triangle_moments(a, b, c, face_normal(can, f));
  }
  const QuadricFit fit = fit_cylinder(assemble_system(side), {0, 0, 1}, 1e-3);
  ASSERT_TRUE(fit.solved);
  EXPECT_LT(fit.rms(), 2e-3);
  const CanonicalForm form = canonical_form(to_quadric(fit.coefficients), {0, 0, 0});
  EXPECT_EQ(form.type, SurfaceType::kEllipticCylinder);
  EXPECT_NEAR(form.radii[0], 0.5, 0.005);
  EXPECT_NEAR(form.radii[1], 0.3, 0.003);
  EXPECT_TRUE(std::isinf(form.radii[2]));
  EXPECT_NEAR(std::abs(form.rotation.col(2).z()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(form.rotation.col(0).x()), 1.0, 1e-6);  // larger radius first
  EXPECT_NEAR(form.rotation.determinant(), 1.0, 1e-12);
}

TEST(Fit, PlanePairHasRankTwo) {
  Quadric crease;  // f = x * y: the planes x = 0 and y = 0
  crease.A(0, 1) = crease.A(1, 0) = 0.5;
  EXPECT_TRUE(homogeneous_rank_at_most_two(crease, 1e-3));
  Quadric sphere;
  sphere.A = Eigen::Matrix3d::Identity();
  sphere.c = -1.0;
  EXPECT_FALSE(homogeneous_rank_at_most_two(sphere, 1e-3));
  Quadric cylinder = sphere;
  cylinder.A(2, 2) = 0.0;
  EXPECT_FALSE(homogeneous_rank_at_most_two(cylinder, 1e-3));
}

TEST(Canonical, ClassifiesBySigns) {
  auto form = [](double a, double b, double c, double k) {
    Quadric q;
    q.A = Eigen::Vector3d(a, b, c).asDiagonal();
    q.c = k;
    return canonical_form(q, Eigen::Vector3d::Zero());
  };
  EXPECT_EQ(form(1, 2, 3, -1).type, SurfaceType::kEllipsoid);
  EXPECT_EQ(form(1, 2, -3, -1).type, SurfaceType::kHyperboloidOneSheet);
  EXPECT_EQ(form(1, -2, -3, -1).type, SurfaceType::kHyperboloidTwoSheets);
  EXPECT_EQ(form(1, 2, 0, -1).type, SurfaceType::kEllipticCylinder);
  EXPECT_EQ(form(1, 1, -1, 0).type, SurfaceType::kCone);
  EXPECT_EQ(form(1, -1, 0, -1).type, SurfaceType::kHyperbolicCylinder);
  // A bowl's inside: the object outside the sphere, f = 1 - |x|^2.
  const CanonicalForm bowl = form(-1, -1, -1, 1);
  EXPECT_EQ(bowl.type, SurfaceType::kEllipsoid);
  EXPECT_FALSE(bowl.convex);
  // Hyperboloid: columns 0, 1 positive with radii decreasing, column 2 the negative axis.
  const CanonicalForm h = form(4, 1, -9, -1);
  EXPECT_NEAR(h.radii[0], 1.0, 1e-12);
  EXPECT_NEAR(h.radii[1], 0.5, 1e-12);
  EXPECT_NEAR(h.radii[2], 1.0 / 3, 1e-12);
  EXPECT_NEAR(std::abs(h.rotation(2, 2)), 1.0, 1e-12);
  // Ellipsoid radii decreasing.
  const CanonicalForm e = form(1, 4, 0.25, -1);
  EXPECT_NEAR(e.radii[0], 2.0, 1e-12);
  EXPECT_NEAR(e.radii[1], 1.0, 1e-12);
  EXPECT_NEAR(e.radii[2], 0.5, 1e-12);
  // Elliptic paraboloid z = x^2 + y^2: a linear term along the vanishing axis.
  Quadric p;
  p.A = Eigen::Vector3d(1, 1, 0).asDiagonal();
  p.b = Eigen::Vector3d(0, 0, -1);
  EXPECT_EQ(canonical_form(p, Eigen::Vector3d::Zero()).type, SurfaceType::kEllipticParaboloid);
}

TEST(Curvature, SphereCylinderAndSaddle) {
  Quadric sphere;  // radius 0.05, f = (|x|^2 - r^2) / (2 r)
  const double r = 0.05;
  sphere.A = Eigen::Matrix3d::Identity() / (2 * r);
  sphere.c = -r / 2;
  const PrincipalCurvatures s = principal_curvatures(sphere, {0, 0, r});
  EXPECT_NEAR(s.curvature1, 1 / r, 1e-9);
  EXPECT_NEAR(s.curvature2, 1 / r, 1e-9);
  EXPECT_NEAR(s.radius1(), r, 1e-12);
  EXPECT_NEAR(s.normal.z(), 1.0, 1e-12);
  Quadric cylinder = sphere;  // along z
  cylinder.A(2, 2) = 0.0;
  const PrincipalCurvatures c = principal_curvatures(cylinder, {r, 0, 0.3});
  EXPECT_NEAR(c.curvature1, 1 / r, 1e-9);
  EXPECT_NEAR(c.curvature2, 0.0, 1e-9);
  EXPECT_TRUE(std::isinf(c.radius2()));
  EXPECT_NEAR(std::abs(c.direction2.z()), 1.0, 1e-9);
  Quadric bowl = sphere;  // the inside of a bowl curves towards its outward normal
  bowl.A = -bowl.A;
  bowl.c = -bowl.c;
  EXPECT_NEAR(principal_curvatures(bowl, {0, 0, r}).curvature1, -1 / r, 1e-9);
}

// The paired plane test is the scalar one, lane by lane, to the bit (the clustering's merge
// order rests on it): single faces of a noisy ellipsoid (planar up to rounding),
// each joined with the next face and with half of the ellipsoid (curved), and a zero-area
// cluster joined with a zero-area face (no plane error). Tolerance 0.
TEST(Fit, PairedPlaneTestsAreTheScalarOnesBitForBit) {
  const TriangleMesh mesh = with_vertex_noise(make_ellipsoid({0.6, 0.45, 0.3}, 24, 12), 0.01);
  std::vector<PlaneMoments> faces;
  PlaneMoments half{};
  for (int f = 0; f < mesh.face_count(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    faces.push_back(plane_part(triangle_moments(a, b, c, face_normal(mesh, f))));
    if (f < mesh.face_count() / 2)
      for (int k = 0; k < kPlaneMomentCount; ++k) half[k] += faces.back()[k];
  }
  faces.push_back(PlaneMoments{});  // zero area
  for (const PlaneMoments& a : {PlaneMoments{}, faces.front(), half})
    for (size_t f = 0; f + 1 < faces.size(); ++f) {
      const std::array<double, 2> paired = plane_mean_squared_distances(a, faces[f], faces[f + 1]);
      EXPECT_EQ(paired[0], plane_mean_squared_distance(a, faces[f]));
      EXPECT_EQ(paired[1], plane_mean_squared_distance(a, faces[f + 1]));
    }
}
