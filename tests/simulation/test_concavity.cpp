// Where MuJoCo's convex-hull collision can be trusted: hull volume, the pad-region rule and
// the distance to the mesh, on meshes with known answers.
#include <gtest/gtest.h>

#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/simulation/concavity.hpp"

using namespace quadgrasp;

namespace {

// Two 2 x 5 x 5 cm boxes at x = +-0.03 as one mesh: the hull (8 x 5 x 5 cm) bridges the
// 4 cm gap between them, twice the solid's volume.
TriangleMesh two_blocks() {
  TriangleMesh mesh;
  for (double x : {-0.03, 0.03}) {
    TriangleMesh block = make_box({0.02, 0.05, 0.05}, 2);
    const int offset = mesh.vertex_count();
    for (const Eigen::Vector3d& v : block.vertices)
      mesh.vertices.push_back(v + Eigen::Vector3d(x, 0, 0));
    for (const Eigen::Vector3i& f : block.faces)
      mesh.faces.push_back(f + Eigen::Vector3i::Constant(offset));
  }
  return mesh;
}

// Top-down, closing along Y, at X = x: the pads (2 cm along X) press the y = +-0.025 faces.
Eigen::Isometry3d across_y_at(double x) {
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.linear() << 0, 1, 0, 1, 0, 0, 0, 0, -1;  // columns: x = Y, y = X, z = -Z
  tcp.translation() = Eigen::Vector3d(x, 0, 0.01);
  return tcp;
}

}  // namespace

TEST(Concavity, HullVolumeOfConvexAndConcaveSolids) {
  const TriangleMesh box = make_box({0.05, 0.03, 0.09}, 3);
  const ConvexityAnalysis b = analyse_convexity(box, enclosed_volume(box));
  EXPECT_NEAR(b.hull_volume, 0.05 * 0.03 * 0.09, 1e-12);
  EXPECT_FALSE(b.concave);
  EXPECT_EQ(b.hull_planes.size(), 12u);  // Qt: two triangles per box face

  const TriangleMesh blocks = two_blocks();
  const ConvexityAnalysis c = analyse_convexity(blocks, enclosed_volume(blocks));
  EXPECT_NEAR(c.hull_volume, 0.08 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(c.volume_ratio, 2.0, 1e-9);
  EXPECT_TRUE(c.concave);
}

TEST(Concavity, PadsOnTheHullBridgeAreRejectedAndOnTheSolidAccepted) {
  const TriangleMesh blocks = two_blocks();
  const ConvexityAnalysis hull = analyse_convexity(blocks, enclosed_volume(blocks));
  const MeshBvh surface = build_mesh_bvh(blocks);
  const Gripper gripper;  // 2 x 2 cm pads
  const double opening = 0.07, depth = 0.003, tolerance = 0.0015;
  const HullAgreement gap =
      pad_region_on_hull(surface, hull, gripper, across_y_at(0.0), opening, depth, tolerance);
  EXPECT_FALSE(gap.agrees);
  EXPECT_EQ(gap.reason.rfind("concave", 0), 0u) << gap.reason;
  const HullAgreement solid =
      pad_region_on_hull(surface, hull, gripper, across_y_at(0.03), opening, depth, tolerance);
  EXPECT_TRUE(solid.agrees) << solid.reason;
  EXPECT_LT(solid.worst_gap, 1e-9);
  // Half a pad over the gap: some pressed rays meet no mesh.
  EXPECT_FALSE(
      pad_region_on_hull(surface, hull, gripper, across_y_at(0.02), opening, depth, tolerance)
          .agrees);
  // A pad that starts inside the hull.
  EXPECT_FALSE(
      pad_region_on_hull(surface, hull, gripper, across_y_at(0.03), 0.03, depth, tolerance).agrees);
}

TEST(Concavity, DistanceToMesh) {
  const MeshBvh box = build_mesh_bvh(make_box({0.04, 0.04, 0.04}, 2));
  EXPECT_NEAR(distance_to_mesh(box, Eigen::Vector3d{0.0, 0.0, 0.05}), 0.03, 1e-12);  // above a face
  EXPECT_NEAR(distance_to_mesh(box, Eigen::Vector3d{0.03, 0.03, 0.0}), std::sqrt(2.0) * 0.01,
              1e-12);                                                               // off an edge
  EXPECT_NEAR(distance_to_mesh(box, Eigen::Vector3d{0.0, 0.0, 0.0}), 0.02, 1e-12);  // inside
  EXPECT_NEAR(distance_to_mesh(box, Eigen::Vector3d{0.01, -0.005, 0.02}), 0.0,
              1e-12);  // on the surface
}
