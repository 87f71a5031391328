// `quadgrasp view MESH [--grasps PLAN.json] [--validation VAL.json] [--top K] --out VIEW.html`:
// the grasp viewer page (library: quadgrasp/output/viewer_html.hpp). The mesh is segmented
// with the plan's tolerance (else --tolerance), as the plan segmented it.
#include <filesystem>
#include <memory>

#include "common.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::cli {

void register_view_command(CLI::App& app, std::vector<CommandRunner>& runners) {
  struct Options {
    MeshOptions mesh;
    std::string grasps;
    std::string validation;
    double tolerance = kDefaultSegmentationTolerance;
    int top = kDefaultViewerTop;
    std::string out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "view",
      "Write a self-contained HTML page (three.js inlined, works offline) showing the object "
      "by surface and the planned grasps");
  add_mesh_options(*command, options->mesh);
  command->add_option("--grasps", options->grasps, "A `quadgrasp plan` result (JSON) to show");
  command->add_option("--validation", options->validation,
                      "A `quadgrasp validate` result (JSON): each grasp's verdict");
  add_tolerance_option(*command, options->tolerance);
  command
      ->add_option("--top", options->top,
                   "How many of the best feasible grasps the page draws and lists (default 10)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--out,-o", options->out, "The HTML file to write")->required();
  runners.push_back([command, options]() {
    if (!command->parsed()) return -1;
    ViewerInput input;
    input.top = options->top;
    input.plan_source = options->grasps;
    input.validation_source = options->validation;
    if (!options->grasps.empty()) input.plan = read_json_file(options->grasps, "grasps file");
    if (!options->validation.empty())
      input.validation = read_json_file(options->validation, "validation file");
    const MeshInput mesh = read_mesh_input(options->mesh);
    input.title = std::filesystem::path(mesh.report.load.file).filename().string();
    SegmentationOptions segmentation;
    segmentation.tolerance = options->tolerance;
    if (input.plan.is_object() && input.plan.contains("tolerance")) {
      if (!input.plan["tolerance"].is_number() || !(input.plan["tolerance"].get<double>() > 0.0))
        throw InputError(options->grasps, "\"tolerance\" is not a positive number");
      segmentation.tolerance = input.plan["tolerance"].get<double>();
    }
    write_viewer(options->out, mesh.loaded.mesh,
                 segment(mesh.loaded.mesh, mesh.topology, segmentation), input);
    return static_cast<int>(kExitOk);
  });
}

}  // namespace quadgrasp::cli
