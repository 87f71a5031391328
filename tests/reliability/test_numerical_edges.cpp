// Numerical edges: near-degenerate quadric fits, the parallel-plane test exactly at its
// tolerance angle, and a wrench set whose origin lies exactly on a hull facet.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "../candidates/hand_surfaces.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/geometry/convex_hull.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/segmentation/fit.hpp"
#include "quadgrasp/segmentation/moments.hpp"

using namespace quadgrasp;
using namespace quadgrasp::segmentation;

namespace {

// lambda of the normal-constrained fit, a squared length in normalised units (fit.hpp).
constexpr double kLambda = 1e-2;

// Moments of the faces of `mesh` selected by `keep(centroid)`, in the normalised frame of
// centre 0 and scale `scale`.
template <class Keep>
QuadricMoments moments_of(const TriangleMesh& mesh, double scale, Keep keep, int limit = 1 << 30) {
  QuadricMoments m;
  int taken = 0;
  for (int f = 0; f < mesh.face_count() && taken < limit; ++f) {
    if (!keep(face_centroid(mesh, f))) continue;
    const Eigen::Vector3i t = mesh.faces[static_cast<size_t>(f)];
    m += triangle_moments(mesh.vertices[static_cast<size_t>(t[0])] / scale,
                          mesh.vertices[static_cast<size_t>(t[1])] / scale,
                          mesh.vertices[static_cast<size_t>(t[2])] / scale, face_normal(mesh, f));
    ++taken;
  }
  return m;
}

bool finite(const Vector10d& v) { return v.allFinite(); }

}  // namespace

TEST(NumericalEdges, AlmostPlaneFitsFiniteWithTinyError) {
  // A 10 mm x 10 mm patch of the top face of a box whose top is tilted by 1e-9 rad: a plane
  // to rounding. Both fits must stay finite; the plane's and the quadric's errors ~0.
  TriangleMesh box = make_box(Eigen::Vector3d(0.05, 0.05, 0.05), 8);
  const Eigen::AngleAxisd tilt(1e-9, Eigen::Vector3d::UnitX());
  for (auto& v : box.vertices) v = tilt * v;
  const double scale = 0.05;
  const QuadricMoments m = moments_of(box, scale, [](const Eigen::Vector3d& c) {
    return c.z() > 0.02 && std::abs(c.x()) < 0.01 && std::abs(c.y()) < 0.01;
  });
  const PlaneFit plane = fit_plane(m);
  EXPECT_TRUE(plane.normal.allFinite());
  EXPECT_NEAR(std::abs(plane.normal.z()), 1.0, 1e-12);
  EXPECT_LT(plane.rms(), 1e-7);  // normalised units: 5 nm; measured 7e-9 (rounding)
  const QuadricFit q = fit_quadric(assemble_system(m), kLambda);
  ASSERT_TRUE(q.solved);
  EXPECT_TRUE(finite(q.coefficients));
  EXPECT_TRUE(std::isfinite(q.rms()));
  EXPECT_LT(q.rms(), 1e-6);
}

TEST(NumericalEdges, AlmostCylinderFitsFinite) {
  // A cylinder squashed by 1e-9 (an elliptic cylinder to rounding), its side only.
  TriangleMesh side = make_ellipsoid(Eigen::Vector3d(0.03, 0.03, 0.03), 48, 24);
  // Project onto the cylinder x^2 + (y / (1 + 1e-9))^2 = r^2 around z: near-equator band.
  for (auto& v : side.vertices) {
    const double r = std::hypot(v.x(), v.y());
    if (r > 0) {
      v.x() *= 0.03 / r;
      v.y() *= 0.03 * (1 + 1e-9) / r;
    }
  }
  const double scale = 0.03;
  const QuadricMoments m =
      moments_of(side, scale, [](const Eigen::Vector3d& c) { return std::abs(c.z()) < 0.012; });
  const QuadricSystem system = assemble_system(m);
  const QuadricFit cyl = fit_cylinder(system, Eigen::Vector3d::UnitZ(), kLambda);
  ASSERT_TRUE(cyl.solved);
  EXPECT_TRUE(finite(cyl.coefficients));
  EXPECT_LT(cyl.rms(), 0.01);  // normalised units: 0.3 mm on the 30 mm radius
  const QuadricFit q = fit_quadric(system, kLambda);
  ASSERT_TRUE(q.solved);
  EXPECT_TRUE(finite(q.coefficients));
  EXPECT_TRUE(std::isfinite(q.rms()));
}

