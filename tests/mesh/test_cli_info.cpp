// The `quadgrasp info` command: its report, and every bad input's message and exit status.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "quadgrasp/core/error.hpp"
#include "test_support.hpp"

using quadgrasp::testing::run_cli;
using quadgrasp::testing::temp_dir;
using quadgrasp::testing::test_data;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

TEST(CliInfo, JsonReportHasTheDocumentedFieldsInSiUnits) {
  const auto r = run_cli("info --json " + test_data("ycb/005_tomato_soup_can.stl"));
  ASSERT_EQ(r.exit_status, quadgrasp::kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 8176);
  EXPECT_EQ(j["faces"], 16380);
  EXPECT_EQ(j["degenerate_faces"], 2);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["nonmanifold_edges"], 0);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["closed"], true);
  EXPECT_NEAR(j["bounding_box"]["max"][2].get<double>() - j["bounding_box"]["min"][2].get<double>(),
              0.1019, 0.0005);
  EXPECT_NEAR(j["area"].get<double>(), 0.02963, 0.0001);
  EXPECT_NEAR(j["volume"].get<double>(), 319.36e-6, 0.05e-6);
  EXPECT_NEAR(j["mass"].get<double>(), 0.31936, 0.0001);  // at the default 1000 kg/m^3
  ASSERT_EQ(j["center_of_mass"].size(), 3u);
  ASSERT_EQ(j["inertia"].size(), 3u);
  // Inertia is symmetric and about the centre of mass: for a can, I_zz (about the axis) is
  // smaller than the two transverse moments.
  EXPECT_DOUBLE_EQ(j["inertia"][0][1].get<double>(), j["inertia"][1][0].get<double>());
  EXPECT_LT(j["inertia"][2][2].get<double>(), j["inertia"][0][0].get<double>());
}

TEST(CliInfo, SameInputGivesByteIdenticalOutput) {
  const auto a = run_cli("info --json " + test_data("ycb/025_mug.obj"));
  const auto b = run_cli("info --json " + test_data("ycb/025_mug.obj"));
  ASSERT_EQ(a.exit_status, 0);
  EXPECT_EQ(a.out, b.out);
}

TEST(CliInfo, UnitOptionScalesAndWarningsGoToStderr) {
  const std::string dir = temp_dir("cli_unit");
  const std::string path = dir + "/cube.off";
  write_text(path,
             "OFF\n8 12 0\n0 0 0\n40 0 0\n40 40 0\n0 40 0\n0 0 40\n40 0 40\n40 40 40\n0 40 40\n"
             "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n"
             "3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n");
  // 40 x 40 x 40 read as metres: refused, naming the likely unit, unless metres are explicit.
  const auto assumed = run_cli("info --json " + path);
  EXPECT_EQ(assumed.exit_status, 3);
  EXPECT_EQ(assumed.err.rfind("quadgrasp: error: ", 0), 0u) << assumed.err;
  EXPECT_NE(assumed.err.find("--unit mm"), std::string::npos) << assumed.err;
  EXPECT_EQ(assumed.out, "");
  const auto metres = run_cli("info --json --unit m " + path);
  ASSERT_EQ(metres.exit_status, 0);
  EXPECT_NE(metres.err.find("implausible"), std::string::npos);
  const auto mm = run_cli("info --json --unit MM " + path);  // unit names in any case
  ASSERT_EQ(mm.exit_status, 0);
  EXPECT_EQ(mm.err, "");
  const nlohmann::json j = nlohmann::json::parse(mm.out);
  EXPECT_NEAR(j["volume"].get<double>(), 0.04 * 0.04 * 0.04, 1e-12);
  EXPECT_EQ(j["unit"], "mm");
}

TEST(CliInfo, BadInputsGetAMessageAndTheInputErrorStatus) {
  const std::string dir = temp_dir("cli_bad");
  write_text(dir + "/empty.obj", "");
  write_text(dir + "/nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n");
  write_text(dir + "/index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  write_text(dir + "/format.xyz123", "solid\n");
  write_text(dir + "/garbage.stl", std::string(200, '\x7f'));
  const std::pair<std::string, std::string> cases[] = {
      {dir + "/missing.stl", "no such file"},
      {dir + "/empty.obj", "empty"},
      {dir + "/nan.obj", "non-finite"},
      {dir + "/index.obj", "index out of range"},
      {dir + "/format.xyz123", "unknown mesh format"},
      {dir + "/garbage.stl", "cannot read mesh"},
  };
  for (const auto& [path, needle] : cases) {
    const auto r = run_cli("info " + path);
    EXPECT_EQ(r.exit_status, quadgrasp::kExitInputError) << path;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST(CliInfo, UsageErrorsGetTheUsageStatus) {
  EXPECT_EQ(run_cli("").exit_status, quadgrasp::kExitUsage);
  EXPECT_EQ(run_cli("info").exit_status, quadgrasp::kExitUsage);
  EXPECT_EQ(run_cli("info --bogus x.stl").exit_status, quadgrasp::kExitUsage);
  EXPECT_EQ(run_cli("info --unit furlong " + test_data("ycb/025_mug.obj")).exit_status,
            quadgrasp::kExitUsage);
  EXPECT_EQ(run_cli("no-such-command").exit_status, quadgrasp::kExitUsage);
  const auto help = run_cli("info --help");
  EXPECT_EQ(help.exit_status, quadgrasp::kExitOk);
  EXPECT_NE(help.out.find("--unit"), std::string::npos);
}

TEST(CliInfo, FormatsListsTheCommonMeshFormats) {
  const auto r = run_cli("formats");
  ASSERT_EQ(r.exit_status, 0);
  for (const char* ext : {"obj", "stl", "ply", "off", "gltf", "glb", "3mf", "dae", "fbx"}) {
    EXPECT_NE(r.out.find(std::string(ext) + "\n"), std::string::npos) << ext;
  }
}

TEST(CliInfo, MaxFacesRefusesABiggerMeshWithTheInputStatus) {
  const std::string can = quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl");
  const auto refused = quadgrasp::testing::run_cli("info --max-faces 1000 " + can);
  EXPECT_EQ(refused.exit_status, static_cast<int>(quadgrasp::kExitInputError));
  EXPECT_NE(refused.err.find("16384 faces, more than the limit of 1000 (raise it with --max-faces"),
            std::string::npos)
      << refused.err;
  EXPECT_TRUE(refused.out.empty());
  EXPECT_EQ(quadgrasp::testing::run_cli("info --max-faces 0 " + can).exit_status, 0);
  EXPECT_EQ(quadgrasp::testing::run_cli("info --max-faces -1 " + can).exit_status,
            static_cast<int>(quadgrasp::kExitUsage));
}
