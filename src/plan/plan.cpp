#include "quadgrasp/plan/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "quadgrasp/quality/mesh_contact.hpp"

namespace quadgrasp {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr const char* kDemoModelFile = "models/demo_bottle.stl";

}  // namespace

int Plan::feasible_count() const {
  return static_cast<int>(std::count_if(
      grasps.begin(), grasps.end(), [](const PlannedGrasp& g) { return g.candidate.feasible(); }));
}

Plan plan_grasps(const TriangleMesh& mesh, const Topology& topology,
                 const MassProperties& mass_properties, const Gripper& gripper,
                 const PlanOptions& options) {
  ObjectModelOptions model_options;
  model_options.mass = options.mass;
  return plan_grasps(build_object_model(mesh, topology, mass_properties, model_options), gripper,
                     options);
}

Plan plan_grasps(const ObjectModel& object, const Gripper& gripper, const PlanOptions& options) {
  if (!(object.mass > 0.0) || !std::isfinite(object.mass))
    throw std::invalid_argument("object mass must be positive");
  Plan plan;
  plan.mass = object.mass;
  plan.center_of_mass = object.center_of_mass();
  plan.torque_scale = object.torque_scale;
  plan.friction = gripper.friction;
  plan.sampling = options.rating.sampling;

  auto start = Clock::now();
  plan.segmentation = segment(object.mesh(), object.topology, options.segmentation);
  plan.timing.segment_s = seconds_since(start);

  start = Clock::now();
  CandidateOptions candidate_options = options.candidates;
  candidate_options.pad_width = gripper.pad_width;
  candidate_options.pad_height = gripper.pad_height;
  std::vector<Candidate> candidates = plan_candidates(object, plan.segmentation.surfaces, gripper,
                                                      candidate_options, options.screening);
  plan.timing.candidates_s = seconds_since(start);

  start = Clock::now();
  const std::vector<Surface>& surfaces = plan.segmentation.surfaces;
  const ContactModel contact_model = options.screening.contacts;
  const FaceIndex face_index(object.mesh());
  // Screening closed the pads onto the mesh: what stands out of a pad face by more than the
  // rubber would have collided, so the mesh is looked for no further out than that.
  const MeshContactContext mesh_contacts =
      make_mesh_contact_context(object.mesh(), face_index, surfaces, contact_model,
                                options.segmentation.tolerance, gripper.pad_thickness);
  GraspRater rater(object, gripper, options.rating, &mesh_contacts);
  plan.grasps.reserve(candidates.size());
  for (Candidate& c : candidates) {
    PlannedGrasp g;
    if (c.feasible() && c.contacts.size() == 2) {
      std::array<GraspContact, 2> contacts;
      for (size_t i = 0; i < 2; ++i) {
        const Contact& k = c.contacts[i];
        if (k.surface >= static_cast<int>(surfaces.size()))
          throw std::logic_error("candidate contact names an unknown surface");
        // A contact on no surface (an antipodal sample on an unsegmented face) is rated on the
        // mesh.
        const Surface* on = k.surface >= 0 ? &surfaces[static_cast<size_t>(k.surface)] : nullptr;
        contacts[i] = GraspContact{on, k.position, k.normal};
      }
      const double opening = contact_model == ContactModel::kMesh ? c.hand_opening() : c.width;
      g.rating = rater.rate(contacts, pad_frames(gripper, c.tcp, opening));
    }
    g.candidate = std::move(c);
    plan.grasps.push_back(std::move(g));
  }
  // Feasible first, by score; stable, so ties keep the generator's order.
  std::stable_sort(plan.grasps.begin(), plan.grasps.end(),
                   [](const PlannedGrasp& a, const PlannedGrasp& b) {
                     if (a.candidate.feasible() != b.candidate.feasible())
                       return a.candidate.feasible();
                     return a.score() > b.score();
                   });
  for (size_t i = 0; i < plan.grasps.size(); ++i) plan.grasps[i].rank = static_cast<int>(i) + 1;
  plan.contacts_rated = rater.contacts_rated();
  plan.pairs_rated = rater.grasps_rated();
  plan.timing.rating_s = seconds_since(start);
  return plan;
}

std::string demo_model_path() {
  for (const std::filesystem::path& dir : {std::filesystem::path(QUADGRASP_DATA_DIR),
                                           std::filesystem::path(QUADGRASP_SOURCE_DATA_DIR)}) {
    const std::filesystem::path p = dir / kDemoModelFile;
    if (std::filesystem::exists(p)) return p.string();
  }
  return {};
}

}  // namespace quadgrasp