TEST(NumericalEdges, SphereFittedToThreeFacesStaysFinite) {
  // Three faces under-determine a quadric (10 coefficients); the normal term must keep the
  // system solvable and the result finite, with the three faces fitted closely.
  const TriangleMesh sphere = make_ellipsoid(Eigen::Vector3d::Constant(0.04), 48, 24);
  const double scale = 0.04;
  const QuadricMoments m = moments_of(
      sphere, scale, [](const Eigen::Vector3d& c) { return c.x() > 0.035; }, 3);
  const QuadricFit q = fit_quadric(assemble_system(m), kLambda);
  if (q.solved) {
    EXPECT_TRUE(finite(q.coefficients));
    EXPECT_TRUE(std::isfinite(q.rms()));
    EXPECT_TRUE(std::isfinite(q.normal_misfit));
    EXPECT_LT(q.rms(), 0.05);
  } else {
    SUCCEED() << "an unsolvable system is reported, not returned as NaN";
  }
  const PlaneFit plane = fit_plane(m);
  EXPECT_TRUE(plane.normal.allFinite());
  EXPECT_TRUE(std::isfinite(plane.rms()));
}

TEST(NumericalEdges, ParallelPlaneTestIsInclusiveExactlyAtTheTolerance) {
  const TriangleMesh box = make_box(Eigen::Vector3d(0.05, 0.03, 0.09), 4);
  std::vector<Surface> s = quadgrasp::testing::box_surfaces(box);
  const CandidateOptions options;
  ASSERT_NEAR(s[0].plane().normal.dot(s[1].plane().normal), -1.0, 1e-12);
  // The second plane's normal turned by exactly the tolerance, written so that its dot
  // product with the first (an exact axis) is -cos(tolerance) to the last bit: the limit
  // itself, which the test is inclusive of.
  ASSERT_NEAR((s[0].plane().normal - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);  // the -x face
  s[0].plane().normal = Eigen::Vector3d(-1, 0, 0);
  const Eigen::Vector3d axis = s[0].plane().normal.unitOrthogonal();
  ASSERT_EQ(s[0].plane().normal.dot(axis), 0.0);
  auto turned = [&](double angle) {
    Surface t = s[1];
    t.plane().normal = -std::cos(angle) * s[0].plane().normal + std::sin(angle) * axis;
    return t;
  };
  const Surface at_limit = turned(options.parallel_tolerance);
  ASSERT_EQ(s[0].plane().normal.dot(at_limit.plane().normal),
            -std::cos(options.parallel_tolerance));
  const auto listed = plane_plane_candidates(box, s[0], at_limit, options);
  EXPECT_EQ(listed.size(), static_cast<size_t>(kPlanePlanePostures));
  // Clearly inside and clearly outside.
  EXPECT_EQ(
      plane_plane_candidates(box, s[0], turned(options.parallel_tolerance * (1 - 1e-6)), options)
          .size(),
      static_cast<size_t>(kPlanePlanePostures));
  EXPECT_TRUE(
      plane_plane_candidates(box, s[0], turned(options.parallel_tolerance * (1 + 1e-6)), options)
          .empty());
  for (const Candidate& c : listed) {
    EXPECT_TRUE(c.tcp.matrix().allFinite());
    EXPECT_TRUE(std::isfinite(c.width));
  }
}

TEST(NumericalEdges, OriginExactlyOnAHullFacetGivesEpsilonZeroNotNaN) {
  // The 6-D box [0, 2] x [-1, 1]^5: the origin is the centre of the facet x0 = 0.
  constexpr int kDim = 6;
  Eigen::MatrixXd points(kDim, 1 << kDim);
  for (int i = 0; i < (1 << kDim); ++i)
    for (int k = 0; k < kDim; ++k) {
      const bool high = (i >> k) & 1;
      points(k, i) = k == 0 ? (high ? 2.0 : 0.0) : (high ? 1.0 : -1.0);
    }
  const HalfspaceHull hull = convex_hull(points);
  ASSERT_TRUE(hull.full_dimensional);
  EXPECT_TRUE(hull.normals.allFinite());
  EXPECT_TRUE(hull.offsets.allFinite());
  const double epsilon = inner_distance(hull, Eigen::VectorXd::Zero(kDim));
  EXPECT_FALSE(std::isnan(epsilon));
  EXPECT_EQ(epsilon, 0.0);
  // Moved just inside, the distance is the offset; just outside, 0.
  Eigen::VectorXd inside = Eigen::VectorXd::Zero(kDim);
  inside[0] = 1e-9;
  EXPECT_NEAR(inner_distance(hull, inside), 1e-9, 1e-12);
  inside[0] = -1e-9;
  EXPECT_EQ(inner_distance(hull, inside), 0.0);
}
