// What the binding's translation units share: the objects Python holds and conversions.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/gripper/hand_frame.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/model/object_model.hpp"
#include "quadgrasp/plan/plan.hpp"

namespace quadgrasp::python {

/// A mesh as Python holds it: read once, its report and ObjectModel (topology, mass, BVH,
/// collision model, hull) built once, shared by every segment / plan / validate call.
struct MeshObject {
  LoadedMesh loaded;
  MeshReport report;
  std::shared_ptr<const ObjectModel> model;  ///< at the mesh's density
  double load_s = 0.0;                       ///< s, reading and building
};
using MeshHandle = std::shared_ptr<MeshObject>;  ///< immutable once built

/// A plan with what its JSON needs (the mesh's report, the gripper, the hand frame).
struct PlanObject {
  Plan plan;
  MeshHandle mesh;
  std::shared_ptr<const ObjectModel> model;  ///< the one planned (validate reuses it)
  Gripper gripper;
  std::optional<HandFrame> hand_frame;
};
using PlanHandle = std::shared_ptr<PlanObject>;  ///< immutable once built

/// A bad argument from Python (shape, unknown key): quadgrasp.UsageError, the CLI's exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// No feasible grasp where one is needed: quadgrasp.NoGraspError, the CLI's exit 5.
class NoGraspError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// nlohmann::json -> dict / list / str / float / int / bool / None.
pybind11::object to_python(const nlohmann::json& value);

void bind_errors(pybind11::module_& m);
void bind_mesh(pybind11::module_& m);
void bind_plan(pybind11::module_& m);

}  // namespace quadgrasp::python
