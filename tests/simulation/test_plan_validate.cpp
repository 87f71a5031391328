// Validating planned grasps: planning inside `validate`, the planned torsion radius per pad.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/output/mesh_export.hpp"
#include "quadgrasp/output/validation_json.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/simulation/from_plan.hpp"
#include "quadgrasp/simulation/validate.hpp"
#include "test_support.hpp"

using namespace quadgrasp;
namespace qt = quadgrasp::testing;

namespace {

// The YCB soup can (axis z, centre of mass about (-0.0093, 0.0842, 0.0500), 68 mm wide) and
// a side grasp across it (approach +y, closing x) `above` metres above its centre of mass.
struct Can {
  TriangleMesh mesh;
  MassProperties mass;
};
Can soup_can() {
  Can can{load_mesh(qt::test_data("ycb/005_tomato_soup_can.stl")).mesh, {}};
  can.mass = compute_mass_properties(can.mesh, compute_topology(can.mesh), kDefaultDensity);
  return can;
}
GraspPose side_grasp(const Can& can, double above) {
  GraspPose g;
  g.tcp.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x = X, y = -Z, z = +Y
  g.tcp.translation() = can.mass.center_of_mass + Eigen::Vector3d(0.0, 0.0, above);
  g.width = bounding_box(can.mesh).size().x();
  return g;
}

}  // namespace

TEST(PlanValidate, PadSideIsTheTcpXSide) {
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.linear() << 0, 1, 0, -1, 0, 0, 0, 0, 1;  // TCP x = object -y
  tcp.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_EQ(pad_side(tcp, Eigen::Vector3d(1.0, 2.5, 3.0)), 0);  // TCP x = -0.5: left
  EXPECT_EQ(pad_side(tcp, Eigen::Vector3d(1.0, 1.5, 3.0)), 1);
}

TEST(PlanValidate, GraspPosesCarryEachContactsTorsionRadiusOnItsPad) {
  // A 4 x 6 x 10 cm box: plane-plane grasps; every pose is a feasible plan grasp in rank
  // order with each pad's radius the rated contact's on that side.
  const TriangleMesh box = make_box({0.04, 0.06, 0.1}, 2);
  const Topology topology = compute_topology(box);
  const MassProperties mass = compute_mass_properties(box, topology, kDefaultDensity);
  const Plan plan = plan_grasps(box, topology, mass, load_gripper("franka"));
  ASSERT_GT(plan.feasible_count(), 2);
  const std::vector<GraspPose> poses = grasp_poses(plan, 3);
  ASSERT_EQ(poses.size(), 3u);
  size_t k = 0;
  for (const PlannedGrasp& g : plan.grasps) {
    if (k == poses.size()) break;
    if (!g.candidate.feasible()) continue;
    const GraspPose& p = poses[k++];
    EXPECT_EQ(p.rank, g.rank);
    EXPECT_DOUBLE_EQ(p.width, g.candidate.width);
    ASSERT_TRUE(g.rating.has_value());
    const auto& c = g.rating->contacts;
    const int side0 = pad_side(p.tcp, c[0].position);
    EXPECT_NE(side0, pad_side(p.tcp, c[1].position));  // one contact under each pad
    EXPECT_EQ(p.torsion_radius[static_cast<size_t>(side0)], c[0].pressure.torsion_radius);
    EXPECT_EQ(p.torsion_radius[static_cast<size_t>(1 - side0)], c[1].pressure.torsion_radius);
    EXPECT_GT(p.torsion_radius[0], 0.001);  // a rectangle's mean radius, millimetres
  }
  EXPECT_TRUE(grasp_poses(plan, 0).empty());
}

TEST(PlanValidate, PlannedTorsionRadiusSetsThePadsTorsionalFriction) {
  // 3 cm above the centre of mass with gravity along the approach, the weight's torque
  // about the grasp axis (0.319 kg x g x 3 cm = 0.094 N m) is held by torsional friction
  // alone: 2 pads x mu 0.5 x e x 20 N is 0.2 N m at e = 1 cm, 0.002 N m at e = 0.1 mm.
  const Can can = soup_can();
  ValidationSettings settings;
  settings.grip_force = 20.0;
  const ValidationScene scene = build_validation_scene(can.mesh, can.mass, Gripper{}, settings);
  GraspPose grasp = side_grasp(can, 0.03);
  const Eigen::Vector3d down = gravity_directions(grasp.tcp, 1).front();
  SimulationState state(scene);
  grasp.torsion_radius = {0.01, 0.01};
  const DirectionResult wide = simulate_grasp(scene, state, grasp, down);
  EXPECT_EQ(wide.result, ValidationOutcome::kHeld) << wide.reason;
  grasp.torsion_radius = {0.0001, 0.0001};
  const DirectionResult narrow = simulate_grasp(scene, state, grasp, down);
  EXPECT_NE(narrow.result, ValidationOutcome::kHeld);
  EXPECT_GT(narrow.rotation, 15.0 / kDegreesPerRadian);
}

