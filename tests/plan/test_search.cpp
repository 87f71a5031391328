// The posture search, the support plane, the ranking by hold class and the near-duplicate
// suppression, end to end on generated shapes and the soup can.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "plan_object.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/geometry/collision_model.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/plan/search.hpp"
#include "quadgrasp/segmentation/segment.hpp"

using namespace quadgrasp;

namespace {

using quadgrasp::testing::make_object;
using quadgrasp::testing::Object;

Plan plan_with(const Object& o, const Gripper& g, bool search,
               std::optional<SupportPlane> support = std::nullopt) {
  PlanOptions options;
  if (!search) options = paper_method(options);
  options.screening.support = support;
  return plan_grasps(o.mesh, o.topology, o.mass, g, options);
}

// The 130 x 100 x 30 mm slab of issue 13, its thickness along z, centred at the origin.
const Eigen::Vector3d kSlab(0.13, 0.10, 0.03);

}  // namespace

TEST(PostureSearch, SlabIsGraspedAcrossItsThicknessNearAnEdge) {
  const Object slab = make_object(make_box(kSlab, 4));
  const Gripper franka = load_gripper("franka");
  // The paper's postures put the TCP at the broad faces' centre, 50 and 65 mm from the edges:
  // more than the finger's 54 mm minus half the pad, so the palm hits in all 16 across z.
  const Plan paper = plan_with(slab, franka, false);
  int across = 0;
  for (const PlannedGrasp& g : paper.grasps) {
    if (std::abs(g.candidate.width - kSlab.z()) > 1e-6) continue;
    ++across;
    EXPECT_EQ(g.candidate.rejection, Rejection::kCollision);
    EXPECT_NE(
        std::find(g.candidate.colliding_parts.begin(), g.candidate.colliding_parts.end(), "palm"),
        g.candidate.colliding_parts.end());
  }
  EXPECT_EQ(across, kPlanePlanePostures);
  EXPECT_EQ(paper.feasible_count(), 0);

  const Plan searched = plan_with(slab, franka, true);
  ASSERT_GT(searched.feasible_count(), 0);
  const double palm_reach = franka.finger_length - 0.5 * franka.pad_height;  // TCP to palm, m
  for (const PlannedGrasp& g : searched.grasps) {
    if (!g.candidate.feasible()) continue;
    const Candidate& c = g.candidate;
    EXPECT_EQ(c.placement, Placement::kSearched);
    EXPECT_NEAR(c.width, kSlab.z(), 1e-9);  // across the thickness
    EXPECT_NEAR(std::abs(c.tcp.linear().col(0).z()), 1.0, 1e-9);
    // The palm clears the edge it comes from: the TCP lies within the palm's reach of it,
    // and each pad keeps at least half its area on the face (TCP at most half a pad outside).
    const Eigen::Vector3d approach = c.tcp.linear().col(2);
    const Eigen::Vector3d tcp = c.tcp.translation();
    double reach_to_edge = std::numeric_limits<double>::infinity();
    for (int axis : {0, 1}) {
      if (std::abs(approach(axis)) < 1e-9) continue;
      const double edge = -std::copysign(0.5 * kSlab(axis), approach(axis));
      reach_to_edge = std::min(reach_to_edge, (tcp(axis) - edge) / approach(axis));
    }
    EXPECT_LT(reach_to_edge, palm_reach) << g.rank;
    for (int axis : {0, 1}) EXPECT_LE(std::abs(tcp(axis)), 0.5 * kSlab(axis) + 1e-9);
    ASSERT_TRUE(g.rating.has_value());
    for (const RatedContact& k : g.rating->contacts)
      EXPECT_NEAR(std::abs(k.position.z()), 0.5 * kSlab.z(), 1e-9);
  }
}

