// The orthogonal-distance refinement (segmentation/refine.hpp): exact distances to ellipses
// and ellipsoids, and recovery of known shapes from perturbed starts.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/segmentation/refine.hpp"

using namespace quadgrasp;
using namespace quadgrasp::segmentation;

TEST(EllipsoidDistance, CircleAndSphereAreExact) {
  Eigen::Vector2d foot;
  const Eigen::Vector2d r2(0.03, 0.03);
  EXPECT_NEAR(ellipsoid_distance<2>(Eigen::Vector2d(0.03, 0.04), r2, foot), 0.05 - 0.03, 1e-15);
  EXPECT_NEAR(foot.norm(), 0.03, 1e-15);
  EXPECT_NEAR(ellipsoid_distance<2>(Eigen::Vector2d(0.01, 0.0), r2, foot), -0.02, 1e-15);
  Eigen::Vector3d foot3;
  EXPECT_NEAR(ellipsoid_distance<3>(Eigen::Vector3d(0.0, 0.0, 0.0305),
                                    Eigen::Vector3d::Constant(0.03), foot3),
              0.0005, 1e-15);
}

TEST(EllipsoidDistance, FootIsOnTheEllipsoidAndTheOffsetAlongItsNormal) {
  const Eigen::Vector3d radii(0.05, 0.03, 0.02);
  for (const Eigen::Vector3d& q :
       {Eigen::Vector3d(0.06, 0.01, -0.005), Eigen::Vector3d(0.01, 0.02, 0.015),
        Eigen::Vector3d(-0.002, 0.001, 0.018), Eigen::Vector3d(0.07, 0.0, 0.0)}) {
    Eigen::Vector3d foot;
    const double d = ellipsoid_distance<3>(q, radii, foot);
    EXPECT_NEAR((foot.array() / radii.array()).square().sum(), 1.0, 1e-12) << q.transpose();
    const Eigen::Vector3d normal = foot.cwiseQuotient(radii.cwiseProduct(radii)).normalized();
    EXPECT_NEAR((q - foot - d * normal).norm(), 0.0, 1e-12) << q.transpose();
  }
  Eigen::Vector3d foot;
  EXPECT_NEAR(ellipsoid_distance<3>(Eigen::Vector3d(0.07, 0.0, 0.0), radii, foot), 0.02, 1e-15);
}

TEST(RefineShape, RecoversAnEllipsoidFromAPerturbedStart) {
  const Eigen::Vector3d radii(0.05, 0.035, 0.02);
  const TriangleMesh mesh = make_ellipsoid(radii, 48, 24);
  std::vector<int> faces(static_cast<size_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f) faces[static_cast<size_t>(f)] = f;
  const WeightedPoints samples = vertex_samples(mesh, faces);
  ASSERT_EQ(samples.points.size(), mesh.vertices.size());
  CanonicalShape start;
  start.center = Eigen::Vector3d(0.002, -0.001, 0.001);
  start.rotation = Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  start.radii = Eigen::Vector3d(0.047, 0.037, 0.021);
  const Refinement r = refine_shape(samples, start);
  // The vertices lie on the ellipsoid: the fit is exact.
  EXPECT_LT(r.rms_after, 1e-9);
  EXPECT_GT(r.rms_before, 1e-3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.shape.radii[i], radii[i], 1e-8) << i;
  EXPECT_NEAR(r.shape.center.norm(), 0.0, 1e-8);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(r.shape.rotation(i, i)), 1.0, 1e-8) << i;
  EXPECT_NEAR(r.shape.rotation.determinant(), 1.0, 1e-12);
}

TEST(RefineShape, RecoversACylinderSideFromATiltedStart) {
  const TriangleMesh mesh = make_elliptic_cylinder(0.04, 0.025, 0.1, 64, 8);
  // The side only: faces whose normal is horizontal.
  std::vector<int> faces;
  for (int f = 0; f < mesh.face_count(); ++f)
    if (std::abs(face_normal(mesh, f).z()) < 1e-6) faces.push_back(f);
  ASSERT_FALSE(faces.empty());
  CanonicalShape start;
  start.cylinder = true;
  start.center = Eigen::Vector3d(0.001, 0.002, 0.0);
  start.rotation = Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()).matrix();
  start.radii = Eigen::Vector3d(0.041, 0.024, 1.0);
  const Refinement r = refine_shape(vertex_samples(mesh, faces), start);
  EXPECT_LT(r.rms_after, 1e-9);
  EXPECT_NEAR(r.shape.radii[0], 0.04, 1e-8);
  EXPECT_NEAR(r.shape.radii[1], 0.025, 1e-8);
  EXPECT_NEAR(std::abs(r.shape.rotation(2, 2)), 1.0, 1e-10);
  EXPECT_NEAR(r.shape.center.head<2>().norm(), 0.0, 1e-8);
}

TEST(ShapeQuadric, IsASignedDistanceToFirstOrder) {
  CanonicalShape sphere;
  sphere.center = Eigen::Vector3d(0.1, 0.0, 0.0);
  sphere.radii = Eigen::Vector3d::Constant(0.03);
  WeightedPoints samples;
  samples.points = {Eigen::Vector3d(0.13, 0.0, 0.0), Eigen::Vector3d(0.1, 0.03, 0.0)};
  samples.weights = {1.0, 1.0};
  const Quadric convex = shape_quadric(sphere, true, samples);
  EXPECT_NEAR(convex.value(Eigen::Vector3d(0.1301, 0.0, 0.0)), 1e-4, 1e-6);
  EXPECT_LT(convex.value(sphere.center), 0.0);
  const Quadric concave = shape_quadric(sphere, false, samples);
  EXPECT_GT(concave.value(sphere.center), 0.0);
}
