// Issue 13 end to end on generated objects: the recessed-lid can is taken across its height on
// its rims (contacts from the mesh under the pads), an open cup by its rim across the wall
// (wall pairs), and the contact model switch.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "revolved.hpp"
#include "test_support.hpp"

using namespace quadgrasp;

namespace {

// Can of issue 13: 84 mm across (wider than the Franka's 80 mm), 34 mm high, lids recessed
// 3 mm inside 3 mm rims.
constexpr double kCanDiameter = 0.084, kCanHeight = 0.034, kRim = 0.003, kRecess = 0.003;
constexpr double kWidthTolerance = 5e-4;  // m: a ray cell and the mesh's flat rim faces
constexpr double kCanMass = 0.3;          // kg
constexpr double k_rim_radius() { return 0.5 * kCanDiameter - 0.5 * kRim; }

Plan plan_mesh(const TriangleMesh& mesh, double mass, ContactModel contacts,
               std::optional<SupportPlane> support = std::nullopt) {
  const Topology topology = compute_topology(mesh);
  const MassProperties props = compute_mass_properties(mesh, topology);
  PlanOptions options;
  options.mass = mass;
  options.screening.contacts = contacts;
  options.screening.support = support;
  return plan_grasps(mesh, topology, props, load_gripper("franka"), options);
}

}  // namespace

TEST(MeshContactsPlan, RecessedCanIsTakenAcrossItsHeightOnTheRims) {
  const TriangleMesh can =
      quadgrasp::testing::make_recessed_can(kCanDiameter, kCanHeight, kRim, kRecess);
  const Plan plan = plan_mesh(can, kCanMass, ContactModel::kMesh);
  ASSERT_GT(plan.feasible_count(), 0);
  int across_height = 0, rim_only = 0;
  for (const PlannedGrasp& g : plan.grasps) {
    if (!g.candidate.feasible()) continue;
    const Candidate& c = g.candidate;
    // Every feasible grasp closes along the can's axis (across it, 84 mm, does not fit).
    EXPECT_GT(std::abs(c.tcp.linear().col(0).z()), std::cos(0.01));
    EXPECT_NEAR(c.width, kCanHeight, kWidthTolerance);
    ASSERT_EQ(c.contacts.size(), 2u);
    for (const Contact& k : c.contacts) {
      const double r = k.position.head<2>().norm();
      EXPECT_GE(r, 0.5 * kCanDiameter - kRim - kWidthTolerance);  // on the rim, not the lid
      EXPECT_LE(r, 0.5 * kCanDiameter + kWidthTolerance);
      EXPECT_TRUE(std::abs(k.position.z()) < kWidthTolerance ||
                  std::abs(k.position.z() - kCanHeight) < kWidthTolerance);
    }
    ASSERT_TRUE(g.rating);
    bool on_rim_only = true;
    for (const RatedContact& rc : g.rating->contacts) {
      EXPECT_EQ(rc.pressure.model, PressureModel::kMesh);
      EXPECT_NEAR(rc.position.head<2>().norm(), k_rim_radius(), 0.5 * kRim + kWidthTolerance);
      // The force acts on the rim: where the pad carries it (the rubber compresses at most its
      // 3 mm, as deep as the lid lies, so the lid carries none).
      EXPECT_NEAR(rc.center_of_pressure.head<2>().norm(), k_rim_radius(),
                  0.5 * kRim + kWidthTolerance);
      on_rim_only = on_rim_only && rc.pressure.area < 0.5 * 0.02 * 0.018;
    }
    rim_only += on_rim_only ? 1 : 0;
    ++across_height;
  }
  EXPECT_GT(across_height, 0);
  // The pads carry the force on the rims alone, so each contact's area is the rim's strip
  // under the pad, below half the pad, also where a pad is crushed through its 3 mm of rubber
  // (exactly the lid's depth: the lid's cells then have zero compression and are no contact).
  EXPECT_EQ(rim_only, across_height);
}

TEST(MeshContactsPlan, RecessedCanWithFittedContactsHasNoGrasp) {
  // The paper's contacts aim the pads at the lid centres (28 mm), where the rims stop them.
  const TriangleMesh can =
      quadgrasp::testing::make_recessed_can(kCanDiameter, kCanHeight, kRim, kRecess);
  const Plan plan = plan_mesh(can, kCanMass, ContactModel::kFitted);
  for (const PlannedGrasp& g : plan.grasps)
    if (g.candidate.feasible()) {
      EXPECT_EQ(g.candidate.kind, CandidateKind::kAntipodal);
    }
}

