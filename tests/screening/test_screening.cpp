#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>

#include "../candidates/hand_surfaces.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/screening/screen.hpp"

using namespace quadgrasp;

namespace {

const Eigen::Vector3d kBoxSize(0.05, 0.03, 0.09);

bool has_part(const Candidate& c, const std::string& part) {
  return std::find(c.colliding_parts.begin(), c.colliding_parts.end(), part) !=
         c.colliding_parts.end();
}

// The TCP at the box centre closing along y (the 30 mm side), approaching along -x (from the
// +x side): x = (0,1,0), z = (-1,0,0).
Eigen::Isometry3d across_the_30_mm_side() {
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitY();
  r.col(2) = -Eigen::Vector3d::UnitX();
  r.col(1) = r.col(2).cross(r.col(0));
  tcp.linear() = r;
  return tcp;
}

Candidate manual_candidate(const Eigen::Isometry3d& tcp, double width) {
  Candidate c;
  c.tcp = tcp;
  c.width = width;
  return c;
}

}  // namespace

TEST(Screening, BoxWidthsAgainstTheFrankaHand) {
  // The box: 50 x 30 x 90 mm. The 90 mm pair is too wide for the 80 mm Franka
  // stroke; the 50 and 30 mm pairs have realisable postures of that width (within 1 mm).
  const TriangleMesh box = make_box(kBoxSize, 4);
  const Gripper franka = load_gripper("franka");
  const std::vector<Candidate> all =
      plan_candidates(box, quadgrasp::testing::box_surfaces(box), franka);
  std::map<int, int> feasible_per_axis;
  std::map<int, int> total_per_axis;
  for (const Candidate& c : all) {
    const int axis = c.surfaces[0] / 2;
    ++total_per_axis[axis];
    EXPECT_TRUE(c.screened);
    if (axis == 2) {
      EXPECT_EQ(c.rejection, Rejection::kTooWide);
      continue;
    }
    if (c.feasible()) {
      ++feasible_per_axis[axis];
      EXPECT_NEAR(c.width, kBoxSize[axis], 1e-3);
      EXPECT_TRUE(c.colliding_parts.empty());
    } else {
      EXPECT_EQ(c.rejection, Rejection::kCollision);
      EXPECT_FALSE(c.colliding_parts.empty());
    }
  }
  EXPECT_EQ(total_per_axis[0], 16);
  EXPECT_EQ(total_per_axis[1], 16);
  EXPECT_EQ(total_per_axis[2], 16);
  EXPECT_GT(feasible_per_axis[0], 0);
  EXPECT_GT(feasible_per_axis[1], 0);
}

TEST(Screening, ApproachAlongTheLongSideCollidesWithThePalm) {
  // Grasping the 30 mm width at the centre of the 90 mm box, coming in along z: the palm's
  // front face is 45 mm behind the TCP (54 mm finger - 9 mm half pad) and the box reaches
  // 45 mm: with a longer box the palm must hit it, with a shorter one not.
  const Gripper franka = load_gripper("franka");
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.linear() << 0, -1, 0,  // columns: x = +y (closing), y = z x x = -x, z = +z (approach)
      1, 0, 0,               //
      0, 0, 1;
  const double reach = franka.finger_length - 0.5 * franka.pad_height;
  const TriangleMesh long_box = make_box(Eigen::Vector3d(0.05, 0.03, 2 * reach + 0.01), 4);
  const TriangleMesh short_box = make_box(Eigen::Vector3d(0.05, 0.03, 2 * reach - 0.01), 4);
  const Candidate hit =
      screen_candidate(manual_candidate(tcp, 0.03), build_collision_model(long_box), franka);
  EXPECT_EQ(hit.rejection, Rejection::kCollision);
  EXPECT_TRUE(has_part(hit, "palm"));
  EXPECT_FALSE(has_part(hit, "pad_left"));
  const Candidate free =
      screen_candidate(manual_candidate(tcp, 0.03), build_collision_model(short_box), franka);
  EXPECT_TRUE(free.feasible()) << to_string(free.rejection);
}

