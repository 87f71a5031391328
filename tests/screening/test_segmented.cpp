// The whole stage on meshes segmented by segment(), analytic and real scans.
#include <gtest/gtest.h>

#include <map>

#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/screening/screen.hpp"
#include "quadgrasp/segmentation/segment.hpp"
#include "test_support.hpp"

using namespace quadgrasp;

namespace {

struct Planned {
  Segmentation segmentation;
  std::vector<Candidate> candidates;
};

Planned plan(const TriangleMesh& mesh, const std::string& gripper = "franka") {
  Planned p;
  p.segmentation = segment(mesh, compute_topology(mesh));
  p.candidates = plan_candidates(mesh, p.segmentation.surfaces, load_gripper(gripper));
  return p;
}

void expect_valid(const Candidate& c, const Gripper& g) {
  const Eigen::Matrix3d r = c.tcp.linear();
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-9);
  if (c.feasible()) {
    EXPECT_LE(c.width, g.max_width);
    EXPECT_GE(c.width, g.min_width);
    EXPECT_TRUE(c.colliding_parts.empty());
    EXPECT_EQ(c.contacts.size(), 2u);
  }
}

}  // namespace

TEST(Segmented, Box50x30x90PairsAcrossItsThreeWidths) {
  const Eigen::Vector3d size(0.05, 0.03, 0.09);
  const TriangleMesh box = make_box(size, 4);
  const Planned p = plan(box);
  ASSERT_EQ(p.segmentation.surfaces.size(), 6u);
  const Gripper franka = load_gripper("franka");
  std::map<int, int> postures, feasible;  // by the axis the closing line runs along
  for (const Candidate& c : p.candidates) {
    ASSERT_EQ(c.kind, CandidateKind::kPlanePlane);
    expect_valid(c, franka);
    int axis = 0;
    c.tcp.linear().col(0).cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(c.width, size[axis], 1e-3);
    ++postures[axis];
    if (axis == 2) {
      EXPECT_EQ(c.rejection, Rejection::kTooWide);  // 90 mm > 80 mm stroke
    }
    if (c.feasible()) ++feasible[axis];
  }
  EXPECT_EQ(postures[0], kPlanePlanePostures);
  EXPECT_EQ(postures[1], kPlanePlanePostures);
  EXPECT_EQ(postures[2], kPlanePlanePostures);
  EXPECT_GT(feasible[0], 0);
  EXPECT_GT(feasible[1], 0);
  EXPECT_EQ(feasible[2], 0);
}

TEST(Segmented, HalfEllipsoidPairAcrossTheDomeHeight) {
  const Eigen::Vector3d radii(0.04, 0.03, 0.025);
  const TriangleMesh mesh = make_half_ellipsoid(radii, 48, 12);
  const Planned p = plan(mesh);
  const Gripper franka = load_gripper("franka");
  int pair = 0, feasible = 0;
  for (const Candidate& c : p.candidates) {
    expect_valid(c, franka);
    if (c.kind != CandidateKind::kEllipsoidPlane) continue;
    ++pair;
    EXPECT_NEAR(std::abs(c.tcp.linear().col(0).z()), 1.0, 0.01);  // the base normal
    EXPECT_NEAR(c.width, radii.z(), 1e-3);
    feasible += c.feasible();
  }
  EXPECT_EQ(pair, kEllipsoidPlanePostures);
  EXPECT_GT(feasible, 0);
}

TEST(Segmented, HalfCylinderPairAcrossTheFlatSide) {
  const double radius = 0.03;
  const TriangleMesh mesh = make_half_cylinder(radius, 0.08, 32, 8);
  const Planned p = plan(mesh);
  const Gripper franka = load_gripper("franka");
  int pair = 0, feasible = 0;
  for (const Candidate& c : p.candidates) {
    expect_valid(c, franka);
    if (c.kind != CandidateKind::kCylinderPlane) continue;
    ++pair;
    EXPECT_NEAR(std::abs(c.tcp.linear().col(0).x()), 1.0, 0.01);  // the flat side's normal
    EXPECT_NEAR(c.width, radius, 1e-3);
    feasible += c.feasible();
  }
  EXPECT_EQ(pair, kCylinderPlanePostures);
  EXPECT_GT(feasible, 0);
}

TEST(Segmented, SoupCanIsGraspedAcrossItsSide) {
  // YCB 005 tomato soup can: a cylinder of radius ~33 mm and 101 mm tall. Across the side
  // (63-68 mm: the scan's side is not quite round) fits the 80 mm Franka stroke; cap to cap does
  // not.
  const LoadedMesh can = load_mesh(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl"));
  const Planned p = plan(can.mesh);
  const Gripper franka = load_gripper("franka");
  int side = 0;
  for (const Candidate& c : p.candidates) {
    expect_valid(c, franka);
    if (c.kind == CandidateKind::kPlanePlane) {
      EXPECT_EQ(c.rejection, Rejection::kTooWide);
    }
    if (c.kind == CandidateKind::kCylinder && c.feasible()) {
      ++side;
      EXPECT_GT(c.width, 0.063);
      EXPECT_LT(c.width, 0.068);
    }
  }
  EXPECT_GT(side, 0);
}

TEST(Segmented, FoamBrickPlanePairsAreRealisable) {
  // YCB 061 foam brick, 50 x 75 x 50 mm: plane pairs across the 50 mm sides are realisable,
  // at widths of 50 +- 2 mm (a soft scan).
  const std::string path = quadgrasp::testing::shared_mesh("ycb/061_foam_brick/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  const LoadedMesh brick = load_mesh(path);
  const Planned p = plan(brick.mesh);
  const Gripper franka = load_gripper("franka");
  int plane_pairs = 0;
  for (const Candidate& c : p.candidates) {
    expect_valid(c, franka);
    if (c.kind == CandidateKind::kPlanePlane && c.feasible() && c.width < 0.06) {
      ++plane_pairs;
      // The pads close onto the mesh: they stop where the scan stands out of the fitted
      // planes, at most each plane's max_error outside it.
      double deviation = 0.0;
      for (int id : c.surfaces)
        deviation += p.segmentation.surfaces[static_cast<size_t>(id)].max_error;
      EXPECT_GT(c.width, 0.05 - 0.002);
      EXPECT_LT(c.width, 0.05 + 0.002 + deviation);
    }
  }
  EXPECT_GT(plane_pairs, 0);
}
