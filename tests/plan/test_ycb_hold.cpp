// The first-ranked grasp holds the object's weight by the planner's own per-finger check, on
// shared YCB scans planned with their measured masses (masses.csv), where the causes were
// physical: a plane pair closed off its faces' normal (sugar box), surface grasps far from the
// centre of mass (mustard bottle, hammer). Skipped when ../shared is absent.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "plan_object.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "test_support.hpp"

using namespace quadgrasp;

namespace {

Plan plan_object(const quadgrasp::testing::Object& o, double mass) {
  PlanOptions options;
  options.mass = mass;
  return plan_grasps(o.mesh, o.topology, o.mass, load_gripper("franka"), options);
}

Plan plan_scan(const std::string& path, double mass) {
  return plan_object(quadgrasp::testing::make_object(load_mesh(path).mesh), mass);
}

// The first-ranked grasp's rating: feasible, holding the mass by the per-finger figures or by
// their lower bounds (rating.hpp: a class the bounds decide is the exact one).
void expect_first_holds(const Plan& plan, double mass) {
  ASSERT_FALSE(plan.grasps.empty());
  const PlannedGrasp& first = plan.grasps.front();
  ASSERT_TRUE(first.candidate.feasible());
  ASSERT_TRUE(first.rating);
  EXPECT_TRUE(first.rating->weight_exact ||
              first.rating->hold_class == first.rating->hold_class_bound);
  EXPECT_NE(first.rating->hold_class, HoldClass::kNone);
  const double held = first.rating->hold_class == HoldClass::kEveryOrientation
                          ? first.rating->max_mass
                          : first.rating->max_mass_approach_down;
  EXPECT_GE(held, mass);
}

}  // namespace

