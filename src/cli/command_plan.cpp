// `quadgrasp plan [MESH] [--unit U] [--gripper FILE|PRESET] [--tolerance T] [--top K]
// [--mass KG] [--contacts fitted|mesh] [--postures paper|search]
// [--support none|lowest|NX,NY,NZ,D] [--support-clearance M] [--duplicate-distance M]
// [--duplicate-angle DEG] [--all-postures] [--out FILE] [--scene FILE.glb] [--html VIEW.html]`:
// segment, generate, search, screen, rate, rank.
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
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
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/model/object_model.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/plan_json.hpp"
#include "quadgrasp/output/scene_glb.hpp"
#include "quadgrasp/plan/plan.hpp"

namespace quadgrasp::cli {
namespace {

// "(x, y, z)" with `decimals` after the point: the summary's poses, which the shortest
// round-trip form would print as 17 digits of noise on a symmetric object.
std::string rounded_triple(const Eigen::Vector3d& v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << "(";
  const double scale = std::pow(10.0, decimals);
  for (int k = 0; k < 3; ++k) {
    const double x = std::round(v(k) * scale) / scale;
    o << (k ? ", " : "") << (x == 0.0 ? 0.0 : x);  // no "-0.0"
  }
  o << ")";
  return o.str();
}

// --jobs above this is surely a typo (threads, not objects).
constexpr int kMaxPlanJobs = 256;

constexpr int kDefaultTop = 5;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

// "NX,NY,NZ,D": four numbers, a non-zero normal. Empty when valid, else the reason.
std::optional<SupportPlane> parse_plane(const std::string& text, std::string& error) {
  std::istringstream in(text);
  std::array<double, 4> v{};
  char comma = 0;
  for (size_t i = 0; i < 4; ++i) {
    if (!(in >> v[i]) || (i < 3 && (!(in >> comma) || comma != ','))) {
      error = "expected none, lowest or NX,NY,NZ,D (four numbers), got '" + text + "'";
      return std::nullopt;
    }
  }
  in >> std::ws;
  const Eigen::Vector3d n(v[0], v[1], v[2]);
  if (!in.eof() || !n.allFinite() || !std::isfinite(v[3]) || !(n.norm() > 0.0)) {
    error = "the support plane needs four finite numbers and a non-zero normal, got '" + text + "'";
    return std::nullopt;
  }
  return support_plane(n, v[3]);
}

std::string support_validator(const std::string& text) {
  if (text == "none" || text == "lowest") return {};
  std::string error;
  parse_plane(text, error);
  return error;
}

LoadedMesh load_plan_mesh(const MeshOptions& options) {
  if (!options.path.empty()) return load_mesh_from_options(options);
  const std::string demo = demo_model_path();
  if (!demo.empty()) {
    MeshOptions demo_options = options;
    demo_options.path = demo;
    if (demo_options.unit.empty()) demo_options.unit = "m";
    return load_mesh_from_options(demo_options);
  }
  // No data directory (an unusual install): the generator the shipped model was made with.
  LoadedMesh generated;
  generated.mesh = scaled(make_flattened_bottle(), options.scale);
  generated.report.file = "<generated demo bottle>";
  generated.report.format = "generated";
  generated.report.unit_assumed = false;
  return generated;
}

// total_s: from the start to the written output (the JSON's total_s ends before the JSON).
std::string summary(const Plan& plan, int top, double total_s) {
  std::ostringstream s;
  s << std::setprecision(4);
  std::map<std::string, int> by_kind, by_rejection;
  for (const PlannedGrasp& g : plan.grasps) {
    ++by_kind[to_string(g.candidate.kind)];
    if (!g.candidate.feasible()) ++by_rejection[to_string(g.candidate.rejection)];
  }
  int searched = 0;
  std::map<std::string, int> by_class;
  for (const PlannedGrasp& g : plan.grasps) {
    if (g.candidate.feasible() && g.candidate.placement == Placement::kSearched) ++searched;
    if (g.distinct() && g.rating) ++by_class[to_string(g.rating->hold_class)];
  }
  s << "quadgrasp: plan: " << plan.segmentation.surfaces.size() << " surfaces, "
    << plan.grasps.size() << " postures, " << plan.feasible_count() << " feasible (" << searched
    << " at searched placements), " << plan.distinct_count() << " distinct (" << plan.pairs_rated
    << " distinct contact pairs rated, " << plan.placements_screened << " placements screened)\n";
  s << "quadgrasp: distinct by hold class:";
  if (by_class.empty()) s << " none";
  for (const auto& [k, n] : by_class) s << " " << k << " " << n;
  s << "\n";
  // Feasible grasps that hold nothing are listed all the same: say so, it is easy to miss.
  double best_mass = 0.0;
  bool any_closure = false, any_holding = false;
  for (const PlannedGrasp& g : plan.grasps)
    if (g.distinct() && g.rating) {
      best_mass = std::max(best_mass, g.rating->max_mass_approach_down);
      best_mass = std::max(best_mass, g.rating->max_mass);
      any_closure = any_closure || g.rating->force_closure;
      any_holding = any_holding || g.rating->hold_class != HoldClass::kNone;
    }
  if (plan.distinct_count() > 0 && !any_holding)
    s << "quadgrasp: warning: no feasible grasp holds the object's weight (hold class none for "
         "each; the most any holds is "
      << best_mass << " kg of " << plan.mass << " kg"
      << (any_closure ? "" : ", and none has force closure: every score is 0")
      << "): check --mass, the gripper's grip_force and friction\n";
  s << "quadgrasp: by kind:";
  for (const auto& [k, n] : by_kind) s << " " << k << " " << n;
  s << "\nquadgrasp: rejected:";
  if (by_rejection.empty()) s << " none";
  for (const auto& [k, n] : by_rejection) s << " " << k << " " << n;
  s << "\n";
  int shown = 0;
  for (const PlannedGrasp& g : plan.grasps) {
    if (shown >= top || !g.distinct() || !g.rating) break;
    const GraspRating& r = *g.rating;
    s << "quadgrasp: #" << g.rank << " " << to_string(g.candidate.kind) << " surfaces";
    for (int id : g.candidate.surfaces) s << " " << id;
    s << " (" << to_string(g.candidate.placement) << " placement, " << g.alternatives
      << " alternatives): score " << r.score << ", width " << g.candidate.width * 1000
      << " mm, TCP at " << rounded_triple(1000.0 * g.candidate.tcp.translation(), 1)
      << " mm approaching " << rounded_triple(g.candidate.tcp.linear().col(2), 2) << ", hold class "
      << to_string(r.hold_class) << ": holds up to " << r.max_mass * 1000
      << " g in every orientation, " << r.max_mass_approach_down * 1000
      << " g approaching down (object " << plan.mass * 1000 << " g); CoM may be "
      << r.max_com_offset * 1000 << " mm off the grasp line (is " << r.com_offset * 1000 << " mm)";
    if (!std::isnan(g.candidate.support_clearance))
      s << "; " << g.candidate.support_clearance * 1000 << " mm above the support";
    s << "\n";
    ++shown;
  }
  s << "quadgrasp: time " << total_s << " s (load " << plan.timing.load_s << ", model "
    << plan.timing.model_s << ", segment " << plan.timing.segment_s << ", candidates "
    << plan.timing.candidates_s << ", rating " << plan.timing.rating_s << ", output "
    << total_s - plan.timing.total_s << ")\n";
  return s.str();
}

}  // namespace

void register_plan_command(CLI::App& app, std::vector<CommandRunner>& runners) {
  struct Options {
    MeshOptions mesh;
    std::string gripper = kDefaultGripperPreset;
    double tolerance = kDefaultSegmentationTolerance;
    int top = kDefaultTop;
    double mass = 0.0;
    std::string out;
    std::string scene;
    std::string hand_frame;
    std::string html;
    std::string contacts = "mesh";
    std::string postures = "search";
    std::string weight_model = "patch";
    std::string support = "none";
    double support_clearance = ScreeningOptions{}.support_clearance;
    double duplicate_distance = PlanOptions{}.duplicate_distance;
    double duplicate_angle_deg = PlanOptions{}.duplicate_angle / kDegree;
    bool all_postures = false;
    bool exact_weight = false;
    int jobs = 1;
    WorkLimits limits;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "plan",
      "Plan grasps: segment, generate and screen postures, rate them (soft-contact force "
      "closure), rank them (JSON; without MESH, the demo model that ships with quadgrasp)");
  add_mesh_options(*command, options->mesh, /*mesh_optional=*/true);
  add_gripper_option(*command, options->gripper);
  add_tolerance_option(*command, options->tolerance);
  add_hand_frame_option(*command, options->hand_frame);
  command
      ->add_option("--top", options->top,
                   "How many of the best distinct grasps the summary shows, the JSON lists "
                   "and the scene draws (default 5)")
      ->check(non_negative_finite());
  command
      ->add_option("--mass", options->mass,
                   "Object mass, kg (default: the mesh's volume x --density)")
      ->check(positive_finite());
  add_work_limit_options(*command, options->limits);
  command
      ->add_option("--contacts", options->contacts,
                   "Where the pads touch: mesh (the mesh under each pad; the paper's closed "
                   "forms where a pad lies wholly on its fitted patch) or fitted (the paper's "
                   "contacts on the fitted surfaces); default mesh")
      ->check(CLI::IsMember({"fitted", "mesh"}));
  command
      ->add_option("--postures", options->postures,
                   "search: search placements around the paper's postures, with the wall and "
                   "antipodal generators (default); paper: the paper's postures, generators and "
                   "fitted contacts only")
      ->check(CLI::IsMember({"paper", "search"}));
  command
      ->add_option("--weight-model", options->weight_model,
                   "How a pad resists the weight's moment in the weight check: patch (its "
                   "centre of pressure moves within its contact region, default) or point (the "
                   "soft-finger point contact of the score); --postures paper implies point")
      ->check(CLI::IsMember({"patch", "point"}));
  command
      ->add_option("--support", options->support,
                   "Support plane the object rests on: none (default), lowest (z = the mesh's "
                   "lowest z, normal +z) or NX,NY,NZ,D (the plane n.x = D, m, object frame)")
      ->check(CLI::Validator(support_validator, "PLANE"));
  command
      ->add_option("--support-clearance", options->support_clearance,
                   "How far every gripper part stays above the support plane, m (default 0.002)")
      ->check(non_negative_finite());
  command
      ->add_option("--duplicate-distance", options->duplicate_distance,
                   "Near-duplicates: TCPs within this distance, m (default 0.01)")
      ->check(non_negative_finite());
  command
      ->add_option("--duplicate-angle", options->duplicate_angle_deg,
                   "Near-duplicates: approach axes within this angle, degrees (default 20)")
      ->check(CLI::Range(0.0, 180.0));
  command->add_flag("--all-postures", options->all_postures,
                    "List every posture in the JSON (near-duplicates and rejected ones too), "
                    "not only the best --top distinct grasps");
  command->add_flag("--exact-weight", options->exact_weight,
                    "Give the listed grasps the exact per-finger weight figures, not the "
                    "conservative bounds where those decide the hold class (slower)");
  command
      ->add_option("--jobs,-j", options->jobs,
                   "Threads for the posture search's screening and the ratings (default 1); "
                   "the plan is the same for any number")
      ->check(CLI::Range(1, kMaxPlanJobs));
  command->add_option("--out,-o", options->out, "Write the JSON to this file instead of stdout");
  command->add_option("--scene", options->scene,
                      "Also write a GLB scene: the object coloured by surface and the gripper "
                      "at the best --top poses");
  command->add_option("--html", options->html,
                      "Also write the viewer page (as `quadgrasp view`): the object by surface "
                      "and the best --top grasps, self-contained HTML");
  runners.push_back([command, options]() {
    if (!command->parsed()) return -1;
    const auto start = std::chrono::steady_clock::now();
    const Gripper gripper = load_gripper(options->gripper);  // fail fast on a bad gripper
    PlanJsonOptions json_options;
    if (!options->hand_frame.empty())
      json_options.hand_frame = hand_frame(options->hand_frame, gripper);
    MeshInput input = describe_mesh_input(load_plan_mesh(options->mesh), options->mesh.density);
    const MeshReport& report = input.report;
    const double load_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!(report.mass.mass > 0.0) && options->mass <= 0.0)
      throw InputError(report.load.file,
                       "the mesh encloses no volume, so its mass is unknown: give --mass");
    ObjectModelOptions model_options;
    model_options.density = options->mesh.density;
    if (options->mass > 0.0) model_options.mass = options->mass;
    model_options.with_hull = false;  // only validation reads it
    // The model takes the mesh and its topology (no second copy of either: at 1M faces they
    // are 40 MB).
    const ObjectModel object = build_object_model(
        std::move(input.loaded.mesh), std::move(input.topology), report.mass, model_options);
    const double model_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - load_s;
    warn_if_larger_than_gripper(object, gripper);
    PlanOptions plan_options;
    plan_options.segmentation.tolerance = options->tolerance;
    plan_options.candidates = options->limits.candidate_options();
    plan_options = with_method(
        plan_options, PlanMethod{options->postures, options->contacts, options->weight_model});
    plan_options.exact_weight_top = options->all_postures ? -1 : options->top;
    plan_options.exact_weight_figures = options->exact_weight;
    plan_options.jobs = options->jobs;
    plan_options.screening.support_clearance = options->support_clearance;
    if (options->support == "lowest") {
      plan_options.screening.support = lowest_support(object.mesh());
    } else if (options->support != "none") {
      std::string error;
      plan_options.screening.support = parse_plane(options->support, error);
    }
    plan_options.duplicate_distance = options->duplicate_distance;
    plan_options.duplicate_angle = options->duplicate_angle_deg * kDegree;
    Plan plan = plan_grasps(object, gripper, plan_options);
    plan.timing.load_s = load_s;
    plan.timing.model_s = model_s;
    plan.timing.total_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!options->scene.empty()) {
      if (options->scene == "-") throw InputError(options->scene, "--scene needs a file name");
      write_plan_scene(options->scene, object.mesh(), plan, gripper, options->top);
    }
    json_options.top = options->top;
    json_options.all_postures = options->all_postures;
    json_options.mesh_hash = mesh_hash(object.mesh());
    const nlohmann::json plan_json = to_json(plan, report, gripper, json_options);
    if (!options->html.empty()) {
      ViewerInput view;
      view.title = std::filesystem::path(report.load.file).filename().string();
      view.plan = plan_json;
      view.top = options->top;
      write_viewer(options->html, object.mesh(), plan.segmentation, view);
    }
    write_output(options->out, dump_json(plan_json), options->limits.max_output_mb);
    const double total_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << summary(plan, options->top, total_s);
    return static_cast<int>(plan.feasible_count() > 0 ? kExitOk : kExitNoGrasp);
  });
}

}  // namespace quadgrasp::cli
