// plan_grasps end to end on generated shapes and the soup can: ranking sanity, determinism,
// the plan's constants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>

#include "plan_object.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/plan_json.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "test_support.hpp"

using namespace quadgrasp;

namespace {

Gripper test_gripper() {
  Gripper g;
  g.name = "test";
  g.min_width = 0.0;
  g.max_width = 0.1;
  g.pad_width = 0.02;
  g.pad_height = 0.02;
  g.finger_length = 0.05;
  g.finger_thickness = 0.01;
  g.palm_size = Eigen::Vector3d(0.15, 0.05, 0.05);
  g.tcp_offset = 0.1;
  return g;
}

using quadgrasp::testing::make_object;
using quadgrasp::testing::Object;

// A box of size (x, y, z) whose four edges parallel to z are rounded with radius r (a rounded
// rectangle extruded along z, flat caps): flat sides, quarter-cylinder edges.
TriangleMesh rounded_box(double x, double y, double z, double r, int arc = 12, int rings = 8) {
  std::vector<Eigen::Vector2d> outline;
  const double cx = 0.5 * x - r, cy = 0.5 * y - r;
  const Eigen::Vector2d corners[4] = {{cx, cy}, {-cx, cy}, {-cx, -cy}, {cx, -cy}};
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k <= arc; ++k) {
      const double t = 0.5 * std::numbers::pi * (c + static_cast<double>(k) / arc);
      outline.push_back(corners[c] + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
  }
  // Subdivide the straight sides so the flats have faces of their own size.
  std::vector<Eigen::Vector2d> ring;
  for (size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector2d a = outline[i], b = outline[(i + 1) % outline.size()];
    const int pieces =
        (b - a).norm() > 2 * r * std::sin(std::numbers::pi / (4 * arc)) + 1e-9 ? 6 : 1;
    for (int p = 0; p < pieces; ++p)
      ring.push_back(a + (b - a) * (static_cast<double>(p) / pieces));
  }
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  const int n = static_cast<int>(ring.size());
  for (int k = 0; k <= rings; ++k)
    for (const Eigen::Vector2d& p : ring) v.emplace_back(p.x(), p.y(), -0.5 * z + z * k / rings);
  for (int k = 0; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      const int a = k * n + i, b = k * n + (i + 1) % n, c = a + n, d = b + n;
      f.emplace_back(a, b, d);
      f.emplace_back(a, d, c);
    }
  const int bottom = static_cast<int>(v.size());
  v.emplace_back(0, 0, -0.5 * z);
  const int top = static_cast<int>(v.size());
  v.emplace_back(0, 0, 0.5 * z);
  for (int i = 0; i < n; ++i) {
    f.emplace_back(bottom, (i + 1) % n, i);
    f.emplace_back(top, rings * n + i, rings * n + (i + 1) % n);
  }
  LoadReport report;
  return clean_mesh(v, f, true, report);
}

const Surface* find_plane(const Plan& plan, const Eigen::Vector3d& normal) {
  for (const Surface& s : plan.segmentation.surfaces)
    if (s.type == SurfaceType::kPlane && s.plane().normal.dot(normal) > 0.999) return &s;
  return nullptr;
}

Eigen::Isometry3d tcp_for(const Eigen::Vector3d& closing, const Eigen::Vector3d& approach,
                          const Eigen::Vector3d& at) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = closing.normalized();
  t.linear().col(2) = approach.normalized();
  t.linear().col(1) = t.linear().col(2).cross(t.linear().col(0));
  t.translation() = at;
  return t;
}

}  // namespace

