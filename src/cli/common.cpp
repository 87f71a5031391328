#include "common.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <sstream>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/hand_frame.hpp"

namespace quadgrasp::cli {
namespace {

// The number the text holds in full, or NaN.
double parse_number(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nan("");
  return value;
}

}  // namespace

const CLI::Validator& positive_finite() {
  static const CLI::Validator check(
      [](std::string& text) -> std::string {
        const double v = parse_number(text);
        return std::isfinite(v) && v > 0.0 ? "" : "must be a positive finite number, not " + text;
      },
      "POSITIVE");
  return check;
}

const CLI::Validator& non_negative_finite() {
  static const CLI::Validator check(
      [](std::string& text) -> std::string {
        const double v = parse_number(text);
        return std::isfinite(v) && v >= 0.0 ? "" : "must be a finite number >= 0, not " + text;
      },
      "NONNEGATIVE");
  return check;
}

void add_mesh_options(CLI::App& command, MeshOptions& options, bool mesh_optional) {
  CLI::Option* mesh =
      command.add_option("mesh", options.path, "Object mesh file (any format Assimp reads)");
  if (!mesh_optional) mesh->required();
  command
      .add_option("--unit", options.unit,
                  "Length unit of the mesh file: m, cm, mm or in, any case (default: m; an "
                  "object too large for metres is refused, exit 3, unless --unit m is given)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return parse_length_unit(text) ? "" : "must be m, cm, mm or in, not " + text;
          },
          "{m,cm,mm,in}"));
  command.add_option("--scale", options.scale, "Extra scale factor applied after the unit")
      ->check(positive_finite());
  command.add_option("--density", options.density, "Object density, kg/m^3 (default 1000)")
      ->check(positive_finite());
  command
      .add_option("--max-faces", options.max_faces,
                  "Refuse meshes with more triangles (exit 3); 0: no limit (default 5000000, "
                  "about 4 GB of peak memory)")
      ->check(non_negative_finite());
}

LoadedMesh load_mesh_from_options(const MeshOptions& options) {
  LoadOptions load;
  if (!options.unit.empty()) load.unit = parse_length_unit(options.unit);
  load.scale = options.scale;
  load.max_faces = options.max_faces;
  return load_mesh(options.path, load);
}

MeshInput describe_mesh_input(LoadedMesh loaded, double density) {
  MeshInput input{std::move(loaded), {}, {}};
  if (input.loaded.topology) {  // the loader's, of this very mesh
    input.topology = std::move(*input.loaded.topology);
    input.loaded.topology.reset();
  } else {
    input.topology = compute_topology(input.loaded.mesh);
  }
  input.report = describe_mesh(input.loaded, input.topology, density);
  print_warnings(input.report.warnings);
#if defined(__GLIBC__)
  // Give the loader's freed memory back to the system: glibc keeps freed heap below the
  // last block in use, and the importer's buffers and the weld's tables lie under the mesh
  // (at 1M faces about 75 MB of the plan's peak). malloc_trim(3).
  malloc_trim(0);
#endif
  return input;
}

MeshInput read_mesh_input(const MeshOptions& options) {
  return describe_mesh_input(load_mesh_from_options(options), options.density);
}

void add_gripper_option(CLI::App& command, std::string& gripper, const std::string& extra_help) {
  command.add_option("--gripper", gripper,
                     "Gripper: a preset (franka, robotiq_2f85, generic) or a YAML file (default "
                     "franka" +
                         extra_help + ")");
}

void add_hand_frame_option(CLI::App& command, std::string& hand_frame) {
  std::string names;
  for (const std::string& n : hand_frame_names()) names += (names.empty() ? "" : ", ") + n;
  command.add_option("--hand-frame", hand_frame,
                     "Also write each grasp's `hand` pose: the pose of this URDF link (" + names +
                         ") for a motion planner; must match --gripper");
}

void add_tolerance_option(CLI::App& command, double& tolerance) {
  command
      .add_option("--tolerance", tolerance,
                  "Segmentation tolerance: RMS distance of a surface's faces to its fit, metres "
                  "(default 0.0015)")
      ->check(positive_finite());
}

void warn_if_larger_than_gripper(const ObjectModel& object, const Gripper& gripper) {
  const double narrowest = principal_extents(object).minCoeff();
  if (narrowest > kFarLargerThanOpening * gripper.max_width) {
    constexpr double kMillimetresPerMetre = 1000.0;
    print_warnings(
        {"the object is " +
         std::to_string(static_cast<long long>(narrowest * kMillimetresPerMetre)) +
         " mm across along its shortest principal axis, far more than the gripper opens (" +
         std::to_string(static_cast<long long>(gripper.max_width * kMillimetresPerMetre)) +
         " mm): only a thinner part of it (a handle, leg, rim or edge) can fit between the "
         "pads (is --unit right?)"});
  }
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "quadgrasp: warning: " << w << "\n";
}

CandidateOptions WorkLimits::candidate_options() const {
  CandidateOptions options;
  options.max_surfaces = static_cast<std::size_t>(max_surfaces);
  options.max_postures = static_cast<std::size_t>(max_postures);
  return options;
}

void add_work_limit_options(CLI::App& command, WorkLimits& limits) {
  command
      .add_option("--max-surfaces", limits.max_surfaces,
                  "Stop (exit 6) when the segmentation has more surfaces; 0: no bound "
                  "(default " +
                      std::to_string(kDefaultMaxSurfaces) + ")")
      ->check(non_negative_finite());
  command
      .add_option("--max-postures", limits.max_postures,
                  "Stop (exit 6) at more grasp postures; 0: no bound (default " +
                      std::to_string(kDefaultMaxPostures) + ", about 3 KB of JSON each)")
      ->check(non_negative_finite());
  command
      .add_option("--max-output-mb", limits.max_output_mb,
                  "Refuse (exit 6) to write a JSON larger than this many megabytes; 0: no bound "
                  "(default 256)")
      ->check(non_negative_finite());
}

void write_output(const std::string& path, const std::string& text, double max_megabytes) {
  constexpr double kBytesPerMegabyte = 1e6;
  if (max_megabytes > 0.0 && static_cast<double>(text.size()) > max_megabytes * kBytesPerMegabyte)
    throw WorkLimitError("the output would be " +
                         std::to_string(static_cast<long long>(text.size() / kBytesPerMegabyte)) +
                         " MB, more than --max-output-mb " +
                         std::to_string(static_cast<long long>(max_megabytes)));
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "cannot open output file for writing");
  out << text;
  if (!out) throw InputError(path, "writing the output file failed");
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "reading the " + what + " failed");
  return text.str();
}

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  const std::string text = read_text_file(path, what);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
}

void write_viewer(const std::string& path, const TriangleMesh& mesh,
                  const Segmentation& segmentation, const ViewerInput& input) {
  if (path == "-") throw InputError(path, "the viewer page needs a file name");
  write_output(path,
               viewer_html(mesh, segmentation, input, load_viewer_scripts(default_three_js_dir())));
}

}  // namespace quadgrasp::cli
