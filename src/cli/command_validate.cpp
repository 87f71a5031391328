// `quadgrasp validate MESH [--grasps PLAN.json]`: a close, lift and shake test of the best
// planned grasps in MuJoCo (library: quadgrasp/simulation/validate.hpp). Without --grasps
// the mesh is planned first (plan_grasps, the same options as `quadgrasp plan`).
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/hash.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/validation_context.hpp"
#include "quadgrasp/output/validation_json.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/simulation/from_plan.hpp"
#include "quadgrasp/simulation/validate.hpp"

namespace quadgrasp::cli {
namespace {

constexpr int kDefaultTop = 5;
constexpr int kDefaultDirections = 6;

struct Options {
  MeshOptions mesh;
  std::string grasps;
  double tolerance = kDefaultSegmentationTolerance;
  std::string gripper = kDefaultGripperPreset;
  int top = kDefaultTop;
  int directions = kDefaultDirections;
  double grip_force = -1.0;
  double mass = -1.0;
  int jobs = 1;
  std::string out;
  std::string protocol = "shake";
  std::string decomposition_cache;
  bool force = false;
  ValidationSettings settings;
  // Angles the user gives in degrees (the library's defaults); settings holds radians.
  double shake_angle_deg = 5.0;
  double max_rotation_deg = 0.0;  // 0: the default, atan(friction) / 2
};

std::string summary(const std::vector<GraspValidation>& results, const ValidationScene& scene,
                    int tests, double seconds, int jobs) {
  std::ostringstream s;
  s << std::setprecision(3);
  s << "validate: " << results.size() << " grasps, " << tests << " tests in " << seconds << " s ("
    << (seconds > 0 ? tests / seconds : 0.0) << " tests/s on " << jobs << " job(s))\n";
  s << "object: " << scene.object_mass() << " kg, grip force " << scene.grip_force()
    << " N, hull/mesh volume " << scene.convexity().volume_ratio
    << (scene.convexity().concave
            ? " (concave: " + std::to_string(scene.coarse_parts()) + " convex parts" +
                  (scene.local_models() > 0
                       ? ", " + std::to_string(scene.local_models()) + " built around grasps"
                       : std::string()) +
                  "; results only where the parts are the mesh under the pads)"
            : std::string(" (convex: the mesh itself)"))
    << "\n";
  for (const GraspValidation& v : results) {
    std::map<std::string, int> counts;
    for (const DirectionResult& r : v.directions) ++counts[to_string(r.result)];
    s << "  rank " << v.rank << ": held " << v.held_fraction * 100.0 << "%";
    for (const auto& [name, count] : counts) s << ", " << name << " " << count;
    s << "\n";
  }
  return s.str();
}

}  // namespace

void register_validate_command(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto o = std::make_shared<Options>();
  ValidationSettings& s = o->settings;
  CLI::App* command = app.add_subcommand(
      "validate", "Test planned grasps in MuJoCo: close, lift 10 cm, shake, judge held/slipped");
  add_mesh_options(*command, o->mesh);
  command->add_option("--grasps", o->grasps,
                      "Grasps to test: the JSON `quadgrasp plan` writes (default: plan the "
                      "mesh first)");
  command
      ->add_option("--tolerance", o->tolerance,
                   "Planning without --grasps: segmentation tolerance, m (default 0.0015)")
      ->check(positive_finite());
  command->add_option("--gripper", o->gripper,
                      "Gripper: a preset (franka, robotiq_2f85, generic) or a YAML file "
                      "(default franka; use the one the plan used)");
  command->add_option("--top", o->top, "Test the best K feasible grasps (default 5)")
      ->check(positive_finite());
  command
      ->add_option("--directions", o->directions,
                   "Gravity directions per grasp: approach-down first (default 6)")
      ->check(positive_finite());
  command
      ->add_option("--grip-force", o->grip_force,
                   "Grip force per finger, N (default: the gripper's)")
      ->check(positive_finite());
  CLI::Option* mass =
      command->add_option("--mass", o->mass, "Object mass, kg (instead of --density)")
          ->check(positive_finite());
  mass->excludes(command->get_option("--density"));
  command->add_option("--jobs,-j", o->jobs, "Simulation threads (default 1)")
      ->check(positive_finite());
  command->add_option("--out,-o", o->out, "Write the JSON to this file instead of stdout");
  command
      ->add_option("--protocol", o->protocol,
                   "shake (lift and shake), tug (lift, hold, five tugs) or both (default shake)")
      ->check(CLI::IsMember({"shake", "tug", "both"}));
  command
      ->add_option("--tug-factor", s.tug_factor, "Tug force over the object's weight (default 1)")
      ->check(positive_finite());
  command->add_option("--decomposition-cache", o->decomposition_cache,
                      "Keep concave objects' convex decompositions in this directory (one file "
                      "per mesh and settings), so later runs do not decompose again");
  command->add_flag("--force", o->force,
                    "Validate --grasps even when the plan was made for another mesh, unit, "
                    "scale or gripper");
  // Test parameters (documented defaults in ValidationSettings).
  command->add_option("--timestep", s.timestep, "Simulation step, s (default 0.001)")
      ->check(positive_finite());
  command->add_option("--lift-height", s.lift_height, "Lift, m (default 0.1)")
      ->check(non_negative_finite());
  command->add_option("--shake-amplitude", s.shake_amplitude, "Shake amplitude, m (default 0.02)")
      ->check(non_negative_finite());
  command
      ->add_option("--shake-angle-deg,--shake-angle", o->shake_angle_deg,
                   "Shake angle, degrees (default 5)")
      ->check(non_negative_finite());
  command->add_option("--shake-frequency", s.shake_frequency, "Shake frequency, Hz (default 2)")
      ->check(positive_finite());
  command->add_option("--shake-duration", s.shake_duration, "Shake duration, s (default 1.5)")
      ->check(non_negative_finite());
  command
      ->add_option("--penetration-tolerance", s.penetration_tolerance,
                   "Pre-grasp penetration counted as collision, m (default 0.001)")
      ->check(non_negative_finite());
  command
      ->add_option("--width-tolerance", s.width_tolerance,
                   "Closed vs planned width allowed, m (default 0.003)")
      ->check(non_negative_finite());
  command
      ->add_option("--max-displacement", s.max_displacement,
                   "Held: object moved less than this on the pads, m (default a quarter of the "
                   "smaller pad side)")
      ->check(positive_finite());
  command
      ->add_option("--max-rotation-deg,--max-rotation", o->max_rotation_deg,
                   "Held: object turned less than this on the pads, degrees (default "
                   "atan(friction)/2)")
      ->check(positive_finite());

  runners.push_back([command, o]() {
    if (!command->parsed()) return -1;
    // The gripper first: a bad gripper file fails fast, before any mesh or simulation work.
    Gripper gripper = load_gripper(o->gripper);
    std::vector<GraspPose> grasps;
    std::optional<PlanBinding> binding;
    if (!o->grasps.empty()) {
      const std::string text = read_text_file(o->grasps, "grasps file");
      binding = read_plan_binding(text, o->grasps);
      for (const PlanEntry& p : read_planned_grasps(text, o->grasps))
        if (p.feasible) grasps.push_back(p.pose);
      std::stable_sort(grasps.begin(), grasps.end(),
                       [](const GraspPose& a, const GraspPose& b) { return a.rank < b.rank; });
      if (grasps.size() > static_cast<size_t>(o->top)) grasps.resize(static_cast<size_t>(o->top));
      if (grasps.empty()) {
        std::cerr << "quadgrasp: error: " << o->grasps << ": no feasible grasp to validate\n";
        return static_cast<int>(kExitNoGrasp);
      }
    }

    const LoadedMesh loaded = load_mesh_from_options(o->mesh);
    const Topology topology = compute_topology(loaded.mesh);
    ValidationContext context;
    context.mesh = describe_mesh(loaded, topology, o->mesh.density);
    print_warnings(context.mesh.warnings);
    if (!context.mesh.watertight)
      print_warnings({"the mesh is not watertight: its mass and inertia are estimates"});
    if (!(context.mesh.mass.mass > 0.0))
      throw InputError(context.mesh.load.file, "the mesh encloses no volume: cannot simulate it");
    if (!o->grasps.empty()) {
      // A plan is only valid for the mesh, unit, scale and gripper it was made for.
      if (!binding) {
        print_warnings({o->grasps + " records no mesh or gripper binding: not checked"});
      } else if (const std::vector<std::string> differences = binding_differences(
                     *binding, binding_of(context.mesh, mesh_hash(loaded.mesh), gripper));
                 !differences.empty()) {
        std::string list;
        for (const std::string& d : differences) list += (list.empty() ? "" : "; ") + d;
        if (!o->force) {
          std::cerr << "quadgrasp: error: " << o->grasps
                    << " was planned for other inputs: " << list
                    << " (use the plan's inputs, or --force)\n";
          return static_cast<int>(kExitUsage);
        }
        print_warnings({"--force: " + o->grasps + " was planned for other inputs: " + list});
      }
    }
    ObjectModelOptions model_options;
    model_options.density = o->mesh.density;
    if (o->mass > 0.0) model_options.mass = o->mass;
    const ObjectModel object =
        build_object_model(loaded.mesh, topology, context.mesh.mass, model_options);
    warn_if_larger_than_gripper(object, gripper);
    if (o->grasps.empty()) {
      PlanOptions plan_options;
      plan_options.segmentation.tolerance = o->tolerance;
      const auto plan_start = std::chrono::steady_clock::now();
      const Plan plan = plan_grasps(object, gripper, plan_options);
      grasps = grasp_poses(plan, o->top);
      std::cerr
          << "validate: planned " << plan.grasps.size() << " postures, " << plan.feasible_count()
          << " feasible, in " << std::setprecision(3)
          << std::chrono::duration<double>(std::chrono::steady_clock::now() - plan_start).count()
          << " s\n";
      if (grasps.empty()) {
        std::cerr << "quadgrasp: error: " << context.mesh.load.file
                  << ": the planner found no feasible grasp to validate\n";
        return static_cast<int>(kExitNoGrasp);
      }
    }
    ValidationSettings settings = o->settings;
    settings.shake_angle = o->shake_angle_deg / kDegreesPerRadian;
    settings.max_rotation = o->max_rotation_deg / kDegreesPerRadian;
    settings.protocol = parse_protocol(o->protocol);
    settings.grip_force = o->grip_force;

    const auto start = std::chrono::steady_clock::now();
    const ValidationScene scene = build_validation_scene(
        object, gripper, settings, std::make_shared<DecompositionCache>(o->decomposition_cache));
    const std::vector<GraspValidation> results =
        validate_grasps(scene, grasps, o->directions, o->jobs);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    gripper.grip_force = scene.grip_force();
    context = make_validation_context(context.mesh, gripper, scene, settings,
                                      o->grasps.empty() ? "plan" : o->grasps);
    int tests = 0;
    for (const GraspValidation& v : results) tests += static_cast<int>(v.directions.size());
    std::cerr << summary(results, scene, tests, seconds, o->jobs);
    write_output(o->out, dump_json(validation_to_json(results, context)));
    return static_cast<int>(kExitOk);
  });
}

}  // namespace quadgrasp::cli
