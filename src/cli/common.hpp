// What every `quadgrasp` command shares: the mesh options, warnings to stderr, results to
// stdout or the --out file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/model/object_model.hpp"
#include "quadgrasp/output/viewer_html.hpp"

namespace quadgrasp::cli {

/// Option checks with short messages (CLI11's own print the range as 300-digit numbers):
/// a finite number > 0, and a finite number >= 0.
const CLI::Validator& positive_finite();
const CLI::Validator& non_negative_finite();

/// Options of every command that reads a mesh.
struct MeshOptions {
  std::string path;
  std::string unit;  ///< empty: metres, with a warning if the size is implausible
  double scale = 1.0;
  double density = kDefaultDensity;
  long max_faces = kDefaultMaxFaces;
};

/// Adds MESH (positional; required unless mesh_optional), --unit, --scale, --density,
/// --max-faces.
void add_mesh_options(CLI::App& command, MeshOptions& options, bool mesh_optional = false);

/// Reads the mesh as the options say; throws InputError or a usage CLI::ValidationError.
LoadedMesh load_mesh_from_options(const MeshOptions& options);

/// A mesh read for a command: the cleaned mesh, its topology and its check report.
struct MeshInput {
  LoadedMesh loaded;
  Topology topology;
  MeshReport report;
};

/// Reads the mesh (or `loaded` when given), computes its topology and report, and prints the
/// report's warnings to stderr.
MeshInput read_mesh_input(const MeshOptions& options);
MeshInput describe_mesh_input(LoadedMesh loaded, double density);

/// Bounds on the work of the commands that generate postures.
inline constexpr double kDefaultMaxOutputMegabytes = 256.0;
struct WorkLimits {
  long max_surfaces = static_cast<long>(kDefaultMaxSurfaces);
  long max_postures = static_cast<long>(kDefaultMaxPostures);
  double max_output_mb = kDefaultMaxOutputMegabytes;
  /// The candidate generator's options with these bounds.
  CandidateOptions candidate_options() const;
};

/// --max-surfaces, --max-postures, --max-output-mb.
void add_work_limit_options(CLI::App& command, WorkLimits& limits);

/// Prints a warning when even the object's narrowest principal extent is more than
/// kFarLargerThanOpening times the gripper's largest opening: at most a thinner part fits.
inline constexpr double kFarLargerThanOpening = 2.0;
void warn_if_larger_than_gripper(const ObjectModel& object, const Gripper& gripper);

/// --gripper FILE|PRESET (default franka).
void add_gripper_option(CLI::App& command, std::string& gripper,
                        const std::string& extra_help = "");

/// --hand-frame LINK: also give each grasp's pose of a robot description's hand link.
void add_hand_frame_option(CLI::App& command, std::string& hand_frame);

/// --tolerance METRES: the segmentation tolerance.
void add_tolerance_option(CLI::App& command, double& tolerance);

/// Prints each warning to stderr as "quadgrasp: warning: ...".
void print_warnings(const std::vector<std::string>& warnings);

/// Writes text to the file at path, or to stdout when path is empty or "-".
/// Throws InputError if the file cannot be written, WorkLimitError if the text is larger
/// than max_megabytes (0: no bound) (nothing is written then).
void write_output(const std::string& path, const std::string& text, double max_megabytes = 0.0);

/// The text of the file at path; throws InputError naming it as `what` ("grasps file").
std::string read_text_file(const std::string& path, const std::string& what);

/// The JSON in the file at path; throws InputError for an unreadable file or invalid JSON.
nlohmann::json read_json_file(const std::string& path, const std::string& what);

/// Writes the viewer page (quadgrasp/output/viewer_html.hpp) to path, three.js read from
/// default_three_js_dir(). Throws InputError for "-", a missing three.js or an unwritable file.
void write_viewer(const std::string& path, const TriangleMesh& mesh,
                  const Segmentation& segmentation, const ViewerInput& input);

/// A command: its name registers it; run() is called after parsing and returns the exit status.
using CommandRunner = std::function<int()>;

void register_info_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_formats_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_example_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_segment_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_candidates_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_validate_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_plan_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_batch_command(CLI::App& app, std::vector<CommandRunner>& runners);
void register_view_command(CLI::App& app, std::vector<CommandRunner>& runners);

}  // namespace quadgrasp::cli