TEST(Screening, FingersThroughTheObjectAreACollision) {
  // Fingers closed to 20 mm at the centre of a 200 mm cube: pads and fingers lie entirely
  // inside the object (no triangle crossed: found by the inside test), the palm crosses
  // its surface (found by FCL).
  const Gripper franka = load_gripper("franka");
  const CollisionModel cube = build_collision_model(make_box(Eigen::Vector3d::Constant(0.2), 2));
  const Candidate c =
      screen_candidate(manual_candidate(Eigen::Isometry3d::Identity(), 0.02), cube, franka);
  EXPECT_EQ(c.rejection, Rejection::kCollision);
  for (const char* part : {"pad_left", "pad_right", "finger_left", "finger_right", "palm"}) {
    EXPECT_TRUE(has_part(c, part)) << part;
  }
}

// Without all_colliding_parts a collision of a part other than a pad stops the test at that
// part: the same rejection, one part listed; pads alone are listed as before.
TEST(Screening, OneCollidingPartIsEnoughWhenNotAllAreListed) {
  const Gripper franka = load_gripper("franka");
  ScreeningOptions one;
  one.all_colliding_parts = false;
  const CollisionModel cube = build_collision_model(make_box(Eigen::Vector3d::Constant(0.2), 2));
  const Candidate all =
      screen_candidate(manual_candidate(Eigen::Isometry3d::Identity(), 0.02), cube, franka);
  const Candidate first =
      screen_candidate(manual_candidate(Eigen::Isometry3d::Identity(), 0.02), cube, franka, one);
  EXPECT_EQ(first.rejection, all.rejection);
  ASSERT_EQ(first.colliding_parts.size(), 1u);
  EXPECT_EQ(first.colliding_parts[0].rfind("pad", 0), std::string::npos);
  EXPECT_TRUE(has_part(all, first.colliding_parts[0]));
  // The 30 mm side gripped at 27 mm: only the pads collide, both listed either way.
  ScreeningOptions fitted = one;
  fitted.contacts = ContactModel::kFitted;
  const CollisionModel box = build_collision_model(make_box(kBoxSize, 4));
  const Candidate pads =
      screen_candidate(manual_candidate(across_the_30_mm_side(), 0.027), box, franka, fitted);
  fitted.all_colliding_parts = true;
  EXPECT_EQ(pads.colliding_parts,
            screen_candidate(manual_candidate(across_the_30_mm_side(), 0.027), box, franka, fitted)
                .colliding_parts);
  EXPECT_EQ(pads.colliding_parts, (std::vector<std::string>{"pad_left", "pad_right"}));
}

TEST(Screening, PadsClosedOnlyHalfwayIntoTheGrippedFaceCollide) {
  // The 30 mm box side gripped as if it were 24 mm: the pads sink 3 mm into each face, far
  // beyond the soft-pad allowance.
  const Gripper franka = load_gripper("franka");
  const TriangleMesh box = make_box(kBoxSize, 4);
  const CollisionModel object = build_collision_model(box);
  const Eigen::Isometry3d tcp = across_the_30_mm_side();
  // The paper's contacts (on the fitted surfaces): the pads are placed at the width.
  ScreeningOptions fitted;
  fitted.contacts = ContactModel::kFitted;
  EXPECT_TRUE(screen_candidate(manual_candidate(tcp, 0.03), object, franka, fitted).feasible());
  const Candidate squeezed = screen_candidate(manual_candidate(tcp, 0.024), object, franka, fitted);
  EXPECT_EQ(squeezed.rejection, Rejection::kCollision);
  EXPECT_TRUE(has_part(squeezed, "pad_left"));
  EXPECT_TRUE(has_part(squeezed, "pad_right"));
  // Within the allowance (0.5 mm into each face) the pads may indent.
  EXPECT_TRUE(screen_candidate(manual_candidate(tcp, 0.029), object, franka, fitted).feasible());
  // Contacts from the mesh (the default): each pad closes onto the face under it, so the
  // squeezed posture opens to the box's 30 mm, centred on it.
  const MeshBvh box_bvh = build_mesh_bvh(box);
  const MeshUnderPads under = mesh_under_pads(box_bvh);
  const Candidate closed =
      screen_candidate(manual_candidate(tcp, 0.024), object, franka, {}, 0.0, &under);
  ASSERT_TRUE(closed.feasible()) << to_string(closed.rejection);
  EXPECT_NEAR(closed.width, 0.03, 1e-12);
  EXPECT_NEAR(closed.closing_width, 0.03, 1e-12);
  EXPECT_NEAR((closed.tcp.translation() - tcp.translation()).norm(), 0.0, 1e-12);
}