TEST(MeshContactsPlan, OpenCupGetsARimGraspAcrossTheWall) {
  constexpr double kRadius = 0.04, kHeight = 0.09, kWall = 0.0025, kBase = 0.004;
  const TriangleMesh cup = quadgrasp::testing::make_open_cup(kRadius, kHeight, kWall, kBase);
  const Plan plan = plan_mesh(cup, 0.2, ContactModel::kMesh);
  const double step = 0.25 * std::atan(0.5);  // wall.hpp's tilt step, the Franka's mu 0.5
  int walls = 0, untilted = 0;
  const PlannedGrasp* best = nullptr;  // the first-ranked wall grasp (grasps are in rank order)
  for (const PlannedGrasp& g : plan.grasps) {
    const Candidate& c = g.candidate;
    if (c.kind != CandidateKind::kWall || !c.feasible()) continue;
    ++walls;
    if (best == nullptr) best = &g;
    // Closing along the wall's normal (radial), or tilted from it about the rim's tangent by
    // k quarters of the friction cone's half-angle (wall.hpp), |k| <= 3.
    const Eigen::Vector3d radial =
        Eigen::Vector3d(c.tcp.translation().x(), c.tcp.translation().y(), 0.0).normalized();
    const Eigen::Vector3d x = c.tcp.linear().col(0);
    EXPECT_NEAR(x.dot(Eigen::Vector3d::UnitZ().cross(radial)), 0.0, 1e-9);
    const double tilts = std::atan2(std::abs(x.z()), std::abs(x.dot(radial))) / step;
    EXPECT_NEAR(tilts, std::round(tilts), 1e-6);
    EXPECT_LE(std::round(tilts), 3.0);
    // The pad (18 mm high on the Franka) at most one pad's extent below the rim's level (the
    // rim, not the base: the cup's closed bottom end gets no wall postures); the TCP, midway
    // along a tilted closing line across the wall, up to its width times the tilt's sine lower.
    EXPECT_GE(c.tcp.translation().z(), kHeight - 1.5 * 0.018 - c.width * std::abs(x.z()) - 1e-9);
    if (std::round(tilts) != 0.0) continue;
    ++untilted;
    // Along the normal: a flat pad on the concave inner wall touches it at its two edges: the
    // opening is the wall plus the inner circle's sagitta over half the pad's side (10 mm).
    const double ri = kRadius - kWall;
    const double sagitta = ri - std::sqrt(ri * ri - 0.01 * 0.01);
    EXPECT_GE(c.width, kWall - kWidthTolerance);
    EXPECT_LE(c.width, kWall + sagitta + kWidthTolerance);
    // One pad inside, one outside: one contact on the inner wall (radius ri), one on the
    // outer (kRadius), within the width tolerance plus the inner sagitta.
    ASSERT_EQ(c.contacts.size(), 2u);
    std::array<double, 2> radii{c.contacts[0].position.head<2>().norm(),
                                c.contacts[1].position.head<2>().norm()};
    std::sort(radii.begin(), radii.end());
    EXPECT_NEAR(radii[0], ri, sagitta + kWidthTolerance);
    EXPECT_NEAR(radii[1], kRadius, kWidthTolerance);
    ASSERT_TRUE(g.rating);
    EXPECT_TRUE(g.rating->force_closure);
  }
  EXPECT_GT(untilted, 0);
  // The wall is parallel: the best wall grasp closes along its normal, untilted.
  ASSERT_NE(best, nullptr);
  EXPECT_NEAR(best->candidate.tcp.linear().col(0).z(), 0.0, 1e-9);
  ASSERT_TRUE(best->rating);
  EXPECT_TRUE(best->rating->force_closure);
}