TEST(Plan, BoxGraspsAreRankedAndCarryTheirRating) {
  const Object box = make_object(make_box({0.04, 0.06, 0.08}, 4));
  const Gripper g = test_gripper();
  const Plan plan = plan_grasps(box.mesh, box.topology, box.mass, g);
  ASSERT_GT(plan.feasible_count(), 0);
  EXPECT_NEAR(plan.mass, 1000 * 0.04 * 0.06 * 0.08, 1e-9);
  EXPECT_NEAR(plan.torque_scale, 0.5 * std::sqrt(0.04 * 0.04 + 0.06 * 0.06 + 0.08 * 0.08), 1e-9);
  EXPECT_EQ(plan.friction, g.friction);
  // Distinct grasps first (by hold class, then score), then near-duplicates, then rejected.
  double previous = 2.0;
  bool seen_infeasible = false;
  for (size_t i = 0; i < plan.grasps.size(); ++i) {
    const PlannedGrasp& pg = plan.grasps[i];
    EXPECT_EQ(pg.rank, static_cast<int>(i) + 1);
    if (!pg.candidate.feasible()) {
      seen_infeasible = true;
      EXPECT_FALSE(pg.rating.has_value());
      continue;
    }
    EXPECT_FALSE(seen_infeasible) << "feasible grasps come first";
    ASSERT_TRUE(pg.rating.has_value());
    if (static_cast<int>(i) < plan.distinct_count()) {
      EXPECT_TRUE(pg.distinct());
      // A 0.19 kg box in a 20 N grip: every distinct grasp holds it in every orientation.
      EXPECT_EQ(pg.rating->hold_class, HoldClass::kEveryOrientation);
      EXPECT_LE(pg.score(), previous);
      previous = pg.score();
    } else {
      EXPECT_GT(pg.duplicate_of, 0);
    }
  }
  // The best grasp of a box is across two opposite faces with uniform pressure: the width is
  // one of the box's sides, the contacts lie on the faces at +-width/2 along the closing
  // axis, and each pad lies wholly on its face (the whole pad area carries the pressure).
  const PlannedGrasp& best = plan.grasps.front();
  EXPECT_EQ(best.candidate.kind, CandidateKind::kPlanePlane);
  const Eigen::Vector3d sides(0.04, 0.06, 0.08);
  const Eigen::Vector3d closing = best.candidate.tcp.linear().col(0);
  Eigen::Index axis = 0;
  closing.cwiseAbs().maxCoeff(&axis);
  EXPECT_NEAR(std::abs(closing(axis)), 1.0, 1e-9);
  EXPECT_NEAR(best.candidate.width, sides(axis), 1e-9);
  for (const RatedContact& c : best.rating->contacts) {
    EXPECT_EQ(c.pressure.model, PressureModel::kUniform);
    EXPECT_NEAR(std::abs(c.position(axis)), 0.5 * sides(axis), 1e-9);
    EXPECT_NEAR(std::abs(c.normal(axis)), 1.0, 1e-9);
    EXPECT_NEAR(c.pressure.area, g.pad_width * g.pad_height, 1e-12);
  }
  EXPECT_TRUE(best.rating->holds_weight);
  // Postures of one pair share contacts: far fewer wrench spaces than rated postures.
  EXPECT_LT(plan.pairs_rated, static_cast<size_t>(plan.feasible_count()));
}

TEST(Plan, CentredBoxGraspBeatsOneFarOffTheCentreOfMass) {
  const Object box = make_object(make_box({0.04, 0.06, 0.12}, 6));
  const Gripper g = test_gripper();
  const Plan plan = plan_grasps(box.mesh, box.topology, box.mass, g);
  const Surface* left = find_plane(plan, -Eigen::Vector3d::UnitX());
  const Surface* right = find_plane(plan, Eigen::Vector3d::UnitX());
  ASSERT_TRUE(left && right);
  auto rate_at = [&](double z) {
    const std::array<GraspContact, 2> c{
        GraspContact{left, {-0.02, 0, z}, -Eigen::Vector3d::UnitX()},
        GraspContact{right, {0.02, 0, z}, Eigen::Vector3d::UnitX()}};
    return rate_grasp(
        c,
        pad_frames(g, tcp_for(Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), {0, 0, z}),
                   0.04),
        g, plan.center_of_mass, plan.torque_scale, plan.mass);
  };
  const GraspRating centred = rate_at(0.0), off = rate_at(0.045);
  EXPECT_GT(centred.score, off.score);
  EXPECT_NEAR(off.com_offset, 0.045, 1e-6);
}

