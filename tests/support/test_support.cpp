#include "test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadgrasp::testing {

std::string test_data(const std::string& relative) {
  return std::string(QUADGRASP_TEST_DATA_DIR) + "/" + relative;
}

std::string shared_mesh(const std::string& relative) {
  // The environment may name the corpus where ../shared is not beside the checkout (a git
  // worktree elsewhere).
  const char* dir = std::getenv("QUADGRASP_SHARED_MESH_DIR");
  const std::string root = dir != nullptr && *dir != '\0' ? dir : QUADGRASP_SHARED_MESH_DIR;
  const std::string path = root + "/" + relative;
  return std::filesystem::exists(path) ? path : std::string();
}

namespace {

int shared_skips = 0;

// Prints the count once the binary's tests have run (gtest owns and deletes it).
class SharedSkipReport : public ::testing::Environment {
 public:
  void TearDown() override {
    if (shared_skips > 0)
      std::printf("quadgrasp tests: %d skipped: %s is absent\n", shared_skips,
                  QUADGRASP_SHARED_MESH_DIR);
  }
};

[[maybe_unused]] ::testing::Environment* const shared_skip_report =
    ::testing::AddGlobalTestEnvironment(new SharedSkipReport);

}  // namespace

void note_shared_skip() { ++shared_skips; }

std::string temp_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("quadgrasp_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

int for_each_bad_mesh(const std::function<void(const std::string&, const std::string&,
                                               const nlohmann::json&)>& visit) {
  const nlohmann::json expected = nlohmann::json::parse(read_file(test_data("bad/expected.json")));
  int visited = 0;
  for (const auto& [name, want] : expected.items()) {
    if (name.front() == '_') continue;  // comments
    SCOPED_TRACE(name);
    visit(name, test_data("bad/" + name), want);
    ++visited;
  }
  return visited;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CommandResult run_cli(const std::string& arguments) {
  static int counter = 0;
  const std::string dir = temp_dir("cli" + std::to_string(counter++));
  const std::string out_path = dir + "/stdout";
  const std::string err_path = dir + "/stderr";
  const std::string command = "timeout -k 10 " + std::to_string(kCliTimeoutSeconds) + " '" +
                              QUADGRASP_CLI_PATH + "' " + arguments + " >'" + out_path + "' 2>'" +
                              err_path + "' </dev/null";
  const int raw = std::system(command.c_str());
  CommandResult result;
  result.exit_status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  result.out = read_file(out_path);
  result.err = read_file(err_path);
  std::filesystem::remove_all(dir);
  return result;
}

}  // namespace quadgrasp::testing
