// `quadgrasp plan`: the demo model without arguments, the output file, the GLB scene, and
// the documented exit statuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "test_support.hpp"

using namespace quadgrasp;
using quadgrasp::testing::run_cli;

TEST(PlanCli, PlansTheDemoModelWithoutArguments) {
  const std::string dir = quadgrasp::testing::temp_dir("plan_demo");
  const auto r = run_cli("plan --out " + dir + "/plan.json --scene " + dir + "/scene.glb --top 3");
  ASSERT_EQ(r.exit_status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(quadgrasp::testing::read_file(dir + "/plan.json"));
  ASSERT_FALSE(j["grasps"].empty());
  EXPECT_TRUE(j["grasps"][0]["feasible"].get<bool>());
  EXPECT_GT(j["grasps"][0]["score"].get<double>(), 0.0);
  EXPECT_EQ(j["grasps"][0]["rank"], 1);
  for (const char* key : {"load_s", "segment_s", "candidates_s", "rating_s", "total_s"})
    EXPECT_TRUE(j["timing"].contains(key)) << key;
  // The demo is of the paper's kind: planes and quadrics among its surfaces.
  bool plane = false, quadric = false;
  for (const auto& s : j["surfaces"]) {
    plane |= s["type"] == "plane";
    quadric |= s["type"] == "ellipsoid" || s["type"] == "elliptic_cylinder";
  }
  EXPECT_TRUE(plane && quadric);
  EXPECT_NE(r.err.find("#1 "), std::string::npos) << r.err;
  // The summary's #1 gives the JSON's first TCP position (mm, to 0.1) and approach (+z, to 0.01).
  {
    const auto& m = j["grasps"][0]["tcp"]["matrix"];
    const std::string line = r.err.substr(r.err.find("#1 "));
    const size_t at = line.find("TCP at (");
    ASSERT_NE(at, std::string::npos) << line;
    double p[3], z[3];
    ASSERT_EQ(
        std::sscanf(line.c_str() + at, "TCP at (%lf, %lf, %lf) mm approaching (%lf, %lf, %lf)",
                    &p[0], &p[1], &p[2], &z[0], &z[1], &z[2]),
        6)
        << line;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p[k], 1000.0 * m[k][3].get<double>(), 0.05 + 1e-9) << line;
      EXPECT_NEAR(z[k], m[k][2].get<double>(), 0.005 + 1e-9) << line;
    }
  }
  // The scene reads back (Assimp's GLB importer): the object plus the gripper boxes.
  const LoadedMesh scene = load_mesh(dir + "/scene.glb");
  EXPECT_GT(scene.mesh.face_count(), j["mesh"]["faces"].get<int>() + 12);
}

TEST(PlanCli, BadInputsGiveTheDocumentedStatuses) {
  EXPECT_EQ(run_cli("plan /nonexistent/object.stl").exit_status, kExitInputError);
  const auto bad_gripper = run_cli("plan --gripper /nonexistent/hand.yaml");
  EXPECT_EQ(bad_gripper.exit_status, kExitConfigError);
  EXPECT_NE(bad_gripper.err.find("hand.yaml"), std::string::npos);
  EXPECT_EQ(run_cli("plan --top -1").exit_status, kExitUsage);
  EXPECT_EQ(run_cli("plan --mass 0").exit_status, kExitUsage);
}