TEST(Plan, NarrowWidthOfARoundedBoxBeatsAGraspOntoItsEdges) {
  // 40 x 70 x 100 mm, edges rounded with 8 mm: across the 40 mm width the pads lie flat;
  // across two diagonally opposite rounded edges they touch a narrow strip.
  const double r = 0.008;
  const Object obj = make_object(rounded_box(0.04, 0.07, 0.1, r));
  ASSERT_TRUE(obj.topology.watertight());
  Gripper g = test_gripper();
  PlanOptions options;
  options.segmentation.tolerance = 0.0003;  // fine enough to tell the rounded edges apart
  const Plan plan = plan_grasps(obj.mesh, obj.topology, obj.mass, g, options);
  ASSERT_GT(plan.feasible_count(), 0);
  const Surface* left = find_plane(plan, -Eigen::Vector3d::UnitX());
  const Surface* right = find_plane(plan, Eigen::Vector3d::UnitX());
  ASSERT_TRUE(left && right);
  // The edge grasp: contacts on the rounded edges at 45 degrees, across the diagonal.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d corner(0.02 - r, 0.035 - r, 0.0);
  const Eigen::Vector3d p1 = corner + r * n, p0 = -p1;
  const Surface* edge0 = nullptr;
  const Surface* edge1 = nullptr;
  for (const Surface& s : plan.segmentation.surfaces) {
    if (s.type != SurfaceType::kEllipticCylinder) continue;
    if ((s.center - corner).head<2>().norm() < 0.004) edge1 = &s;
    if ((s.center + corner).head<2>().norm() < 0.004) edge0 = &s;
  }
  if (!(edge0 && edge1)) {
    for (const Surface& s : plan.segmentation.surfaces)
      std::cerr << s.id << " " << to_string(s.type) << " centre " << s.center.transpose()
                << " radii " << s.radii().transpose() << " faces " << s.faces.size() << "\n";
  }
  ASSERT_TRUE(edge0 && edge1) << "the segmentation finds the rounded edges as cylinders";
  EXPECT_NEAR(edge0->radii().x(), r, 0.1 * r);
  const double width = (p1 - p0).norm();
  const GraspRating edge = rate_grasp(
      {GraspContact{edge0, p0, -n}, GraspContact{edge1, p1, n}},
      pad_frames(g, tcp_for(n, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()), width), g,
      plan.center_of_mass, plan.torque_scale, plan.mass);
  EXPECT_EQ(edge.contacts[0].pressure.model, PressureModel::kParabolicCylinder);
  // The plan's best grasp across the narrow width (plane-plane across x).
  const PlannedGrasp* narrow = nullptr;
  for (const PlannedGrasp& pg : plan.grasps)
    if (pg.rating && pg.candidate.kind == CandidateKind::kPlanePlane &&
        std::abs(pg.candidate.width - 0.04) < 1e-3) {
      narrow = &pg;
      break;
    }
  ASSERT_NE(narrow, nullptr);
  EXPECT_GT(narrow->score(), edge.score);
  EXPECT_GT(narrow->rating->contacts[0].pressure.torsion_radius,
            edge.contacts[0].pressure.torsion_radius);
}