TEST(YcbHold, SugarBoxIsTakenAlongItsFacesNormal) {
  const std::string path = quadgrasp::testing::shared_mesh("ycb/004_sugar_box/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  constexpr double kMass = 0.514;
  const quadgrasp::testing::Object box = quadgrasp::testing::make_object(load_mesh(path).mesh);
  const Plan plan = plan_object(box, kMass);
  expect_first_holds(plan, kMass);
  const PlannedGrasp& first = plan.grasps.front();
  ASSERT_EQ(first.candidate.kind, CandidateKind::kPlanePlane);
  // The closing axis is the bisector of the normals of the two planes' own faces under the
  // pads (facing_normal over the pad's half-diagonal, faces within 10 deg of the fit: within
  // 0.1 deg), so both pads lie flat on their faces.
  const std::vector<Surface>& s = plan.segmentation.surfaces;
  const double radius = 0.5 * std::hypot(0.02, 0.018);  // the Franka's pads
  std::array<Eigen::Vector3d, 2> n;
  for (size_t i = 0; i < 2; ++i) {
    const Surface& plane = s[static_cast<size_t>(first.candidate.surfaces[i])];
    n[i] =
        facing_normal(box.mesh, plane.faces, plane.plane().normal, 10.0 * std::numbers::pi / 180.0,
                      first.candidate.contacts[i].position, radius);
  }
  const Eigen::Vector3d bisector = (n[1] - n[0]).normalized();
  const double along = std::abs(first.candidate.tcp.linear().col(0).dot(bisector));
  EXPECT_GT(along, std::cos(0.1 * std::numbers::pi / 180.0));
  // Each pad's contact covers most of the pad (the tilted pads touched an edge strip).
  for (const RatedContact& c : first.rating->contacts)
    EXPECT_GT(c.pressure.area, 0.5 * 0.02 * 0.018);
}

TEST(YcbHold, MustardBottleAndHammerAreTakenNearTheirCentresOfMass) {
  for (const auto& [name, mass] :
       {std::pair{"006_mustard_bottle", 0.603}, std::pair{"048_hammer", 0.665}}) {
    SCOPED_TRACE(name);
    const std::string path =
        quadgrasp::testing::shared_mesh(std::string("ycb/") + name + "/nontextured.stl");
    QUADGRASP_REQUIRE_SHARED(path);
    const Plan plan = plan_scan(path, mass);
    expect_first_holds(plan, mass);
    // Soft fingers resist the weight's torque about the grasp line by torsional friction,
    // 2 mu N e: with e at most the pad's half-diagonal (13.5 mm), m g d <= 2 x 0.5 x 20 N x
    // 13.5 mm bounds the line's distance d from the centre of mass (46 mm at 0.6 kg).
    const double bound = 2.0 * 0.5 * 20.0 * 0.0135 / (mass * 9.80665);
    EXPECT_LT(plan.grasps.front().rating->com_offset, bound);
  }
}

// The mug (83 mm across: wider than the Franka's 80 mm) by its rim, across the wall: a 1.3 mm
// wall under a lip that stands 5.4 mm out of it over the top 3.5 mm, which the outer finger
// cannot reach under. Closing level, every depth leaves the inner contact 28-39 degrees off
// the grasp line (mu = 0.5: 26.6); tilted about the rim's tangent (wall.hpp), the pads press
// within their friction cones (docs/executable-grasps.md).
TEST(YcbHold, MugIsTakenByItsRimAcrossTheWall) {
  const std::string path = quadgrasp::testing::shared_mesh("ycb/025_mug/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  constexpr double kMass = 0.118;
  const quadgrasp::testing::Object o = quadgrasp::testing::make_object(load_mesh(path).mesh);
  const Plan plan = plan_scan(path, kMass);
  expect_first_holds(plan, kMass);
  const PlannedGrasp& first = plan.grasps.front();
  const Candidate& c = first.candidate;
  ASSERT_EQ(c.kind, CandidateKind::kWall);
  ASSERT_TRUE(first.rating->force_closure);
  // The width is the wall's extent under the pads, from the mesh's vertices in the pads'
  // footprint (20 x 18 mm about the TCP, within 20 mm of it along the closing axis), within
  // 0.5 mm (the pads close on a ray grid and press the rubber in).
  const Eigen::Isometry3d to_tcp = c.tcp.inverse();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::Vector3d& v : o.mesh.vertices) {
    const Eigen::Vector3d q = to_tcp * v;
    if (std::abs(q.y()) > 0.010 || std::abs(q.z()) > 0.009 || std::abs(q.x()) > 0.02) continue;
    lo = std::min(lo, q.x());
    hi = std::max(hi, q.x());
  }
  EXPECT_NEAR(c.hand_opening(), hi - lo, 5e-4);
  EXPECT_LT(hi - lo, 0.010);  // the wall and its lip, not the mug
  // Both contacts on the wall: one on each of the wall pair's surfaces (outer, inner), their
  // centres of pressure the wall's extent apart along the closing axis (less the rubber's
  // indentation, at most its 3 mm each).
  ASSERT_EQ(first.rating->contacts.size(), 2u);
  const int s0 = first.rating->contacts[0].surface_id, s1 = first.rating->contacts[1].surface_id;
  EXPECT_TRUE((s0 == c.surfaces[0] && s1 == c.surfaces[1]) ||
              (s0 == c.surfaces[1] && s1 == c.surfaces[0]));
  const double across =
      (first.rating->contacts[1].center_of_pressure - first.rating->contacts[0].center_of_pressure)
          .dot(c.tcp.linear().col(0));
  EXPECT_LE(std::abs(across), hi - lo);
  EXPECT_GE(std::abs(across), hi - lo - 2.0 * 0.003);
}

// The bowl's centre of mass lies some 50 mm off any grasp on its rim, and the wall is 7 mm
// thick: across so thin a wall the fingers' tangential forces make a short couple, and the
// weight's moment about the pads' face axes is carried by each pad's centre of pressure moving
// within its contact region (rating.hpp, patch_moments). Point contacts hold a fraction of it.
TEST(YcbHold, BowlIsTakenByItsRimWithThePadsCarryingTheMoment) {
  const std::string path = quadgrasp::testing::shared_mesh("ycb/024_bowl/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  constexpr double kMass = 0.147;
  const Plan plan = plan_scan(path, kMass);
  expect_first_holds(plan, kMass);
  const PlannedGrasp& first = plan.grasps.front();
  ASSERT_EQ(first.candidate.kind, CandidateKind::kWall);
  EXPECT_LT(first.candidate.hand_opening(), 0.012);
  EXPECT_GT(first.rating->com_offset, 0.04);
  // The same contacts with point contacts' weight sets hold less than the bowl.
  RatingOptions point;
  point.patch_moments = false;
  point.exact_weight = true;
  const GraspRating p =
      rate_rated_contacts(first.rating->contacts, load_gripper("franka"), plan.center_of_mass,
                          plan.torque_scale, kMass, point, first.rating->approach);
  EXPECT_LT(std::max(p.max_mass, p.max_mass_approach_down), kMass);
}
