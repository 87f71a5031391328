// The `quadgrasp` program: a thin layer over the library. Each command parses its options,
// calls the library, prints warnings to stderr and results to stdout or --out, and maps
// errors to the documented exit statuses (quadgrasp/core/error.hpp).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>
#include <vector>

#include "common.hpp"
#include "quadgrasp/core/error.hpp"

int main(int argc, char** argv) {
  using namespace quadgrasp;
  CLI::App app{
      "quadgrasp: grasp planning for two-finger parallel grippers with soft pads, by "
      "piecewise quadric approximation of the object mesh"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "quadgrasp 0.1.0");
  std::vector<cli::CommandRunner> runners;
  cli::register_info_command(app, runners);
  cli::register_formats_command(app, runners);
  cli::register_example_command(app, runners);
  cli::register_segment_command(app, runners);
  cli::register_candidates_command(app, runners);
  cli::register_validate_command(app, runners);
  cli::register_plan_command(app, runners);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  } catch (const CLI::ParseError& e) {
    // Every error starts with the program's prefix, option errors included.
    std::cerr << "quadgrasp: error: " << e.what() << "\nRun with --help for more information.\n";
    return kExitUsage;
  }
  try {
    for (const cli::CommandRunner& run : runners) {
      const int status = run();
      if (status >= 0) return status;
    }
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "quadgrasp: error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const ConfigError& e) {
    std::cerr << "quadgrasp: error: " << e.what() << "\n";
    return kExitConfigError;
  } catch (const WorkLimitError& e) {
    std::cerr << "quadgrasp: error: " << e.what() << "\n";
    return kExitWorkLimit;
  } catch (const std::bad_alloc&) {
    std::cerr << "quadgrasp: error: out of memory (lower the work: --max-faces, --max-surfaces, "
                 "--max-postures)\n";
    return kExitInternalError;
  } catch (const std::exception& e) {
    std::cerr << "quadgrasp: error: internal: " << e.what() << "\n";
    return kExitInternalError;
  }
}