TEST(PostureSearch, SlabLyingOnItsBroadFaceOnASupportGetsNoGrasp) {
  const Object slab = make_object(make_box(kSlab, 4));
  const Gripper franka = load_gripper("franka");
  const SupportPlane table = lowest_support(slab.mesh);
  EXPECT_NEAR(table.offset, -0.5 * kSlab.z(), 1e-12);
  const Plan plan = plan_with(slab, franka, true, table);
  EXPECT_EQ(plan.feasible_count(), 0);
  std::map<Rejection, int> reasons;
  int surface_postures = 0;
  for (const PlannedGrasp& g : plan.grasps) {
    const Rejection r = g.candidate.rejection;
    EXPECT_TRUE(r == Rejection::kBelowSupport || r == Rejection::kTooWide) << to_string(r);
    // The antipodal generator's samples (nothing on the surfaces is feasible) fail the same way.
    if (g.candidate.kind == CandidateKind::kAntipodal) continue;
    ++surface_postures;
    ++reasons[r];
    if (g.candidate.rejection == Rejection::kBelowSupport) {
      EXPECT_NEAR(g.candidate.width, kSlab.z(), 1e-9);
      EXPECT_LT(g.candidate.support_clearance, 0.002);
    }
  }
  // 16 across the thickness (the lower finger would pass below the table), 32 across 100
  // and 130 mm (wider than the 80 mm opening).
  EXPECT_EQ(reasons[Rejection::kBelowSupport], 16);
  EXPECT_EQ(reasons[Rejection::kTooWide], 32);
  EXPECT_EQ(surface_postures, 48);
}

TEST(PostureSearch, SmallPartOnASupportIsTakenByTheUpperPartOfItsFaces) {
  // A 10 mm cube on the table: a pad centred on a face (5 mm up) puts the fingertip 4 mm
  // below the table, so the pads must rise until the fingertip clears it by 2 mm (TCP at
  // least 11 mm up). There they cover the face's upper part only: under half the pad's
  // 20 x 18 mm, but most of what a 10 mm face can fill (search.hpp), and that is admissible.
  constexpr double kSide = 0.01, kClearance = 0.002;
  TriangleMesh cube = make_box(Eigen::Vector3d::Constant(kSide), 2);
  for (Eigen::Vector3d& v : cube.vertices) v.z() += 0.5 * kSide;  // standing on z = 0
  const Object die = make_object(std::move(cube));
  const Gripper franka = load_gripper("franka");
  const Plan plan = plan_with(die, franka, true, lowest_support(die.mesh));
  ASSERT_GT(plan.feasible_count(), 0);
  const double lowest_tcp = kClearance + 0.5 * franka.pad_height;
  for (const PlannedGrasp& g : plan.grasps) {
    if (!g.candidate.feasible()) continue;
    const Candidate& c = g.candidate;
    EXPECT_EQ(c.kind, CandidateKind::kPlanePlane);
    EXPECT_NEAR(c.width, kSide, 1e-9);
    EXPECT_GE(c.support_clearance, kClearance);
    // The pads reach down over the die: the TCP no higher than the die's top plus half a pad.
    EXPECT_GE(c.tcp.translation().z(), lowest_tcp - 1e-9);
    EXPECT_LE(c.tcp.translation().z(), kSide + 0.5 * franka.pad_height);
    ASSERT_TRUE(g.rating.has_value());
    EXPECT_NE(g.rating->hold_class, HoldClass::kNone);
  }
}

TEST(PostureSearch, LyingRodIsTakenWithTheFingertipsAtTheClearance) {
  // A rod 8 mm across lying on the table (axis along x, centre 4 mm up), the Robotiq 2F-85
  // (30 mm pads): a pad tangent to the rod at its equator must have the contact on the pad
  // (TCP at most 15 mm above it, so at most 19 mm up) and the fingertip 2 mm above the table
  // (TCP at least 17 mm up): a band of 2 mm that the 11 mm grid steps over. A grid point that
  // would pass below the support by less than a step is raised to the clearance (search.hpp).
  constexpr double kRadius = 0.004, kLength = 0.15, kClearance = 0.002;
  TriangleMesh rod = make_elliptic_cylinder(kRadius, kRadius, kLength, 32, 8);
  for (Eigen::Vector3d& v : rod.vertices) v = Eigen::Vector3d(v.z(), v.y(), kRadius - v.x());
  const Object pencil = make_object(std::move(rod));
  const Gripper robotiq = load_gripper("robotiq_2f85");
  const Plan plan = plan_with(pencil, robotiq, true, lowest_support(pencil.mesh));
  ASSERT_GT(plan.feasible_count(), 0);
  int at_clearance = 0;
  for (const PlannedGrasp& g : plan.grasps) {
    if (!g.candidate.feasible()) continue;
    const Candidate& c = g.candidate;
    EXPECT_GE(c.support_clearance, kClearance);
    if (c.kind != CandidateKind::kCylinder) continue;
    // About straight down (the cylinder's postures face its 32 side faces), raised to the
    // clearance: above it by no more than the pads' closing changes the opening (um).
    if (c.tcp.linear().col(2).z() < -std::cos(5.0 * std::numbers::pi / 180.0) &&
        c.support_clearance - kClearance < 1e-5)
      ++at_clearance;
  }
  EXPECT_GT(at_clearance, 0);
}

