// The corpus of bad inputs in tests/data/bad/: each gets the exit status and message that
// expected.json gives, never a signal, and the accepted ones a report with the right counts.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace quadgrasp::testing;

TEST(BadInputs, EveryCorpusFileGetsItsDocumentedOutcome) {
  const int checked = for_each_bad_mesh(
      [](const std::string&, const std::string& path, const nlohmann::json& want) {
        const auto r = run_cli("info --json " + path);
        EXPECT_EQ(r.exit_status, want["status"].get<int>()) << r.err;
        EXPECT_NE(r.err.find(want["stderr"].get<std::string>()), std::string::npos) << r.err;
        if (r.exit_status != 0) {
          EXPECT_NE(r.err.find(path), std::string::npos) << "the message names the file: " << r.err;
          EXPECT_EQ(r.out, "");
        } else {
          const nlohmann::json report = nlohmann::json::parse(r.out);
          for (const auto& [key, value] : want["json"].items()) {
            if (value.is_number_float()) {
              EXPECT_NEAR(report[key].get<double>(), value.get<double>(),
                          1e-9 + 1e-6 * std::abs(value.get<double>()))
                  << key;
            } else {
              EXPECT_EQ(report[key], value) << key;
            }
          }
        }
      });
  EXPECT_EQ(checked, 25);
}
