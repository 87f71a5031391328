// `quadgrasp validate`: the command, its JSON, its errors and exit statuses.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/output/mesh_export.hpp"
#include "quadgrasp/output/validation_json.hpp"
#include "test_support.hpp"

using namespace quadgrasp;
namespace qt = quadgrasp::testing;

namespace {

// A plan result as `quadgrasp plan` writes it (the fields validate reads): top-down grasps
// on the 5 x 5 x 10 cm box, rank 1 centred, rank 2 infeasible, rank 3 off-centre.
std::string plan_json() {
  auto grasp = [](int rank, double y, bool feasible) {
    nlohmann::json g;
    g["rank"] = rank;
    g["width"] = 0.05;
    g["feasible"] = feasible;
    g["tcp"]["matrix"] = {{1, 0, 0, 0}, {0, -1, 0, y}, {0, 0, -1, 0.03}, {0, 0, 0, 1}};
    return g;
  };
  nlohmann::json plan;
  plan["grasps"] = {grasp(1, 0.0, true), grasp(2, 0.0, false), grasp(3, 0.015, true)};
  return plan.dump();
}

struct Files {
  std::string dir, mesh, plan;
};

Files write_inputs(const std::string& name) {
  Files f;
  f.dir = qt::temp_dir(name);
  f.mesh = f.dir + "/box.stl";
  f.plan = f.dir + "/plan.json";
  export_mesh(make_box({0.05, 0.05, 0.1}, 2), f.mesh, MeshFormat::kStlBinary);
  std::ofstream(f.plan) << plan_json();
  return f;
}

}  // namespace

TEST(ValidateCli, WritesTheResultJsonDeterministically) {
  const Files f = write_inputs("validate_json");
  const std::string args =
      "validate '" + f.mesh + "' --grasps '" + f.plan + "' --directions 1 --grip-force 20";
  const qt::CommandResult first = qt::run_cli(args + " --jobs 2");
  ASSERT_EQ(first.exit_status, kExitOk) << first.err;
  const qt::CommandResult second = qt::run_cli(args + " --jobs 1");
  ASSERT_EQ(second.exit_status, kExitOk) << second.err;
  EXPECT_EQ(first.out, second.out);  // byte-identical, whatever the thread count

  const nlohmann::json j = nlohmann::json::parse(first.out);
  ASSERT_EQ(j["grasps"].size(), 2u);  // the infeasible rank 2 is skipped
  EXPECT_EQ(j["grasps"][0]["rank"], 1);
  EXPECT_EQ(j["grasps"][1]["rank"], 3);
  const nlohmann::json& best = j["grasps"][0];
  EXPECT_EQ(best["held_fraction"], 1.0);
  ASSERT_EQ(best["directions"].size(), 1u);
  const nlohmann::json& down = best["directions"][0];
  EXPECT_EQ(down["result"], "held");
  EXPECT_NEAR(down["gravity"][2].get<double>(), -1.0, 1e-12);  // approach (-Z) down first
  EXPECT_NEAR(down["closed_width"].get<double>(), 0.05, 0.001);
  EXPECT_LT(down["displacement"].get<double>(), 0.005);
  EXPECT_LT(down["rotation_deg"].get<double>(), 5.0);
  EXPECT_NEAR(j["object"]["mass"].get<double>(), 0.25, 1e-6);  // float32 STL corners
  EXPECT_EQ(j["object"]["concave"], false);
  EXPECT_EQ(j["gripper"]["grip_force"], 20.0);
  EXPECT_NE(first.err.find("rank 1: held 100%"), std::string::npos) << first.err;
}

TEST(ValidateCli, MassOptionSetsTheObjectMass) {
  const Files f = write_inputs("validate_mass");
  const qt::CommandResult r = qt::run_cli("validate '" + f.mesh + "' --grasps '" + f.plan +
                                          "' --top 1 --directions 1 --mass 0.4");
  ASSERT_EQ(r.exit_status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["object"]["mass"].get<double>(), 0.4, 1e-12);
  EXPECT_EQ(j["grasps"].size(), 1u);
}

