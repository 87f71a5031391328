#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"

using namespace quadgrasp;

TEST(Primitives, BoxIsClosedWithExactVolumeAndInertia) {
  const Eigen::Vector3d size(0.05, 0.03, 0.09);
  const TriangleMesh box = make_box(size, 3);
  EXPECT_EQ(box.face_count(), 6 * 3 * 3 * 2);
  EXPECT_EQ(box.vertex_count(), 6 * 3 * 3 + 2);  // Euler: V = F/2 + 2
  const Topology topo = compute_topology(box);
  EXPECT_TRUE(topo.watertight());
  EXPECT_EQ(topo.component_count, 1);
  const MassProperties m = compute_mass_properties(box, topo, 1000.0);
  const double volume = size.prod();
  EXPECT_NEAR(m.volume, volume, 1e-15);
  EXPECT_NEAR(m.mass, 1000.0 * volume, 1e-12);
  EXPECT_LT(m.center_of_mass.norm(), 1e-15);
  // Solid box: I_xx = m (b^2 + c^2) / 12.
  const double mass = 1000.0 * volume;
  EXPECT_NEAR(m.inertia(0, 0), mass * (size.y() * size.y() + size.z() * size.z()) / 12, 1e-12);
  EXPECT_NEAR(m.inertia(1, 1), mass * (size.x() * size.x() + size.z() * size.z()) / 12, 1e-12);
  EXPECT_NEAR(m.inertia(2, 2), mass * (size.x() * size.x() + size.y() * size.y()) / 12, 1e-12);
  EXPECT_NEAR(m.inertia(0, 1), 0.0, 1e-15);
  EXPECT_FALSE(m.approximate);
}

TEST(Primitives, EllipsoidVolumeConvergesToAnalytic) {
  const Eigen::Vector3d r(0.04, 0.03, 0.02);
  const TriangleMesh mesh = make_ellipsoid(r, 128, 64);
  const Topology topo = compute_topology(mesh);
  EXPECT_TRUE(topo.watertight());
  const double analytic = 4.0 / 3.0 * std::numbers::pi * r.prod();
  // An inscribed polyhedron: slightly smaller, within 0.2% at this resolution.
  EXPECT_LT(enclosed_volume(mesh), analytic);
  EXPECT_NEAR(enclosed_volume(mesh), analytic, 0.002 * analytic);
}

TEST(Primitives, CylinderAndHalvesAreClosedAndOutward) {
  for (const TriangleMesh& mesh :
       {make_elliptic_cylinder(0.03, 0.02, 0.1), make_half_ellipsoid({0.04, 0.04, 0.03}),
        make_half_cylinder(0.03, 0.08)}) {
    const Topology topo = compute_topology(mesh);
    EXPECT_TRUE(topo.watertight());
    EXPECT_GT(enclosed_volume(mesh), 0.0);
  }
  const double rx = 0.03, ry = 0.02, h = 0.1;
  const double analytic = std::numbers::pi * rx * ry * h;
  EXPECT_NEAR(enclosed_volume(make_elliptic_cylinder(rx, ry, h, 256, 2)), analytic,
              0.001 * analytic);
  const double half_cyl = 0.5 * std::numbers::pi * 0.03 * 0.03 * 0.08;
  EXPECT_NEAR(enclosed_volume(make_half_cylinder(0.03, 0.08, 256, 2)), half_cyl, 0.001 * half_cyl);
}

TEST(Primitives, FlattenedBottleIsClosedAndItsVolumeIsKnown) {
  const double r = 0.03, w = 0.022, h = 0.05;
  const TriangleMesh mesh = make_flattened_bottle(r, w, h, 0.02, 192);
  const Topology topo = compute_topology(mesh);
  EXPECT_TRUE(topo.watertight());
  // Side part: the disc of radius r less the two circular segments beyond |y| = w.
  const double half_angle = std::acos(w / r);
  const double segment = r * r * (half_angle - std::sin(half_angle) * std::cos(half_angle));
  const double side_volume = (std::numbers::pi * r * r - 2.0 * segment) * h;
  const double volume = enclosed_volume(mesh);
  EXPECT_GT(volume, side_volume);  // plus the (flattened) dome
  EXPECT_LT(volume, side_volume + 2.0 / 3.0 * std::numbers::pi * r * r * 0.02);
  const BoundingBox box = bounding_box(mesh);
  EXPECT_NEAR(box.size().y(), 2 * w, 1e-12);
  EXPECT_NEAR(box.size().z(), 0.07, 1e-12);
}

// A flat pad on a patch meets its own plane's faces: the +z face of a box, also when the
// patch took in the +x side (at 90 degrees) and its fitted normal leans 20 degrees toward it;
// only the faces about the centre count; none there, the given normal.
TEST(FacingNormal, IsThePlanesOwnFacesNormalAboutTheCentre) {
  const TriangleMesh box = make_box(Eigen::Vector3d(0.04, 0.03, 0.02), 4);
  std::vector<int> top_and_side;
  for (int f = 0; f < box.face_count(); ++f) {
    const Eigen::Vector3d n = face_normal(box, f);
    if (n.z() > 0.99 || n.x() > 0.99) top_and_side.push_back(f);
  }
  const double angle = 20.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d leaning(std::sin(angle), 0.0, std::cos(angle));
  const double ten_degrees = 10.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d centre(0.0, 0.0, 0.01);
  // Within 10 degrees of the leaning normal: neither face (the top is 20 off): the normal back.
  EXPECT_EQ(facing_normal(box, top_and_side, leaning, ten_degrees, centre, 1.0), leaning);
  // Within 30 degrees: the top's faces only, whatever the side's area.
  const double thirty = 30.0 * std::numbers::pi / 180.0;
  EXPECT_LT(
      (facing_normal(box, top_and_side, leaning, thirty, centre, 1.0) - Eigen::Vector3d::UnitZ())
          .norm(),
      1e-15);
  // Faces about a point far from the box: none, the given normal.
  EXPECT_EQ(facing_normal(box, top_and_side, leaning, thirty, Eigen::Vector3d(1, 1, 1), 0.01),
            leaning);
  // Within 75 degrees (the side is 70 off): both, weighted by area (top 40 x 30 mm, side
  // 30 x 20 mm).
  const Eigen::Vector3d both =
      facing_normal(box, top_and_side, leaning, 75.0 * std::numbers::pi / 180.0, centre, 1.0);
  EXPECT_LT((both - Eigen::Vector3d(0.03 * 0.02, 0.0, 0.04 * 0.03).normalized()).norm(), 1e-12);
  // Only the faces whose centroids lie within 5 mm of a point on the top: still the top's.
  EXPECT_LT((facing_normal(box, top_and_side, leaning, 75.0 * std::numbers::pi / 180.0,
                           Eigen::Vector3d(-0.01, 0.0, 0.01), 0.005) -
             Eigen::Vector3d::UnitZ())
                .norm(),
            1e-15);
}
