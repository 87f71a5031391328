// A mesh of a million faces works: topology, mass properties and segmentation of a closed
// ellipsoid of 998 000 faces give its known answers (docs/benchmarks.md has the memory figures
// of the same size read from a file).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/segment.hpp"

using namespace quadgrasp;

TEST(LargeMesh, MillionFaceEllipsoidGivesItsVolumeAndOneEllipsoid) {
  const Eigen::Vector3d radii(0.04, 0.03, 0.05);
  constexpr int kSlices = 1000, kStacks = 500;  // 2 x 1000 x 499 = 998 000 faces
  const TriangleMesh mesh = make_ellipsoid(radii, kSlices, kStacks);
  ASSERT_EQ(mesh.face_count(), 2 * kSlices * (kStacks - 1));

  const Topology topology = compute_topology(mesh);
  EXPECT_TRUE(topology.boundary_edges.empty());
  EXPECT_TRUE(topology.nonmanifold_edges.empty());
  EXPECT_EQ(topology.component_count, 1);

  // The inscribed polyhedron's volume is short of 4/3 pi abc by O((pi / stacks)^2): < 1e-4.
  const MassProperties mass = compute_mass_properties(mesh, topology);
  const double volume = 4.0 / 3.0 * std::numbers::pi * radii.prod();
  EXPECT_NEAR(mass.volume, volume, 1e-4 * volume);
  EXPECT_LT(mass.center_of_mass.norm(), 1e-6);

  const Segmentation segmentation = segment(mesh, topology);
  ASSERT_EQ(segmentation.surfaces.size(), 1u);
  const Surface& s = segmentation.surfaces[0];
  EXPECT_EQ(s.type, SurfaceType::kEllipsoid);
  EXPECT_EQ(static_cast<int>(s.faces.size()), mesh.face_count());
  // radii are reported in decreasing order
  EXPECT_NEAR(s.radii()[0], 0.05, 0.05 * 0.01);
  EXPECT_NEAR(s.radii()[1], 0.04, 0.04 * 0.01);
  EXPECT_NEAR(s.radii()[2], 0.03, 0.03 * 0.01);
}