TEST(ValidateCli, BadInputsGiveDocumentedStatuses) {
  const Files f = write_inputs("validate_errors");
  // Without --grasps validate plans (test_plan_validate.cpp); a bad tolerance is usage.
  const qt::CommandResult tolerance = qt::run_cli("validate '" + f.mesh + "' --tolerance -1");
  EXPECT_EQ(tolerance.exit_status, kExitUsage);
  EXPECT_NE(tolerance.err.find("--tolerance"), std::string::npos) << tolerance.err;

  const qt::CommandResult both =
      qt::run_cli("validate '" + f.mesh + "' --grasps '" + f.plan + "' --mass 1 --density 500");
  EXPECT_EQ(both.exit_status, kExitUsage);

  const std::string broken = f.dir + "/broken.json";
  std::ofstream(broken) << "{\"grasps\": [";
  const qt::CommandResult bad = qt::run_cli("validate '" + f.mesh + "' --grasps '" + broken + "'");
  EXPECT_EQ(bad.exit_status, kExitInputError);
  EXPECT_NE(bad.err.find("broken.json"), std::string::npos) << bad.err;

  const qt::CommandResult missing =
      qt::run_cli("validate '" + f.mesh + "' --grasps '" + f.dir + "/absent.json'");
  EXPECT_EQ(missing.exit_status, kExitInputError);

  const qt::CommandResult gripper =
      qt::run_cli("validate '" + f.mesh + "' --grasps '" + f.plan + "' --gripper nonesuch");
  EXPECT_EQ(gripper.exit_status, kExitConfigError);
  EXPECT_NE(gripper.err.find("nonesuch"), std::string::npos) << gripper.err;
}

TEST(PlanReader, ReadsFieldsAndRejectsInvalidGrasps) {
  const std::vector<PlanEntry> grasps = read_planned_grasps(plan_json(), "plan.json");
  ASSERT_EQ(grasps.size(), 3u);
  EXPECT_EQ(grasps[2].pose.rank, 3);
  EXPECT_FALSE(grasps[1].feasible);
  EXPECT_NEAR(grasps[2].pose.tcp.translation().y(), 0.015, 1e-15);
  EXPECT_NEAR(grasps[0].pose.tcp.linear()(2, 2), -1.0, 1e-15);

  nlohmann::json sheared = nlohmann::json::parse(plan_json());
  sheared["grasps"][0]["tcp"]["matrix"][0][1] = 0.5;
  try {
    read_planned_grasps(sheared.dump(), "plan.json");
    FAIL() << "a non-rigid TCP matrix was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grasps[0]"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), "plan.json");
  }
  nlohmann::json no_width = nlohmann::json::parse(plan_json());
  no_width["grasps"][1].erase("width");
  EXPECT_THROW(read_planned_grasps(no_width.dump(), "plan.json"), InputError);
  EXPECT_THROW(read_planned_grasps("[1, 2]", "plan.json"), InputError);
}

TEST(ValidateCli, APlanIsBoundToItsMeshUnitScaleAndGripper) {
  // `quadgrasp plan` records the loaded mesh's hash, unit, scale and the gripper; validate
  // refuses other inputs (exit 2, naming what differs) unless --force.
  const Files f = write_inputs("validate_binding");
  const std::string plan = f.dir + "/box_plan.json";
  const qt::CommandResult planned = qt::run_cli("plan '" + f.mesh + "' --out '" + plan + "'");
  ASSERT_EQ(planned.exit_status, kExitOk) << planned.err;
  const nlohmann::json binding = nlohmann::json::parse(qt::read_file(plan))["binding"];
  EXPECT_EQ(binding["gripper"], "franka");
  EXPECT_EQ(binding["unit"], "m");
  EXPECT_EQ(binding["mesh_hash"].get<std::string>().size(), 16u);
  const std::string base =
      "validate '" + f.mesh + "' --grasps '" + plan + "' --top 1 --directions 1";
  const qt::CommandResult same = qt::run_cli(base);
  EXPECT_EQ(same.exit_status, kExitOk) << same.err;

  const qt::CommandResult unit = qt::run_cli(base + " --unit mm");
  EXPECT_EQ(unit.exit_status, kExitUsage);
  EXPECT_NE(unit.err.find("the unit (plan m, now mm)"), std::string::npos) << unit.err;

  const qt::CommandResult scale = qt::run_cli(base + " --scale 1.1");
  EXPECT_EQ(scale.exit_status, kExitUsage);
  EXPECT_NE(scale.err.find("the scale to metres"), std::string::npos) << scale.err;

  const std::string other = f.dir + "/other.stl";
  export_mesh(make_box({0.05, 0.06, 0.1}, 2), other, MeshFormat::kStlBinary);
  const qt::CommandResult mesh =
      qt::run_cli("validate '" + other + "' --grasps '" + plan + "' --top 1 --directions 1");
  EXPECT_EQ(mesh.exit_status, kExitUsage);
  EXPECT_NE(mesh.err.find("the mesh (hash plan"), std::string::npos) << mesh.err;

  const qt::CommandResult gripper = qt::run_cli(base + " --gripper robotiq_2f85");
  EXPECT_EQ(gripper.exit_status, kExitUsage);
  EXPECT_NE(gripper.err.find("the gripper (plan franka, now robotiq_2f85)"), std::string::npos)
      << gripper.err;

  const qt::CommandResult forced = qt::run_cli(base + " --gripper robotiq_2f85 --force");
  EXPECT_EQ(forced.exit_status, kExitOk) << forced.err;
  EXPECT_NE(forced.err.find("--force"), std::string::npos) << forced.err;
}
