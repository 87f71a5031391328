// `quadgrasp segment MESH [--tolerance METRES | --surfaces N] [--out FILE] [--colored FILE.ply]`:
// the piecewise quadric approximation as JSON.
#include <memory>
#include <stdexcept>

#include "common.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/segmentation_json.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::cli {

void register_segment_command(CLI::App& app, std::vector<CommandRunner>& runners) {
  struct Options {
    MeshOptions mesh;
    double tolerance = kDefaultSegmentationTolerance;
    int surfaces = 0;
    std::string out;
    std::string colored;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "segment", "Approximate a mesh piecewise by planes and quadric surfaces (JSON)");
  add_mesh_options(*command, options->mesh);
  CLI::Option* tolerance =
      command
          ->add_option("--tolerance", options->tolerance,
                       "Approximation tolerance: RMS distance of a surface's faces to its fit, "
                       "metres (default 0.0015)")
          ->check(positive_finite());
  CLI::Option* surfaces =
      command
          ->add_option(
              "--surfaces", options->surfaces,
              "Cut the merge tree at this many surfaces instead of at the tolerance (more where a "
              "surface would not fit the mesh: docs/segmentation.md)")
          ->check(positive_finite());
  tolerance->excludes(surfaces);
  command->add_option("--out,-o", options->out, "Write the JSON to this file instead of stdout");
  command->add_option("--colored", options->colored,
                      "Also write the mesh coloured by surface to this PLY file");
  runners.push_back([command, options]() {
    if (!command->parsed()) return -1;
    const MeshInput input = read_mesh_input(options->mesh);
    const auto& [loaded, topology, report] = input;
    SegmentationOptions segmentation_options;
    segmentation_options.tolerance = options->tolerance;
    segmentation_options.surface_count = options->surfaces;
    const Segmentation segmentation = segment(loaded.mesh, topology, segmentation_options);
    write_output(options->out, dump_json(to_json(report, segmentation)));
    if (!options->colored.empty()) {
      const std::string ply =
          colored_ply(loaded.mesh, segmentation.face_surface, surface_colors(segmentation));
      if (options->colored == "-")
        throw InputError(options->colored, "--colored needs a file name");
      write_output(options->colored, ply);
    }
    return static_cast<int>(kExitOk);
  });
}

}  // namespace quadgrasp::cli
