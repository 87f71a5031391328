// Planning and validation bindings: plan(), Plan, Grasp, validate(), Validation.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <map>

#include "bindings.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/hash.hpp"
#include "quadgrasp/output/candidates_json.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/plan_json.hpp"
#include "quadgrasp/output/validation_context.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/screening/screen.hpp"
#include "quadgrasp/simulation/from_plan.hpp"
#include "quadgrasp/simulation/validate.hpp"

namespace py = pybind11;

namespace quadgrasp::python {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A preset name or YAML path (str), or a dict with the YAML file's keys: a dict is written
// as JSON, which is YAML, so it is checked exactly like a file (ConfigError naming the key).
Gripper resolve_gripper(const py::object& spec) {
  if (py::isinstance<py::str>(spec)) return load_gripper(spec.cast<std::string>());
  if (py::isinstance<py::dict>(spec)) {
    const std::string text = py::module_::import("json").attr("dumps")(spec).cast<std::string>();
    return parse_gripper_yaml(text, "gripper dict", "custom");
  }
  throw UsageError("gripper must be a preset name, a YAML file path or a dict");
}

// One grasp as Python sees it: a view into its plan (kept alive by the handle).
struct GraspView {
  PlanHandle owner;
  size_t index = 0;
  const PlannedGrasp& grasp() const { return owner->plan.grasps[index]; }
};

Eigen::Matrix4d tcp_matrix(const PlannedGrasp& g) { return g.candidate.tcp.matrix(); }

Eigen::Matrix4d frame_matrix(const PlanObject& p, const PlannedGrasp& g, const std::string& frame) {
  if (frame == "tcp") return g.candidate.tcp.matrix();
  if (frame == "base") return base_from_tcp(p.gripper, g.candidate.tcp).matrix();
  if (frame == "hand") {
    if (!p.hand_frame) throw UsageError("frame 'hand' needs plan(..., hand_frame=...)");
    return hand_pose(*p.hand_frame, p.gripper, g.candidate.tcp).matrix();
  }
  throw UsageError("frame must be 'tcp', 'base' or 'hand' (got '" + frame + "')");
}

// feasible_only: the grasps the plan JSON lists (the best distinct feasible ones); else every
// posture.
std::vector<const PlannedGrasp*> selected(const PlanObject& p, bool feasible_only) {
  std::vector<const PlannedGrasp*> out;
  for (const PlannedGrasp& g : p.plan.grasps) {
    if (feasible_only && (!g.distinct() || static_cast<int>(out.size()) >= kDefaultListedGrasps))
      continue;
    out.push_back(&g);
  }
  return out;
}

py::array_t<double> poses_array(const PlanObject& p, const std::string& frame, bool feasible_only) {
  const std::vector<const PlannedGrasp*> grasps = selected(p, feasible_only);
  py::array_t<double> a({static_cast<py::ssize_t>(grasps.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto r = a.mutable_unchecked<3>();
  for (size_t k = 0; k < grasps.size(); ++k) {
    const Eigen::Matrix4d m = frame_matrix(p, *grasps[k], frame);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) r(static_cast<py::ssize_t>(k), i, j) = m(i, j);
  }
  return a;
}

template <typename F>
py::array_t<double> values_array(const PlanObject& p, bool feasible_only, F value) {
  const std::vector<const PlannedGrasp*> grasps = selected(p, feasible_only);
  py::array_t<double> a(static_cast<py::ssize_t>(grasps.size()));
  auto r = a.mutable_unchecked<1>();
  for (size_t k = 0; k < grasps.size(); ++k) r(static_cast<py::ssize_t>(k)) = value(*grasps[k]);
  return a;
}

std::string plan_json_text(const PlanObject& p) {
  PlanJsonOptions options;
  options.hand_frame = p.hand_frame;
  options.mesh_hash = mesh_hash(p.mesh->loaded.mesh);
  return dump_json(to_json(p.plan, p.mesh->report, p.gripper, options));
}

// The plan options of `quadgrasp plan`'s --postures, --contacts, --weight-model, --support
// and --support-clearance.
struct PlanChoices {
  std::string postures = "search";
  std::string contacts = "mesh";
  std::string weight_model = "patch";
  py::object support = py::none();  // None, "lowest" or (nx, ny, nz, d)
  double support_clearance = ScreeningOptions{}.support_clearance;
};

PlanOptions plan_options_for(const PlanChoices& c, const TriangleMesh& mesh) {
  if (!(c.support_clearance >= 0.0) || !std::isfinite(c.support_clearance))
    throw UsageError("support_clearance must be a non-negative number of metres");
  PlanOptions options;
  try {
    options = with_method(options, PlanMethod{c.postures, c.contacts, c.weight_model});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  options.screening.support_clearance = c.support_clearance;
  if (py::isinstance<py::str>(c.support)) {
    if (c.support.cast<std::string>() != "lowest")
      throw UsageError("support must be None, 'lowest' or (nx, ny, nz, d)");
    options.screening.support = lowest_support(mesh);
  } else if (!c.support.is_none()) {
    const auto v = c.support.cast<std::vector<double>>();
    if (v.size() != 4) throw UsageError("support must be None, 'lowest' or (nx, ny, nz, d)");
    try {
      options.screening.support = support_plane(Eigen::Vector3d(v[0], v[1], v[2]), v[3]);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return options;
}

PlanHandle run_plan(const MeshHandle& mesh, const py::object& gripper_spec, double tolerance,
                    const std::optional<double>& mass, const std::optional<std::string>& hand,
                    const std::string& postures, const std::string& contacts,
                    const std::string& weight_model, const py::object& support,
                    double support_clearance, int jobs) {
  if (!(tolerance > 0.0)) throw UsageError("tolerance must be positive (metres)");
  if (jobs < 1) throw UsageError("jobs must be at least 1 (threads)");
  if (mass && !(*mass > 0.0)) throw UsageError("mass must be positive (kg)");
  PlanOptions options =
      plan_options_for(PlanChoices{postures, contacts, weight_model, support, support_clearance},
                       mesh->model->mesh());
  auto result = std::make_shared<PlanObject>();
  result->mesh = mesh;
  result->gripper = resolve_gripper(gripper_spec);
  if (hand) result->hand_frame = hand_frame(*hand, result->gripper);
  const MeshReport& report = mesh->report;
  if (!(report.mass.mass > 0.0) && !mass)
    throw InputError(report.load.file,
                     "the mesh encloses no volume, so its mass is unknown: give --mass");
  options.segmentation.tolerance = tolerance;
  options.jobs = jobs;
  {
    py::gil_scoped_release release;
    const auto start = Clock::now();
    result->model = mesh->model;
    if (mass) {  // another mass: a model of its own (the mesh's stays as it is)
      ObjectModelOptions model_options;
      model_options.mass = mass;
      result->model = std::make_shared<const ObjectModel>(build_object_model(
          mesh->model->mesh(), mesh->model->topology, report.mass, model_options));
    }
    result->plan = plan_grasps(*result->model, result->gripper, options);
    result->plan.timing.load_s = mesh->load_s;
    result->plan.timing.total_s = mesh->load_s + seconds_since(start);
  }
  return result;
}

// ValidationSettings fields a protocol dict may set (names as in the validation JSON's
// settings; SI: angles in radians).
const std::map<std::string, double ValidationSettings::*>& protocol_fields() {
  static const std::map<std::string, double ValidationSettings::*> fields = {
      {"timestep", &ValidationSettings::timestep},
      {"lift_height", &ValidationSettings::lift_height},
      {"shake_amplitude", &ValidationSettings::shake_amplitude},
      {"shake_angle", &ValidationSettings::shake_angle},
      {"shake_frequency", &ValidationSettings::shake_frequency},
      {"shake_duration", &ValidationSettings::shake_duration},
      {"penetration_tolerance", &ValidationSettings::penetration_tolerance},
      {"width_tolerance", &ValidationSettings::width_tolerance},
      {"max_displacement", &ValidationSettings::max_displacement},
      {"max_rotation", &ValidationSettings::max_rotation},
      {"torsion_radius", &ValidationSettings::torsion_radius},
  };
  return fields;
}

struct ValidationObject {
  std::vector<GraspValidation> results;
  ValidationContext context;
};

std::shared_ptr<ValidationObject> run_validate(const MeshHandle& mesh, const PlanHandle& plan,
                                               const std::optional<double>& grip_force, int top,
                                               int directions, int jobs,
                                               const std::optional<py::dict>& protocol) {
  if (top <= 0 || directions <= 0 || jobs <= 0)
    throw UsageError("top, directions and jobs must be positive");
  if (grip_force && !(*grip_force > 0.0)) throw UsageError("grip_force must be positive (N)");
  ValidationSettings settings;
  if (protocol) {
    for (const auto& [key, value] : *protocol) {
      const std::string name = py::str(key);
      const auto field = protocol_fields().find(name);
      if (field == protocol_fields().end()) throw UsageError("unknown protocol key '" + name + "'");
      settings.*(field->second) = value.cast<double>();
    }
  }
  settings.grip_force = grip_force.value_or(-1.0);
  const MeshReport& report = mesh->report;
  if (!(report.mass.mass > 0.0))
    throw InputError(report.load.file, "the mesh encloses no volume: cannot simulate it");
  const std::vector<GraspPose> grasps = grasp_poses(plan->plan, top);
  if (grasps.empty())
    throw NoGraspError(report.load.file + ": the planner found no feasible grasp to validate");
  auto out = std::make_shared<ValidationObject>();
  {
    py::gil_scoped_release release;
    const ValidationScene scene = build_validation_scene(*plan->model, plan->gripper, settings);
    out->results = validate_grasps(scene, grasps, directions, jobs);
    out->context = make_validation_context(report, plan->gripper, scene, settings, "plan");
  }
  return out;
}

}  // namespace

void bind_plan(py::module_& m) {
  py::class_<GraspView>(m, "Grasp",
                        "One ranked grasp posture of a Plan (object frame, metres). Rejected "
                        "postures have score 0 and a `rejection`.")
      .def_property_readonly("rank", [](const GraspView& g) { return g.grasp().rank; })
      .def_property_readonly("kind",
                             [](const GraspView& g) { return to_string(g.grasp().candidate.kind); })
      .def_property_readonly("surfaces",
                             [](const GraspView& g) { return g.grasp().candidate.surfaces; })
      .def_property_readonly("feasible",
                             [](const GraspView& g) { return g.grasp().candidate.feasible(); })
      .def_property_readonly(
          "rejection",
          [](const GraspView& g) -> py::object {
            const Rejection r = g.grasp().candidate.rejection;
            if (r == Rejection::kNone) return py::none();
            return py::str(to_string(r));
          },
          "None when feasible, else why: 'collision', 'too_wide', ...")
      .def_property_readonly(
          "width", [](const GraspView& g) { return g.grasp().candidate.width; }, "m")
      .def_property_readonly(
          "score", [](const GraspView& g) { return g.grasp().score(); }, "in [0, 1]")
      .def_property_readonly(
          "tcp", [](const GraspView& g) { return tcp_matrix(g.grasp()); },
          "(4, 4) TCP pose in the object frame: +z approach, +x closing axis")
      .def_property_readonly(
          "base", [](const GraspView& g) { return frame_matrix(*g.owner, g.grasp(), "base"); },
          "(4, 4) base (flange) pose in the object frame")
      .def_property_readonly(
          "hand",
          [](const GraspView& g) -> py::object {
            if (!g.owner->hand_frame) return py::none();
            return py::cast(frame_matrix(*g.owner, g.grasp(), "hand"));
          },
          "(4, 4) pose of the plan's hand_frame link, or None without one")
      .def_property_readonly(
          "holds_weight",
          [](const GraspView& g) { return g.grasp().rating && g.grasp().rating->holds_weight; },
          "Holds the object's weight in every orientation (rated grasps)")
      .def_property_readonly(
          "contacts",
          [](const GraspView& g) {
            py::list list;
            for (const Contact& c : g.grasp().candidate.contacts) {
              py::dict d;
              d["surface"] = c.surface;
              d["position"] = py::cast(c.position);
              d["normal"] = py::cast(c.normal);
              list.append(d);
            }
            return list;
          },
          "The pad at TCP -x first: dicts of surface id, position (3,) m, outward normal (3,)")
      .def(
          "to_dict",
          [](const GraspView& g) {
            PlanJsonOptions options;
            options.hand_frame = g.owner->hand_frame;
            return to_python(to_json(g.grasp(), g.owner->gripper, options));
          },
          "The grasp exactly as in the plan JSON")
      .def("__repr__", [](const GraspView& g) {
        return "<quadgrasp.Grasp #" + std::to_string(g.grasp().rank) + " " +
               to_string(g.grasp().candidate.kind) +
               (g.grasp().candidate.feasible() ? "" : " (rejected)") + ">";
      });

  py::class_<PlanObject, std::shared_ptr<PlanObject>>(
      m, "Plan", "The ranked grasps of one object (feasible first, by score).")
      .def_property_readonly(
          "grasps",
          [](const PlanHandle& p) {
            std::vector<GraspView> views;
            for (size_t i = 0; i < p->plan.grasps.size(); ++i) views.push_back({p, i});
            return views;
          },
          "Every posture, ranked (rejected ones last)")
      .def_property_readonly("feasible_count",
                             [](const PlanObject& p) { return p.plan.feasible_count(); })
      .def_property_readonly("surfaces",
                             [](const PlanObject& p) { return p.plan.segmentation.surfaces; })
      .def_property_readonly(
          "mass", [](const PlanObject& p) { return p.plan.mass; }, "kg")
      .def_property_readonly(
          "center_of_mass", [](const PlanObject& p) { return p.plan.center_of_mass; }, "(3,) m")
      .def_property_readonly(
          "gripper", [](const PlanObject& p) { return to_python(to_json(p.gripper)); },
          "The gripper's parameters (dict, SI)")
      .def_property_readonly("hand_frame",
                             [](const PlanObject& p) -> py::object {
                               if (!p.hand_frame) return py::none();
                               return py::str(p.hand_frame->name);
                             })
      .def(
          "poses",
          [](const PlanObject& p, const std::string& frame, bool feasible_only) {
            return poses_array(p, frame, feasible_only);
          },
          py::arg("frame") = "tcp", py::arg("feasible_only") = true,
          "(K, 4, 4) poses in the object frame, in rank order: with feasible_only the grasps the "
          "plan JSON lists (the best distinct feasible ones), else every posture. frame: 'tcp', "
          "'base' or 'hand' (the plan's hand_frame link).")
      .def(
          "scores",
          [](const PlanObject& p, bool feasible_only) {
            return values_array(p, feasible_only, [](const PlannedGrasp& g) { return g.score(); });
          },
          py::arg("feasible_only") = true, "(K,) scores in rank order")
      .def(
          "widths",
          [](const PlanObject& p, bool feasible_only) {
            return values_array(p, feasible_only,
                                [](const PlannedGrasp& g) { return g.candidate.width; });
          },
          py::arg("feasible_only") = true, "(K,) widths, m, in rank order")
      .def("to_json", &plan_json_text,
           "The JSON `quadgrasp plan` writes for the same mesh and options (text)")
      .def(
          "to_dict",
          [](const PlanObject& p) { return to_python(nlohmann::json::parse(plan_json_text(p))); },
          "to_json() as a dict")
      .def(
          "save_npz",
          [](const PlanObject& p, const std::string& path, bool feasible_only) {
            py::dict arrays;
            arrays["poses"] = poses_array(p, "tcp", feasible_only);
            arrays["base_poses"] = poses_array(p, "base", feasible_only);
            if (p.hand_frame) arrays["hand_poses"] = poses_array(p, "hand", feasible_only);
            arrays["widths"] = values_array(
                p, feasible_only, [](const PlannedGrasp& g) { return g.candidate.width; });
            arrays["scores"] =
                values_array(p, feasible_only, [](const PlannedGrasp& g) { return g.score(); });
            arrays["ranks"] = values_array(p, feasible_only, [](const PlannedGrasp& g) {
              return static_cast<double>(g.rank);
            });
            py::module_::import("numpy").attr("savez")(path, **arrays);
          },
          py::arg("path"), py::arg("feasible_only") = true,
          "Writes the grasps as arrays (numpy .npz): poses (K, 4, 4) TCP in the object frame, "
          "base_poses (K, 4, 4), hand_poses (with a hand_frame), widths (K,) m, scores (K,), "
          "ranks (K,)")
      .def("__len__", [](const PlanObject& p) { return p.plan.grasps.size(); })
      .def("__repr__", [](const PlanObject& p) {
        return "<quadgrasp.Plan '" + p.mesh->report.load.file +
               "': " + std::to_string(p.plan.grasps.size()) + " postures, " +
               std::to_string(p.plan.feasible_count()) + " feasible>";
      });

  m.def("plan", &run_plan, py::arg("mesh"), py::arg("gripper") = py::str(kDefaultGripperPreset),
        py::kw_only(), py::arg("tolerance") = kDefaultSegmentationTolerance,
        py::arg("mass") = py::none(), py::arg("hand_frame") = py::none(),
        py::arg("postures") = "search", py::arg("contacts") = "mesh",
        py::arg("weight_model") = "patch", py::arg("support") = py::none(),
        py::arg("support_clearance") = ScreeningOptions{}.support_clearance, py::arg("jobs") = 1,
        "Plans grasps on a Mesh (`quadgrasp plan`). gripper: a preset ('franka', "
        "'robotiq_2f85', 'generic'), a YAML path or a dict of the YAML keys. tolerance: the "
        "segmentation tolerance, m. mass: kg (default: volume x the mesh's density). "
        "hand_frame: a URDF link (hand_frames()) whose pose each grasp also gives. postures "
        "('search' | 'paper'), contacts ('mesh' | 'fitted'), weight_model ('patch' | "
        "'point'), support (None, 'lowest' or (nx, ny, nz, d), object frame, m) and "
        "support_clearance (m): as the CLI's --postures, --contacts, --weight-model, "
        "--support and --support-clearance. jobs: threads for the search's screening and "
        "the ratings (--jobs; the plan is the same for any number). A plan "
        "without feasible grasps is returned (feasible_count 0), not raised. The GIL is "
        "released while planning.");
  m.def("gripper_presets", &gripper_preset_names, "Names of the shipped gripper presets.");
  m.def("hand_frames", &hand_frame_names, "Names of the known hand frames (URDF links).");

  py::class_<ValidationObject, std::shared_ptr<ValidationObject>>(
      m, "Validation", "MuJoCo close, lift and shake results of a plan's best grasps.")
      .def_property_readonly(
          "grasps",
          [](const ValidationObject& v) {
            py::list list;
            for (const GraspValidation& g : v.results) list.append(to_python(to_json(g)));
            return list;
          },
          "Per grasp: rank, held_fraction, directions [{gravity, result, reason, ...}]")
      .def(
          "held_fractions",
          [](const ValidationObject& v) {
            std::vector<double> f;
            for (const GraspValidation& g : v.results) f.push_back(g.held_fraction);
            return py::array_t<double>(f.size(), f.data());
          },
          "(K,) held directions / all directions per grasp, in rank order")
      .def(
          "to_json",
          [](const ValidationObject& v) {
            return dump_json(validation_to_json(v.results, v.context));
          },
          "The JSON `quadgrasp validate` writes (text)");
  m.def("validate", &run_validate, py::arg("mesh"), py::arg("plan"), py::kw_only(),
        py::arg("grip_force") = py::none(), py::arg("top") = 5, py::arg("directions") = 6,
        py::arg("jobs") = 1, py::arg("protocol") = py::none(),
        "Tests the plan's best `top` feasible grasps in MuJoCo (`quadgrasp validate`). "
        "grip_force: N per finger (default the gripper's). protocol: a dict overriding test "
        "settings, SI (timestep, lift_height, shake_amplitude, shake_angle (rad), "
        "shake_frequency, shake_duration, penetration_tolerance, width_tolerance, "
        "max_displacement, max_rotation (rad), torsion_radius). Raises NoGraspError without a "
        "feasible grasp. The "
        "GIL is released while simulating.");
}

}  // namespace quadgrasp::python
