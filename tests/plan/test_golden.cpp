// The results of `quadgrasp segment` and `quadgrasp plan` on the demo model and the YCB soup
// can, and of `plan` on the YCB mug (tests/data) against tests/data/golden/results.json: a refactor
// must leave them unchanged, timing apart. Compared: every surface (type, faces, errors, fit
// parameters) and every posture (rank, kind, surfaces, rejection, widths, pose, contacts, rating
// figures), to kGoldenRelative. A deliberate change of results regenerates the file:
//   scripts/regenerate-golden.sh
// (QUADGRASP_REGENERATE_GOLDEN=1 makes this test write the file instead of comparing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "quadgrasp/core/error.hpp"
#include "test_support.hpp"

using nlohmann::json;
using quadgrasp::testing::run_cli;
using quadgrasp::testing::test_data;

namespace {

/// Numbers agree to this relative difference (plus kGoldenAbsolute): the same build is bit
/// for bit the same; this leaves room for another optimisation level's rounding only.
constexpr double kGoldenRelative = 1e-9;
constexpr double kGoldenAbsolute = 1e-12;

const char* const kGoldenFile = "golden/results.json";

// The parts of a result that carry its meaning (not timing, not echoed inputs).
json plan_summary(const json& plan) {
  json out;
  for (const char* key : {"center_of_mass", "mass", "torque_scale", "friction", "summary"})
    out[key] = plan[key];
  out["grasps"] = json::array();
  for (const json& g : plan["grasps"]) {
    json s;
    for (const char* key : {"rank",          "kind",
                            "surfaces",      "rejection",
                            "feasible",      "width",
                            "closing_width", "score",
                            "epsilon",       "force_closure",
                            "holds_weight",  "max_mass",
                            "com_offset",    "max_com_offset",
                            "hull_facets",   "colliding_parts",
                            "hold_class",    "max_mass_approach_down",
                            "weight_exact",  "placement",
                            "alternatives",  "support_clearance"}) {
      if (g.contains(key)) s[key] = g[key];
    }
    s["tcp_position"] = g["tcp"]["position"];
    s["tcp_quat_wxyz"] = g["tcp"]["quat_wxyz"];
    s["contacts"] = json::array();
    for (const json& c : g["contacts"]) {
      json k;
      for (const char* key : {"surface", "position", "normal", "torsion_radius", "area"})
        if (c.contains(key)) k[key] = c[key];
      s["contacts"].push_back(k);
    }
    out["grasps"].push_back(s);
  }
  return out;
}

json segment_summary(const json& segmentation) {
  json out = segmentation;
  out.erase("timing");
  out.erase("mesh");  // the input's description (file name), not a result
  return out;
}

json run_json(const std::string& arguments) {
  const auto r = run_cli(arguments + " --out -");
  if (r.exit_status != quadgrasp::kExitOk) {
    ADD_FAILURE() << "quadgrasp " << arguments << " exited " << r.exit_status << ": " << r.err;
    return {};
  }
  return json::parse(r.out);
}

json current_results() {
  json results;
  const std::string demo = test_data("../../data/models/demo_bottle.stl");
  const std::string can = test_data("ycb/005_tomato_soup_can.stl");
  results["demo"]["segment"] = segment_summary(run_json("segment " + demo + " --unit m"));
  results["demo"]["plan"] = plan_summary(run_json("plan " + demo + " --unit m"));
  results["soup_can"]["segment"] = segment_summary(run_json("segment " + can + " --unit m"));
  results["soup_can"]["plan"] = plan_summary(run_json("plan " + can + " --unit m"));
  // The mug: rim postures, contacts on the mesh, the pads' weight figures (its YCB mass).
  const std::string mug = test_data("ycb/025_mug.obj");
  results["mug"]["plan"] = plan_summary(run_json("plan " + mug + " --mass 0.118"));
  return results;
}

// Every difference between a and b, by JSON path.
void compare(const json& expected, const json& actual, const std::string& path, int& failures) {
  constexpr int kMaxReported = 20;
  auto fail = [&](const std::string& what) {
    if (++failures <= kMaxReported) ADD_FAILURE() << path << ": " << what;
  };
  if (expected.is_number() && actual.is_number()) {
    const double e = expected.get<double>(), a = actual.get<double>();
    if (!(std::abs(e - a) <= kGoldenAbsolute + kGoldenRelative * std::abs(e)))
      fail("expected " + expected.dump() + ", got " + actual.dump());
    return;
  }
  if (expected.type() != actual.type()) {
    fail("expected " + expected.dump().substr(0, 200) + ", got " + actual.dump().substr(0, 200));
    return;
  }
  if (expected.is_object()) {
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key)) {
        fail("missing key " + key);
        continue;
      }
      compare(value, actual[key], path + "/" + key, failures);
    }
    for (const auto& [key, value] : actual.items())
      if (!expected.contains(key)) fail("unexpected key " + key);
  } else if (expected.is_array()) {
    if (expected.size() != actual.size()) {
      fail("expected " + std::to_string(expected.size()) + " entries, got " +
           std::to_string(actual.size()));
      return;
    }
    for (size_t i = 0; i < expected.size(); ++i)
      compare(expected[i], actual[i], path + "/" + std::to_string(i), failures);
  } else if (expected != actual) {
    fail("expected " + expected.dump() + ", got " + actual.dump());
  }
}

}  // namespace

TEST(Golden, SegmentationAndPlansOfTheDemoTheSoupCanAndTheMugAreUnchanged) {
  const json actual = current_results();
  const std::string path = test_data(kGoldenFile);
  const char* regenerate = std::getenv("QUADGRASP_REGENERATE_GOLDEN");
  if (regenerate && std::string(regenerate) == "1") {
    std::ofstream(path) << actual.dump(1) << "\n";
    GTEST_SKIP() << "wrote " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << path << " is missing: run scripts/regenerate-golden.sh";
  const json expected = json::parse(in);
  int failures = 0;
  compare(expected, actual, "", failures);
  EXPECT_EQ(failures, 0) << "results differ from " << path
                         << " (a deliberate change: scripts/regenerate-golden.sh)";
}