// A flared cup: a conical wall 2.5 mm thick, 32 mm in radius at the base and 42 mm at the rim
// over 90 mm (the wall's normal 6.3 degrees below the horizontal), open at the top. Its fit is
// cone-like (a hyperboloid of two sheets), its wall pair tapered. The known answer: the
// first-ranked grasp closes across the wall along the wall's normal (tilted, wall.hpp's
// k = 0), as wide as the wall plus the inner circle's sagitta under the flat pad, one contact
// on each cone; closing horizontally, or tilted off the normal by the generator's steps, the
// pads meet the wall at their edges and the contacts leave the friction cones.
TEST(MeshContactsPlan, FlaredCupIsTakenAcrossTheWallAlongItsNormal) {
  constexpr double kBottom = 0.032, kTop = 0.042, kHeight = 0.09, kWall = 0.0025, kBase = 0.004;
  constexpr double kMass = 0.05;  // kg, a plastic cup
  const TriangleMesh cup =
      quadgrasp::testing::make_flared_cup(kBottom, kTop, kHeight, kWall, kBase);
  const Plan plan = plan_mesh(cup, kMass, ContactModel::kMesh);
  ASSERT_FALSE(plan.grasps.empty());
  const PlannedGrasp& first = plan.grasps.front();
  const Candidate& c = first.candidate;
  ASSERT_TRUE(c.feasible());
  ASSERT_EQ(c.kind, CandidateKind::kWall);
  ASSERT_TRUE(first.rating);
  EXPECT_TRUE(first.rating->force_closure);
  EXPECT_NE(first.rating->hold_class, HoldClass::kNone);
  // Along the wall's normal at the TCP's azimuth, within 0.5 degrees (the fit's normal).
  const double slope = (kTop - kBottom) / kHeight;
  const double taper = std::atan(slope);
  const Eigen::Vector3d radial =
      Eigen::Vector3d(c.tcp.translation().x(), c.tcp.translation().y(), 0.0).normalized();
  const Eigen::Vector3d normal =
      std::cos(taper) * radial - std::sin(taper) * Eigen::Vector3d::UnitZ();
  EXPECT_GT(std::abs(c.tcp.linear().col(0).dot(normal)), std::cos(0.5 * std::numbers::pi / 180.0));
  // One contact on each cone (perpendicular distance r - r(z) times cos(taper)), the inner
  // one within the sagitta of the inner circle over half the pad (10 mm); the width the wall
  // plus at most that sagitta.
  const double radial_wall = kWall * std::sqrt(1.0 + slope * slope);
  const auto outer_distance = [&](const Eigen::Vector3d& p) {
    return (p.head<2>().norm() - (kBottom + slope * p.z())) * std::cos(taper);
  };
  ASSERT_EQ(c.contacts.size(), 2u);
  std::array<double, 2> off{outer_distance(c.contacts[0].position),
                            outer_distance(c.contacts[1].position)};
  std::sort(off.begin(), off.end());  // inner (about -kWall) first
  const double ri = kTop - radial_wall;
  const double sagitta = ri - std::sqrt(ri * ri - 0.01 * 0.01);
  EXPECT_NEAR(off[1], 0.0, kWidthTolerance);
  EXPECT_NEAR(off[0], -kWall, sagitta + kWidthTolerance);
  EXPECT_GE(c.width, kWall - kWidthTolerance);
  EXPECT_LE(c.width, kWall + sagitta + kWidthTolerance);
}

TEST(MeshContactsPlan, StandingConeIsTakenAcrossItsSide) {
  // A cone 60 mm across its base and 80 mm high, standing on the table: its side is fitted by
  // no surface the paper's generators take (a cone is a degenerate quadric), and its normals
  // are 20.6 degrees off the horizontal, inside the Franka's friction cone (26.6 degrees) but
  // 41 degrees apart from each other across the cone, so only a closing line between the two
  // normals, near horizontal, pairs its sides (candidates/antipodal.hpp).
  constexpr double kRadius = 0.03, kHeight = 0.08;
  const TriangleMesh cone =
      quadgrasp::testing::make_revolved({{0.0, 0.0}, {kRadius, 0.0}, {0.0, kHeight}}, 96);
  const double mass = 1000.0 * std::numbers::pi * kRadius * kRadius * kHeight / 3.0;  // water
  const Plan plan = plan_mesh(cone, mass, ContactModel::kMesh, lowest_support(cone));
  ASSERT_FALSE(plan.grasps.empty());
  const PlannedGrasp& best = plan.grasps.front();
  ASSERT_TRUE(best.candidate.feasible());
  ASSERT_TRUE(best.rating);
  EXPECT_EQ(best.candidate.kind, CandidateKind::kAntipodal);
  EXPECT_EQ(best.rating->hold_class, HoldClass::kEveryOrientation);
  EXPECT_GE(best.rating->max_mass, mass);
  const Eigen::Vector3d x = best.candidate.tcp.linear().col(0);
  EXPECT_LT(std::abs(x.z()), std::sin(2.0 * std::numbers::pi / 96));  // about horizontal
  // Across the cone at the contacts' height: its diameter there. (A vertical flat pad meets
  // the sloping side first along the pad's lower edge, so the contacts lie below the TCP.)
  ASSERT_EQ(best.candidate.contacts.size(), 2u);
  const double z =
      0.5 * (best.candidate.contacts[0].position.z() + best.candidate.contacts[1].position.z());
  EXPECT_NEAR(best.candidate.width, 2.0 * kRadius * (1.0 - z / kHeight), 2e-3);
}
