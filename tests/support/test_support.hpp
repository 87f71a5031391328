// Shared test helpers: data paths and running the CLI.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace quadgrasp::testing {

/// Path of a file under tests/data.
std::string test_data(const std::string& relative);

/// Path of a file under ../shared/data/meshes (or under $QUADGRASP_SHARED_MESH_DIR when set),
/// or "" when the shared corpus is absent.
std::string shared_mesh(const std::string& relative);

struct CommandResult {
  int exit_status = -1;
  std::string out;
  std::string err;
};

/// A CLI run taking longer than this is killed (exit status 124, coreutils timeout(1)): a hang
/// fails its test instead of stalling the suite. Generous for the sanitizer build.
inline constexpr int kCliTimeoutSeconds = 300;

/// Runs the quadgrasp CLI with the given argument string (shell syntax), capturing stdout
/// and stderr; killed after kCliTimeoutSeconds.
CommandResult run_cli(const std::string& arguments);

/// A fresh temporary directory for one test.
std::string temp_dir(const std::string& name);

/// Calls visit(name, path, expectation) for each entry of tests/data/bad/expected.json (the
/// bad-input corpus), inside a SCOPED_TRACE of the name; returns how many it visited.
int for_each_bad_mesh(const std::function<void(const std::string&, const std::string&,
                                               const nlohmann::json&)>& visit);

/// Counts a test skipped because ../shared is absent; at the end of the run each test binary
/// prints how many were ("quadgrasp tests: N skipped: ../shared/data/meshes is absent").
void note_shared_skip();

/// Reads a whole file.
std::string read_file(const std::string& path);

}  // namespace quadgrasp::testing

/// Skips the current test when the shared corpus is absent.
#define QUADGRASP_REQUIRE_SHARED(path_variable)                                  \
  if ((path_variable).empty()) {                                                 \
    quadgrasp::testing::note_shared_skip();                                      \
    GTEST_SKIP() << "../shared/data/meshes is absent: skipping the corpus test"; \
  }