TEST(PlanCli, TooNarrowAGripperFindsNoGrasp) {
  const std::string dir = quadgrasp::testing::temp_dir("plan_narrow");
  const std::string yaml = dir + "/tiny.yaml";
  const auto base = run_cli("plan --out " + dir + "/p.json");
  ASSERT_EQ(base.exit_status, kExitOk);
  // A gripper that opens 5 mm at most: nothing of the demo fits.
  std::string text =
      "name: tiny\nmin_width: 0.0\nmax_width: 0.005\npad_width: 0.004\npad_height: 0.004\n"
      "finger_length: 0.02\nfinger_thickness: 0.005\npalm_size: [0.03, 0.02, 0.02]\n"
      "tcp_offset: 0.03\nfriction: 0.5\npad_thickness: 0.001\npad_modulus: 1.0e6\n"
      "grip_force: 5.0\n";
  FILE* f = std::fopen(yaml.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(text.c_str(), f);
  std::fclose(f);
  const auto r = run_cli("plan --gripper " + yaml + " --out " + dir + "/q.json");
  EXPECT_EQ(r.exit_status, kExitNoGrasp) << r.err;
  // The demo is more than twice the 5 mm opening along every principal axis (not so for the
  // Franka's 80 mm): warned, and only of a thinner part fitting.
  EXPECT_NE(r.err.find("only a thinner part of it"), std::string::npos) << r.err;
  EXPECT_EQ(base.err.find("thinner part"), std::string::npos) << base.err;
}

// Grasps that hold nothing are listed all the same, with a warning that says so and gives the
// most any of them holds; none when some grasp holds the weight.
TEST(PlanCli, WarnsWhenNoGraspHoldsTheWeight) {
  const std::string dir = quadgrasp::testing::temp_dir("plan_heavy");
  const auto heavy = run_cli("plan --mass 30 --top 50 --out " + dir + "/heavy.json");
  ASSERT_EQ(heavy.exit_status, kExitOk) << heavy.err;
  const nlohmann::json j =
      nlohmann::json::parse(quadgrasp::testing::read_file(dir + "/heavy.json"));
  double most = 0.0;
  for (const auto& g : j["grasps"]) {
    EXPECT_EQ(g["hold_class"], "none");
    most = std::max({most, g["max_mass"].get<double>(), g["max_mass_approach_down"].get<double>()});
  }
  ASSERT_GT(most, 0.1);  // kg: they do hold something, far below 30 kg
  const size_t at = heavy.err.find("warning: no feasible grasp holds the object's weight");
  ASSERT_NE(at, std::string::npos) << heavy.err;
  double said = 0.0, object = 0.0;
  ASSERT_EQ(std::sscanf(heavy.err.c_str() + heavy.err.find("the most any holds is ", at),
                        "the most any holds is %lf kg of %lf kg", &said, &object),
            2);
  EXPECT_NEAR(said, most, 1e-3 * most);  // printed to 4 digits
  EXPECT_DOUBLE_EQ(object, 30.0);
  const auto light = run_cli("plan --out " + dir + "/light.json");
  ASSERT_EQ(light.exit_status, kExitOk);
  EXPECT_EQ(light.err.find("holds the object's weight"), std::string::npos) << light.err;
}

TEST(PlanCli, DefaultJsonListsTheTopDistinctGraspsAndStaysSmall) {
  const std::string dir = quadgrasp::testing::temp_dir("plan_top");
  const std::string can = quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl");
  const auto r = run_cli("plan " + can + " --mass 0.349 --out " + dir + "/p.json");
  ASSERT_EQ(r.exit_status, kExitOk) << r.err;
  const std::string text = quadgrasp::testing::read_file(dir + "/p.json");
  EXPECT_LT(text.size(), 1000000u);  // issue 13: a 16k-face scan's default plan under 1 MB
  const nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_EQ(j["grasps"].size(), 5u);
  int sum = 0;
  for (const auto& [reason, n] : j["summary"]["by_rejection"].items()) sum += n.get<int>();
  EXPECT_EQ(sum + j["summary"]["feasible"].get<int>(), j["summary"]["candidates"].get<int>());
  for (const auto& g : j["grasps"]) {
    EXPECT_TRUE(g["feasible"].get<bool>());
    EXPECT_FALSE(g.contains("duplicate_of"));
    // 349 g against some 0.6-1.3 kg held: the bounds decide the class, no exact hull needed.
    EXPECT_EQ(g["hold_class"], "every_orientation");
    EXPECT_TRUE(g["support_clearance"].is_null());
    EXPECT_TRUE(g["placement"] == "paper" || g["placement"] == "searched");
  }
  const auto all = run_cli("plan " + can + " --mass 0.349 --all-postures --out " + dir + "/a.json");
  ASSERT_EQ(all.exit_status, kExitOk) << all.err;
  const nlohmann::json a = nlohmann::json::parse(quadgrasp::testing::read_file(dir + "/a.json"));
  EXPECT_EQ(a["grasps"].size(), a["summary"]["candidates"].get<size_t>());
}

TEST(PlanCli, SupportAndPostureOptions) {
  EXPECT_EQ(run_cli("plan --support 0,0,1").exit_status, kExitUsage);
  EXPECT_EQ(run_cli("plan --support 0,0,0,1").exit_status, kExitUsage);
  EXPECT_EQ(run_cli("plan --support table").exit_status, kExitUsage);
  EXPECT_EQ(run_cli("plan --postures best").exit_status, kExitUsage);
  const std::string dir = quadgrasp::testing::temp_dir("plan_support");
  // The demo bottle stands on its base: with the table under it every grasp keeps the
  // clearance, and the JSON reports it.
  const auto r =
      run_cli("plan --support lowest --support-clearance 0.005 --out " + dir + "/p.json");
  ASSERT_EQ(r.exit_status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(quadgrasp::testing::read_file(dir + "/p.json"));
  ASSERT_FALSE(j["grasps"].empty());
  for (const auto& g : j["grasps"]) EXPECT_GE(g["support_clearance"].get<double>(), 0.005);
  // The same plane given as numbers (z = the lowest z): the same grasps.
  const double lowest = j["mesh"]["bounding_box"]["min"][2].get<double>();
  std::ostringstream plane;
  plane << std::setprecision(17) << "0,0,2," << 2 * lowest;
  const auto n = run_cli("plan --support " + plane.str() + " --support-clearance 0.005 --out " +
                         dir + "/n.json");
  ASSERT_EQ(n.exit_status, kExitOk) << n.err;
  const nlohmann::json k = nlohmann::json::parse(quadgrasp::testing::read_file(dir + "/n.json"));
  EXPECT_EQ(k["grasps"], j["grasps"]);
}

// --jobs runs the screening and the ratings on threads; the plan must not depend on it. The
// mug: many seeds, wall postures whose mirrored postures share ratings, and pairs rated from
// the first posture that names them.
TEST(PlanCli, AnyNumberOfJobsGivesTheSamePlan) {
  const std::string mug = quadgrasp::testing::test_data("ycb/025_mug.obj");
  auto plan_without_timing = [&](int jobs) {
    const auto r = run_cli("plan " + mug + " --mass 0.118 --top 8 --jobs " + std::to_string(jobs) +
                           " --out -");
    EXPECT_EQ(r.exit_status, kExitOk) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    j.erase("timing");
    return j;
  };
  const nlohmann::json one = plan_without_timing(1);
  ASSERT_GE(one["summary"]["contact_pairs_rated"].get<int>(), 100);  // a plan worth threading
  for (const int jobs : {2, 3}) {
    const nlohmann::json many = plan_without_timing(jobs);
    EXPECT_EQ(many.dump(), one.dump()) << jobs << " jobs";
  }
  EXPECT_EQ(run_cli("plan " + mug + " --jobs 0").exit_status, kExitUsage);
}
