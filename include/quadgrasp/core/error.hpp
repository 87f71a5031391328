// Errors the library reports, and the exit status the CLI maps each to.
//
// The library never prints and never exits: it throws one of these (or returns warnings in
// its results), and the CLI turns them into a message on stderr and a documented status.
#pragma once

#include <stdexcept>
#include <string>

namespace quadgrasp {

/// Exit statuses of the `quadgrasp` program (documented in the README).
enum ExitStatus : int {
  kExitOk = 0,
  kExitInternalError = 1,  ///< a bug: an unexpected exception
  kExitUsage = 2,          ///< bad command line: unknown option, missing or invalid value
  kExitInputError = 3,     ///< an input file (mesh, grasps) is missing, unreadable or invalid
  kExitConfigError = 4,    ///< a gripper file or preset is unknown or invalid
  kExitNoGrasp = 5,        ///< planning ran but found no feasible grasp
  kExitWorkLimit = 6,      ///< a bound on the work was hit (surfaces, postures, output size)
};

/// An input file is missing, unreadable, of an unknown format or holds invalid data.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& problem)
      : std::runtime_error(file.empty() ? problem : file + ": " + problem),
        file_(file),
        problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string problem_;
};

/// A configuration (gripper file or preset, option value) is invalid; names the key.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

/// The input would take more work than a bound allows (too many surfaces or postures, too
/// large an output); names the bound and the option that raises it.
class WorkLimitError : public std::runtime_error {
 public:
  explicit WorkLimitError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace quadgrasp