TEST(PlanValidate, ReadsEachContactsTorsionRadiusFromThePlanJson) {
  nlohmann::json g;
  g["rank"] = 1;
  g["width"] = 0.05;
  g["tcp"]["matrix"] = {{1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0.03}, {0, 0, 0, 1}};
  g["contacts"] = {{{"position", {0.025, 0.0, 0.03}}, {"torsion_radius", 0.004}},
                   {{"position", {-0.025, 0.0, 0.03}}, {"torsion_radius", 0.006}}};
  nlohmann::json plan;
  plan["grasps"] = {g};
  const std::vector<PlanEntry> read = read_planned_grasps(plan.dump(), "plan.json");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].pose.torsion_radius[0], 0.006);  // x -0.025: the left pad
  EXPECT_EQ(read[0].pose.torsion_radius[1], 0.004);
  EXPECT_EQ(read[0].pose.width, 0.05);
  // The hand closes to the closing width where screening widened it.
  plan["grasps"][0]["closing_width"] = 0.0513;
  EXPECT_EQ(read_planned_grasps(plan.dump(), "plan.json")[0].pose.width, 0.0513);
  plan["grasps"][0]["closing_width"] = nullptr;
  EXPECT_EQ(read_planned_grasps(plan.dump(), "plan.json")[0].pose.width, 0.05);
  plan["grasps"][0]["closing_width"] = "wider";
  EXPECT_THROW(read_planned_grasps(plan.dump(), "plan.json"), InputError);
  plan["grasps"][0].erase("closing_width");
  plan["grasps"][0]["contacts"][0]["torsion_radius"] = "wide";
  EXPECT_THROW(read_planned_grasps(plan.dump(), "plan.json"), InputError);
}

TEST(PlanValidate, WithoutGraspsTheSoupCansBestPlannedGraspsHold) {
  // validate plans first (franka, the default tolerance) and tests its best grasps. The scan
  // is out of round (radius 32.75-33.51 mm by azimuth) and its rims stand out of the side, so
  // the convex hull MuJoCo collides with lies off the mesh along part of the side: a grasp
  // there is reported not_validated (the hull-based simulation cannot judge it), never as
  // dropped. Every grasp that is simulated holds in all six directions, and the best three
  // (side grasps across x and across y, each in two mirror postures, scores within 0.3%)
  // include a simulated one.
  const qt::CommandResult r = qt::run_cli(
      "validate '" + qt::test_data("ycb/005_tomato_soup_can.stl") + "' --top 3 --jobs 2");
  ASSERT_EQ(r.exit_status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["grasps_source"], "plan");
  ASSERT_EQ(j["grasps"].size(), 3u);
  int simulated = 0;
  for (size_t i = 0; i < 3; ++i) {
    const nlohmann::json& g = j["grasps"][i];
    EXPECT_EQ(g["rank"], static_cast<int>(i) + 1);
    ASSERT_EQ(g["directions"].size(), 6u);
    // The can's curved side: a paraboloid-cylinder patch, mean radius a few millimetres.
    for (const nlohmann::json& e : g["torsion_radius"]) {
      EXPECT_GT(e.get<double>(), 0.002);
      EXPECT_LT(e.get<double>(), 0.01);
    }
    const std::string first = g["directions"][0]["result"];
    if (first == "not_validated") {
      EXPECT_EQ(g["held_fraction"], 0.0);
      for (const nlohmann::json& d : g["directions"]) {
        EXPECT_EQ(d["result"], "not_validated");
        EXPECT_EQ(d["reason"].get<std::string>().rfind("concave", 0), 0u) << d["reason"];
      }
      continue;
    }
    ++simulated;
    EXPECT_EQ(g["held_fraction"], 1.0) << r.out;
  }
  EXPECT_GE(simulated, 1) << r.out;
  EXPECT_NE(r.err.find("validate: planned"), std::string::npos) << r.err;
}

TEST(PlanValidate, WithoutGraspsTheFoamBricksBestPlannedGraspHolds) {
  const std::string path = qt::shared_mesh("ycb/061_foam_brick/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  const qt::CommandResult r =
      qt::run_cli("validate '" + path + "' --top 1 --jobs 2 --tolerance 0.0015");
  ASSERT_EQ(r.exit_status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["grasps"].size(), 1u);
  EXPECT_EQ(j["grasps"][0]["rank"], 1);
  EXPECT_EQ(j["grasps"][0]["held_fraction"], 1.0) << r.out;
}

TEST(PlanValidate, WithoutGraspsAMeshWithNoFeasibleGraspIsExitFive) {
  // A 30 cm cube: wider than the franka's 8 cm stroke on every side.
  const std::string dir = qt::temp_dir("validate_no_grasp");
  const std::string mesh = dir + "/cube.stl";
  export_mesh(make_box({0.3, 0.3, 0.3}, 1), mesh, MeshFormat::kStlBinary);
  const qt::CommandResult r = qt::run_cli("validate '" + mesh + "'");
  EXPECT_EQ(r.exit_status, kExitNoGrasp) << r.err;
  EXPECT_NE(r.err.find("no feasible grasp"), std::string::npos) << r.err;
}