// The pads' first touches kept per prism (MeshUnderPads::touches) give the screening the same
// numbers as searching every pad on its own: postures about a box in both closing senses and
// with the approach reversed (their pads sweep the same prisms), screened with and without it.
TEST(Screening, SharedFirstTouchesChangeNoScreening) {
  const Gripper franka = load_gripper("franka");
  const TriangleMesh box = make_box(kBoxSize, 4);
  const CollisionModel object = build_collision_model(box);
  const MeshBvh bvh = build_mesh_bvh(box);
  const MeshUnderPads shared = mesh_under_pads(bvh);
  const MeshUnderPads alone{&bvh, nullptr};
  ASSERT_NE(shared.touches, nullptr);
  int closed = 0;
  for (int n = 0; n < 12; ++n) {
    Eigen::Isometry3d tcp = across_the_30_mm_side();
    tcp.translation() = Eigen::Vector3d(0.001 * n, -0.0005 * n, 0.003 * (n - 6));
    tcp.linear() =
        Eigen::AngleAxisd(0.05 * n, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()) * tcp.linear();
    for (int sense : {1, -1})
      for (int approach : {1, -1}) {
        // Closing sense: x and y reversed; approach reversed: y and z.
        Eigen::Isometry3d pose = tcp;
        pose.linear().col(0) *= sense;
        pose.linear().col(1) *= sense * approach;
        pose.linear().col(2) *= approach;
        const Candidate a =
            screen_candidate(manual_candidate(pose, 0.026), object, franka, {}, 0.0, &shared);
        const Candidate b =
            screen_candidate(manual_candidate(pose, 0.026), object, franka, {}, 0.0, &alone);
        EXPECT_EQ(a.rejection, b.rejection);
        EXPECT_EQ(a.width, b.width);
        EXPECT_EQ(a.closing_width, b.closing_width);
        EXPECT_TRUE(a.tcp.matrix() == b.tcp.matrix());
        closed += a.width != 0.026 ? 1 : 0;
      }
  }
  EXPECT_GT(closed, 24);  // the pads did close onto the box: not vacuous
}

