#include "common.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "quadgrasp/core/error.hpp"

namespace quadgrasp::cli {

void add_mesh_options(CLI::App& command, MeshOptions& options, bool mesh_optional) {
  CLI::Option* mesh =
      command.add_option("mesh", options.path, "Object mesh file (any format Assimp reads)");
  if (!mesh_optional) mesh->required();
  command
      .add_option("--unit", options.unit,
                  "Length unit of the mesh file: m, cm, mm or in (default: m, with a warning "
                  "when the object's size is implausible)")
      ->check(CLI::IsMember({"m", "cm", "mm", "in"}));
  command.add_option("--scale", options.scale, "Extra scale factor applied after the unit")
      ->check(CLI::PositiveNumber);
  command.add_option("--density", options.density, "Object density, kg/m^3 (default 1000)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--max-faces", options.max_faces,
                  "Refuse meshes with more triangles (exit 3); 0: no limit (default 5000000, "
                  "about 4 GB of peak memory)")
      ->check(CLI::NonNegativeNumber);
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
  input.topology = compute_topology(input.loaded.mesh);
  input.report = describe_mesh(input.loaded, input.topology, density);
  print_warnings(input.report.warnings);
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

void add_tolerance_option(CLI::App& command, double& tolerance) {
  command
      .add_option("--tolerance", tolerance,
                  "Segmentation tolerance: RMS distance of a surface's faces to its fit, metres "
                  "(default 0.0015)")
      ->check(CLI::PositiveNumber);
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "quadgrasp: warning: " << w << "\n";
}

void write_output(const std::string& path, const std::string& text) {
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