TEST(Plan, JsonIsDeterministicApartFromTiming) {
  const Object box = make_object(make_box({0.04, 0.05, 0.07}, 3));
  const Gripper g = test_gripper();
  LoadedMesh loaded{box.mesh, {}, {}};
  const MeshReport report = describe_mesh(loaded, box.topology);
  auto json_of = [&]() {
    Plan p = plan_grasps(box.mesh, box.topology, box.mass, g);
    p.timing = PlanTiming{};
    return dump_json(to_json(p, report, g));
  };
  const std::string a = json_of(), b = json_of();
  EXPECT_EQ(a, b);
  const nlohmann::json j = nlohmann::json::parse(a);
  ASSERT_FALSE(j["grasps"].empty());
  const nlohmann::json& best = j["grasps"][0];
  for (const char* key :
       {"rank", "kind", "surfaces", "score", "epsilon", "feasible", "rejection", "width",
        "closing_width", "tcp", "contacts", "holds_weight", "max_com_offset"})
    EXPECT_TRUE(best.contains(key)) << key;
  // An exact box: the pads touch at the fitted width.
  for (const nlohmann::json& grasp : j["grasps"]) {
    if (grasp["feasible"].get<bool>()) {
      EXPECT_DOUBLE_EQ(grasp["closing_width"].get<double>(), grasp["width"].get<double>());
    }
  }
  for (const char* key : {"surface", "position", "normal", "pressure", "torsion_radius", "area"})
    EXPECT_TRUE(best["contacts"][0].contains(key)) << key;
  for (const char* key : {"friction", "torque_scale", "center_of_mass", "limit_surface_samples",
                          "timing", "surfaces", "gripper", "mesh"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["limit_surface_samples"], 8);
}

TEST(Plan, SoupCanIsGraspedAroundItsSideNotAcrossItsRecessedCaps) {
  const LoadedMesh can = load_mesh(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl"));
  const Object obj = make_object(can.mesh);
  Gripper g = test_gripper();
  g.max_width = 0.12;  // wide enough for the can's 101.9 mm height (z) as well as its 67.9 mm
  // The paper's method: contacts on the fitted lids.
  const Plan plan = plan_grasps(obj.mesh, obj.topology, obj.mass, g, paper_method({}));
  // The caps: the two planes facing +z and -z (within 1 degree).
  const double one_degree = std::cos(std::numbers::pi / 180.0);
  int top = -1, bottom = -1;
  for (const Surface& s : plan.segmentation.surfaces) {
    if (s.type != SurfaceType::kPlane) continue;
    if (s.plane().normal.z() > one_degree) top = s.id;
    if (s.plane().normal.z() < -one_degree) bottom = s.id;
  }
  ASSERT_GE(top, 0);
  ASSERT_GE(bottom, 0);
  // The lids sit below the rims (a can's seams stand a few mm proud): the postures across
  // them close along the axis to less than the height (the bounding box's z extent), and the
  // fingers meet the rims, so every one of them is a collision.
  const double height = bounding_box(obj.mesh).size().z();
  constexpr double kMaxRecess = 0.008;  // m per lid: well above a can's 3-6 mm
  int across_caps = 0;
  for (const PlannedGrasp& p : plan.grasps) {
    const Candidate& c = p.candidate;
    if (c.kind != CandidateKind::kPlanePlane) continue;
    EXPECT_TRUE((c.surfaces[0] == top && c.surfaces[1] == bottom) ||
                (c.surfaces[0] == bottom && c.surfaces[1] == top));
    ++across_caps;
    EXPECT_LT(c.width, height);
    EXPECT_GT(c.width, height - 2.0 * kMaxRecess);
    // Closing along the axis, within the generator's parallel tolerance (10 degrees).
    EXPECT_GT(std::abs(c.tcp.linear().col(0).z()), std::cos(CandidateOptions{}.parallel_tolerance));
    EXPECT_EQ(c.rejection, Rejection::kCollision);
  }
  EXPECT_EQ(across_caps, kPlanePlanePostures);
  // The feasible grasps close across the side (a cylinder): no wider than the can's
  // bounding box across (67.9 mm), and within the scan's out-of-roundness (a few mm) of it.
  ASSERT_GT(plan.feasible_count(), 0);
  const Candidate& best = plan.grasps.front().candidate;
  const double across = bounding_box(obj.mesh).size().x();
  EXPECT_EQ(best.kind, CandidateKind::kCylinder);
  EXPECT_LT(best.width, across);
  EXPECT_GT(best.width, across - 0.006);
  // By default the pads close onto the mesh: a feasible posture across the caps has its pads
  // on the rims (the full height) or, where a pad fits inside a rim, on the lid.
  const Plan on_mesh = plan_grasps(obj.mesh, obj.topology, obj.mass, g);
  for (const PlannedGrasp& p : on_mesh.grasps) {
    const Candidate& c = p.candidate;
    if (c.kind != CandidateKind::kPlanePlane || !c.feasible()) continue;
    EXPECT_GT(c.width, height - 2.0 * kMaxRecess);
    EXPECT_LE(c.width, height + 1e-9);
  }
}

TEST(Plan, WithMethodMapsTheWordsOfTheCliAndPythonAndRefusesOthers) {
  const PlanOptions defaults;
  const PlanOptions searched = with_method(defaults, PlanMethod{});
  EXPECT_TRUE(searched.search.enabled);
  EXPECT_TRUE(searched.candidates.walls);
  EXPECT_EQ(searched.screening.contacts, ContactModel::kMesh);
  EXPECT_TRUE(searched.rating.patch_moments);
  const PlanOptions paper = with_method(defaults, PlanMethod{"paper", "mesh", "patch"});
  const PlanOptions expected = paper_method(defaults);
  EXPECT_FALSE(paper.search.enabled);
  EXPECT_EQ(paper.candidates.walls, expected.candidates.walls);
  EXPECT_EQ(paper.candidates.antipodal, expected.candidates.antipodal);
  EXPECT_EQ(paper.screening.contacts, ContactModel::kFitted);  // the paper's, whatever was asked
  EXPECT_FALSE(paper.rating.patch_moments);
  const PlanOptions fitted_point = with_method(defaults, PlanMethod{"search", "fitted", "point"});
  EXPECT_TRUE(fitted_point.search.enabled);
  EXPECT_EQ(fitted_point.screening.contacts, ContactModel::kFitted);
  EXPECT_FALSE(fitted_point.rating.patch_moments);
  for (const PlanMethod& bad : {PlanMethod{"searched", "mesh", "patch"},
                                PlanMethod{"search", "meshes", "patch"},
                                PlanMethod{"search", "mesh", "pads"}})
    EXPECT_THROW(with_method(defaults, bad), std::invalid_argument);
}