TEST(Screening, PadsCloseUntilTheyTouchWithinTheSurfaceDeviation) {
  // The 30 mm side gripped at 27 mm: the pads sink 1.5 mm into each face, 0.5 mm beyond the
  // 1 mm allowance. A fitted surface that the mesh may stand out of by 1 mm lets the pads stop
  // where they touch: the collision-free opening is 30 - 2 x 1 mm = 28 mm (up to the 0.1 mm
  // search resolution); a deviation of 0.2 mm (widest 27.4 mm) is not enough.
  const Gripper franka = load_gripper("franka");
  const CollisionModel object = build_collision_model(make_box(kBoxSize, 4));
  const Eigen::Isometry3d tcp = across_the_30_mm_side();
  ScreeningOptions options;
  options.contacts = ContactModel::kFitted;  // the paper's contacts; the mesh's: above
  const Candidate rigid = screen_candidate(manual_candidate(tcp, 0.027), object, franka, options);
  EXPECT_EQ(rigid.rejection, Rejection::kCollision);
  EXPECT_DOUBLE_EQ(rigid.closing_width, 0.027);
  const Candidate touching =
      screen_candidate(manual_candidate(tcp, 0.027), object, franka, options, 0.001);
  ASSERT_TRUE(touching.feasible());
  EXPECT_DOUBLE_EQ(touching.width, 0.027);  // the contacts stay on the fitted faces
  EXPECT_GE(touching.closing_width, 0.028 - 1e-9);
  EXPECT_LE(touching.closing_width, 0.028 + options.touch_resolution + 1e-9);
  EXPECT_EQ(
      screen_candidate(manual_candidate(tcp, 0.027), object, franka, options, 0.0002).rejection,
      Rejection::kCollision);
  // A bump deeper than the 3 mm rubber is not a face contact: squeezed to 20 mm (5 mm a side),
  // any deviation leaves it a collision.
  EXPECT_EQ(screen_candidate(manual_candidate(tcp, 0.020), object, franka, options, 0.01).rejection,
            Rejection::kCollision);
  // Without pad collisions the closing width is the width.
  const Candidate free =
      screen_candidate(manual_candidate(tcp, 0.03), object, franka, options, 0.001);
  ASSERT_TRUE(free.feasible());
  EXPECT_DOUBLE_EQ(free.closing_width, 0.03);
}

TEST(Screening, OpeningRangeWithMargin) {
  Gripper g = load_gripper("generic");
  g.min_width = 0.04;
  g.max_width = 0.06;
  const CollisionModel nothing =
      build_collision_model(make_box(Eigen::Vector3d::Constant(0.01), 1));
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);  // away from the object
  ScreeningOptions options;
  options.width_margin = 0.002;
  EXPECT_EQ(screen_candidate(manual_candidate(far, 0.039), nothing, g, options).rejection,
            Rejection::kTooNarrow);
  EXPECT_TRUE(screen_candidate(manual_candidate(far, 0.040), nothing, g, options).feasible());
  EXPECT_TRUE(screen_candidate(manual_candidate(far, 0.0579), nothing, g, options).feasible());
  EXPECT_EQ(screen_candidate(manual_candidate(far, 0.0581), nothing, g, options).rejection,
            Rejection::kTooWide);
}

TEST(Screening, PairRejectionsAreKept) {
  Candidate c = manual_candidate(Eigen::Isometry3d::Identity(), 0.03);
  c.rejection = Rejection::kOffSurface;
  const CollisionModel cube = build_collision_model(make_box(Eigen::Vector3d::Constant(0.2), 1));
  const Candidate s = screen_candidate(c, cube, load_gripper("franka"));
  EXPECT_TRUE(s.screened);
  EXPECT_FALSE(s.feasible());
  EXPECT_EQ(s.rejection, Rejection::kOffSurface);
  EXPECT_TRUE(s.colliding_parts.empty());
}

TEST(Screening, HalfEllipsoidAndHalfCylinderPairsAreRealisable) {
  const Gripper franka = load_gripper("franka");
  const Eigen::Vector3d radii(0.04, 0.03, 0.025);
  const TriangleMesh dome = make_half_ellipsoid(radii, 48, 12);
  int feasible = 0;
  for (const Candidate& c :
       plan_candidates(dome, quadgrasp::testing::half_ellipsoid_surfaces(dome, radii), franka)) {
    if (c.kind == CandidateKind::kEllipsoidPlane && c.feasible()) ++feasible;
  }
  EXPECT_GT(feasible, 0);
  const TriangleMesh half = make_half_cylinder(0.03, 0.08, 32, 8);
  feasible = 0;
  for (const Candidate& c :
       plan_candidates(half, quadgrasp::testing::half_cylinder_surfaces(half, 0.03), franka)) {
    if (c.kind == CandidateKind::kCylinderPlane && c.feasible()) ++feasible;
  }
  EXPECT_GT(feasible, 0);
}