// A wall's plane patch that took in faces off its plane (a rim's top, a rounded edge) leans:
// its fitted normal is tilted toward them, here by 1.2 degrees (a 3 mm rim on a 30 mm wall).
// Two pads closing along that lean press a 3 mm wall on opposite edges, their centres of
// pressure millimetres apart up the wall: outside the friction cones, no force closure. The
// search closes along the normal of the patch's own faces under the pads (facing_normal).
TEST(PostureSearch, ThinWallIsTakenAlongItsOwnFacesNormal) {
  const double t = 0.003;
  const Object wall = make_object(make_box(Eigen::Vector3d(0.12, t, 0.03), 8));
  const Gripper franka = load_gripper("franka");
  Segmentation segmentation = segment(wall.mesh, wall.topology, SegmentationOptions{});
  const double lean = 1.2 * std::numbers::pi / 180.0;
  int leaned = 0;
  for (Surface& s : segmentation.surfaces) {
    if (s.type != SurfaceType::kPlane || std::abs(s.plane().normal.y()) < 0.99) continue;
    PlanePart& plane = std::get<PlanePart>(s.part);
    // Turned about x, the two broad faces' normals toward each other's +z end.
    plane.normal =
        Eigen::AngleAxisd(plane.normal.y() > 0 ? lean : -lean, Eigen::Vector3d::UnitX()) *
        plane.normal;
    ++leaned;
  }
  ASSERT_EQ(leaned, 2);
  const std::vector<Surface>& surfaces = segmentation.surfaces;
  const MeshBvh bvh = build_mesh_bvh(wall.mesh);
  const CollisionModel collision = build_collision_model(bvh);
  CandidateOptions candidate_options;
  candidate_options.pad_width = franka.pad_width;
  candidate_options.pad_height = franka.pad_height;
  candidate_options.friction = franka.friction;
  const ScreeningOptions screening;
  const PostureSearch search(wall.mesh, surfaces, collision, franka, screening,
                             PostureSearchOptions{}, wall.mass.center_of_mass);
  int across = 0;
  for (const Candidate& seed : generate_candidates(bvh, surfaces, candidate_options)) {
    if (seed.kind != CandidateKind::kPlanePlane || seed.rejection != Rejection::kNone) continue;
    if (std::abs(seed.tcp.linear().col(0).y()) < 0.99) continue;  // not across the wall
    ++across;
    const SearchTrial trial = search.screen_seed(seed);
    const Eigen::Vector3d closing = trial.seed.tcp.linear().col(0);
    EXPECT_GT(std::abs(closing.y()), std::cos(1e-6)) << closing.transpose();
    EXPECT_NEAR(trial.seed.width, t, 1e-5);  // between the leaning fits, along that line
  }
  EXPECT_GT(across, 0);
}

TEST(PostureSearch, SupportClearanceIsTheLowestGripperCorner) {
  const Gripper franka = load_gripper("franka");
  // Approach straight down (TCP z = -world z) at height 0.05 above the plane z = 0: the
  // lowest gripper corner is the fingertip, pad_height / 2 below the TCP.
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  tcp.translation() = Eigen::Vector3d(0, 0, 0.05);
  const double clearance = support_clearance(franka, tcp, 0.03, SupportPlane{});
  EXPECT_NEAR(clearance, 0.05 - 0.5 * franka.pad_height, 1e-12);
}

