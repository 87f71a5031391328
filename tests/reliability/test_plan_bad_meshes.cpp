// `quadgrasp plan` on the bad mesh corpus (tests/data/bad/expected.json, the outcomes of
// `quadgrasp info`): a rejected mesh gets the same exit status and message from plan; an
// accepted one plans (exit 0, or 5 when no grasp is feasible, with the JSON on stdout) or,
// for a mesh that encloses no volume, exits 3 asking for --mass. Never a signal or exit 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "quadgrasp/core/error.hpp"
#include "test_support.hpp"

using namespace quadgrasp::testing;

TEST(PlanBadMeshes, NeverCrashesAndExitsAsDocumented) {
  const int checked = for_each_bad_mesh(
      [](const std::string&, const std::string& path, const nlohmann::json& want) {
        const auto r = run_cli("plan " + path);
        const int info_status = want["status"].get<int>();
        if (info_status != 0) {
          EXPECT_EQ(r.exit_status, info_status) << r.err;
          EXPECT_NE(r.err.find(want["stderr"].get<std::string>()), std::string::npos) << r.err;
          EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
          EXPECT_EQ(r.out, "");
        } else if (r.exit_status == static_cast<int>(quadgrasp::kExitInputError)) {
          EXPECT_NE(r.err.find("encloses no volume"), std::string::npos) << r.err;
          // With a mass given, the open mesh plans.
          const auto with_mass = run_cli("plan --mass 0.1 " + path);
          EXPECT_TRUE(with_mass.exit_status == 0 || with_mass.exit_status == 5) << with_mass.err;
        } else {
          EXPECT_TRUE(r.exit_status == static_cast<int>(quadgrasp::kExitOk) ||
                      r.exit_status == static_cast<int>(quadgrasp::kExitNoGrasp))
              << r.exit_status << ": " << r.err;
          const nlohmann::json plan = nlohmann::json::parse(r.out);
          EXPECT_TRUE(plan.contains("grasps"));
        }
      });
  EXPECT_EQ(checked, 25);
}
