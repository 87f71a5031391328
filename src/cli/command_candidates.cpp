// `quadgrasp candidates MESH [--unit U] [--gripper G] [--tolerance T] [--out FILE]`: every
// grasp posture candidate of the segmented mesh, realisable or not, with why not, as JSON.
#include <map>
#include <memory>

#include "common.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/output/candidates_json.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/segmentation_json.hpp"
#include "quadgrasp/screening/screen.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::cli {

namespace {

nlohmann::json summary(const std::vector<Candidate>& candidates) {
  std::map<std::string, int> by_rejection;
  int feasible = 0;
  for (const Candidate& c : candidates) {
    if (c.feasible()) {
      ++feasible;
    } else {
      ++by_rejection[to_string(c.rejection)];
    }
  }
  nlohmann::json j;
  j["total"] = candidates.size();
  j["feasible"] = feasible;
  j["rejected"] = by_rejection;
  return j;
}

}  // namespace

void register_candidates_command(CLI::App& app, std::vector<CommandRunner>& runners) {
  struct Options {
    MeshOptions mesh;
    std::string gripper = kDefaultGripperPreset;
    double tolerance = kDefaultSegmentationTolerance;
    std::string out;
    WorkLimits limits;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "candidates",
      "Grasp posture candidates on surface pairs and single surfaces, screened for the gripper "
      "(JSON: every posture, with the reason when it is not realisable)");
  add_mesh_options(*command, options->mesh);
  add_gripper_option(*command, options->gripper);
  add_tolerance_option(*command, options->tolerance);
  add_work_limit_options(*command, options->limits);
  command->add_option("--out,-o", options->out, "Write the JSON to this file instead of stdout");
  runners.push_back([command, options]() {
    if (!command->parsed()) return -1;
    // The gripper first: a bad gripper file fails fast, before any mesh work.
    const Gripper gripper = load_gripper(options->gripper);
    const MeshInput input = read_mesh_input(options->mesh);
    const auto& [loaded, topology, report] = input;
    SegmentationOptions segmentation_options;
    segmentation_options.tolerance = options->tolerance;
    ObjectModelOptions model_options;
    model_options.with_hull = false;  // only validation reads it
    const ObjectModel object =
        build_object_model(loaded.mesh, topology, report.mass, model_options);
    warn_if_larger_than_gripper(object, gripper);
    const Segmentation segmentation = segment(object.mesh(), object.topology, segmentation_options);
    const std::vector<Candidate> candidates = plan_candidates(
        object, segmentation.surfaces, gripper, options->limits.candidate_options());

    nlohmann::json out;
    out["mesh"] = to_json(report);
    out["gripper"] = to_json(gripper);
    out["tolerance"] = segmentation.tolerance;
    nlohmann::json surfaces = nlohmann::json::array();
    for (const Surface& s : segmentation.surfaces) surfaces.push_back(to_json(s));
    out["surfaces"] = surfaces;
    out["candidates"] = candidates_to_json(candidates, gripper);
    out["summary"] = summary(candidates);
    write_output(options->out, dump_json(out), options->limits.max_output_mb);
    return static_cast<int>(kExitOk);
  });
}

}  // namespace quadgrasp::cli