TEST(PostureSearch, PaperPosturesReproduceTheGeneratorAndScreening) {
  const Object bottle = make_object(make_flattened_bottle());
  const Gripper franka = load_gripper("franka");
  const Plan plan = plan_with(bottle, franka, false);
  // The paper's generators and screening alone (the stage as it stands without the search).
  const PlanOptions paper = paper_method({});
  CandidateOptions generators = paper.candidates;
  generators.pad_width = franka.pad_width;
  generators.pad_height = franka.pad_height;
  const std::vector<Candidate> today =
      plan_candidates(bottle.mesh, plan.segmentation.surfaces, franka, generators, paper.screening);
  ASSERT_EQ(plan.grasps.size(), today.size());
  for (const PlannedGrasp& g : plan.grasps) {
    ASSERT_GE(g.seed, 0);
    const Candidate& a = g.candidate;
    const Candidate& b = today[static_cast<size_t>(g.seed)];
    EXPECT_EQ(a.placement, Placement::kPaper);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.surfaces, b.surfaces);
    EXPECT_EQ(a.tcp.matrix(), b.tcp.matrix());
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.closing_width, b.closing_width);
    EXPECT_EQ(a.rejection, b.rejection);
    EXPECT_EQ(a.colliding_parts, b.colliding_parts);
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (size_t i = 0; i < a.contacts.size(); ++i) {
      EXPECT_EQ(a.contacts[i].surface, b.contacts[i].surface);
      EXPECT_EQ(a.contacts[i].position, b.contacts[i].position);
    }
  }
}

TEST(PlanRanking, DistinctGraspsComeFirstByHoldClassThenScore) {
  const Object bottle = make_object(make_flattened_bottle());
  const Gripper franka = load_gripper("franka");
  const Plan plan = plan_with(bottle, franka, true);
  const PlanOptions defaults;
  ASSERT_GT(plan.distinct_count(), 5);
  int alternatives = 0;
  for (size_t i = 0; i < plan.grasps.size(); ++i) {
    const PlannedGrasp& g = plan.grasps[i];
    EXPECT_EQ(g.rank, static_cast<int>(i) + 1);
    if (static_cast<int>(i) < plan.distinct_count()) {
      ASSERT_TRUE(g.distinct());
      alternatives += g.alternatives;
      if (i > 0) {
        const GraspRating& a = *plan.grasps[i - 1].rating;
        const GraspRating& b = *g.rating;
        EXPECT_LE(static_cast<int>(a.hold_class), static_cast<int>(b.hold_class));
        if (a.hold_class == b.hold_class) {
          EXPECT_GE(a.score, b.score);
        }
      }
      // Pairwise distinct by the suppression rule.
      for (size_t k = 0; k < i; ++k) {
        const Candidate& p = plan.grasps[k].candidate;
        const double d = (p.tcp.translation() - g.candidate.tcp.translation()).norm();
        const double angle = std::acos(
            std::clamp(p.tcp.linear().col(2).dot(g.candidate.tcp.linear().col(2)), -1.0, 1.0));
        EXPECT_TRUE(d > defaults.duplicate_distance || angle > defaults.duplicate_angle)
            << g.rank << " vs " << plan.grasps[k].rank;
      }
    } else if (g.candidate.feasible()) {
      EXPECT_GT(g.duplicate_of, 0);
      EXPECT_LT(g.duplicate_of, g.rank);
    }
  }
  EXPECT_EQ(alternatives, plan.feasible_count() - plan.distinct_count());
  // The bottle (0.3 kg of water-density plastic) is light for a 20 N grip: the best grasp
  // holds it in every orientation.
  EXPECT_EQ(plan.grasps.front().rating->hold_class, HoldClass::kEveryOrientation);
}

TEST(PlanRanking, SoupCanTopFiveAreDistinctAndHoldItsRealMass) {
  const LoadedMesh loaded =
      load_mesh(std::string(QUADGRASP_TEST_DATA_DIR) + "/ycb/005_tomato_soup_can.stl");
  const Object can = make_object(loaded.mesh);
  PlanOptions options;
  options.mass = 0.349;  // YCB's measured mass (masses.csv)
  const Plan plan = plan_grasps(can.mesh, can.topology, can.mass, load_gripper("franka"), options);
  ASSERT_GE(plan.distinct_count(), 5);
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < i; ++k) {
      const Candidate& a = plan.grasps[static_cast<size_t>(i)].candidate;
      const Candidate& b = plan.grasps[static_cast<size_t>(k)].candidate;
      const double d = (a.tcp.translation() - b.tcp.translation()).norm();
      const double angle =
          std::acos(std::clamp(a.tcp.linear().col(2).dot(b.tcp.linear().col(2)), -1.0, 1.0));
      EXPECT_TRUE(d > options.duplicate_distance || angle > options.duplicate_angle) << i << k;
    }
  const GraspRating& best = *plan.grasps.front().rating;
  EXPECT_EQ(best.hold_class, HoldClass::kEveryOrientation);
  EXPECT_GE(best.max_mass, 0.349);
}
