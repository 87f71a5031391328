// The shipped demo object segments into its six parts at the default tolerance.
#include <gtest/gtest.h>

#include <map>

#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/segment.hpp"

using namespace quadgrasp;

TEST(DemoObject, SegmentsIntoDomeTwoArcsTwoFlatsAndBaseAtTheDefaultTolerance) {
  const TriangleMesh mesh = make_flattened_bottle();
  const Segmentation s = segment(mesh, compute_topology(mesh), SegmentationOptions{});
  std::map<SurfaceType, int> count;
  for (const Surface& surface : s.surfaces) ++count[surface.type];
  EXPECT_EQ(s.surfaces.size(), 6u);
  EXPECT_EQ(count[SurfaceType::kEllipsoid], 1);
  EXPECT_EQ(count[SurfaceType::kEllipticCylinder], 2);
  EXPECT_EQ(count[SurfaceType::kPlane], 3);
  for (const Surface& surface : s.surfaces) {
    if (surface.type == SurfaceType::kEllipticCylinder) {
      // The side: radius 35 mm, axis along z, its vertices on the circle: the refined fit is
      // exact at its optimum, within 1% after its 8 trials on arcs of +-51 degrees.
      EXPECT_NEAR(surface.radii()[0], 0.035, 0.01 * 0.035);
      EXPECT_NEAR(surface.radii()[1], 0.035, 0.01 * 0.035);
      EXPECT_GT(std::abs(surface.axis().z()), 0.99);
    } else if (surface.type == SurfaceType::kEllipsoid) {
      // The dome: a half spheroid 35/35/20 mm whose vertices lie on it (the flats cut its
      // sides): the refined fit is exact at its optimum (measured 35.01/34.98/20.01 mm).
      EXPECT_NEAR(surface.radii()[0], 0.035, 0.002 * 0.035);
      EXPECT_NEAR(surface.radii()[1], 0.035, 0.002 * 0.035);
      EXPECT_NEAR(surface.radii()[2], 0.020, 0.002 * 0.020);
    } else {
      // The base (normal -z at z = 0) or a flat (normal +-y at |y| = 22 mm).
      const bool base =
          surface.plane().normal.z() < -0.999 && std::abs(surface.plane().offset) < 1e-6;
      const bool flat = std::abs(surface.plane().normal.y()) > 0.999 &&
                        std::abs(surface.plane().offset - 0.022) < 1e-4;
      EXPECT_TRUE(base || flat) << surface.plane().normal.transpose() << " "
                                << surface.plane().offset;
    }
  }
}
