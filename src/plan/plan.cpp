#include "quadgrasp/plan/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "quadgrasp/core/parallel.hpp"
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

PlanOptions paper_method(PlanOptions options) {
  options.search.enabled = false;
  options.candidates.walls = false;
  options.candidates.antipodal = false;
  options.screening.contacts = ContactModel::kFitted;
  options.rating.patch_moments = false;
  return options;
}

PlanOptions with_method(PlanOptions options, const PlanMethod& method) {
  auto one_of = [](const std::string& value, const char* name, const char* a, const char* b) {
    if (value != a && value != b)
      throw std::invalid_argument(std::string(name) + " must be '" + a + "' or '" + b + "', got '" +
                                  value + "'");
  };
  one_of(method.postures, "postures", "search", "paper");
  one_of(method.contacts, "contacts", "mesh", "fitted");
  one_of(method.weight_model, "weight_model", "patch", "point");
  options.screening.contacts =
      method.contacts == "fitted" ? ContactModel::kFitted : ContactModel::kMesh;
  options.rating.patch_moments = method.weight_model == "patch";
  return method.postures == "paper" ? paper_method(options) : options;
}

int Plan::distinct_count() const {
  return static_cast<int>(std::count_if(grasps.begin(), grasps.end(),
                                        [](const PlannedGrasp& g) { return g.distinct(); }));
}

std::optional<GraspRater::Request> rating_request(const std::vector<Surface>& surfaces,
                                                  const Gripper& gripper, const Candidate& c,
                                                  ContactModel contacts) {
  if (!c.feasible() || c.contacts.size() != 2) return std::nullopt;
  GraspRater::Request request;
  for (size_t i = 0; i < 2; ++i) {
    const Contact& k = c.contacts[i];
    if (k.surface >= static_cast<int>(surfaces.size()))
      throw std::logic_error("candidate contact names an unknown surface");
    // A contact on no surface (an antipodal sample on an unsegmented face) is rated on the mesh.
    const Surface* on = k.surface >= 0 ? &surfaces[static_cast<size_t>(k.surface)] : nullptr;
    request.contacts[i] = GraspContact{on, k.position, k.normal};
  }
  // With mesh contacts the pads sit where the hand closes to (they touched the mesh there).
  const double opening = contacts == ContactModel::kMesh ? c.hand_opening() : c.width;
  request.pads = pad_frames(gripper, c.tcp, opening);
  return request;
}

std::optional<GraspRating> rate_posture(GraspRater& rater, const std::vector<Surface>& surfaces,
                                        const Gripper& gripper, const Candidate& c,
                                        ContactModel contacts, WeightFigures figures) {
  const std::optional<GraspRater::Request> r = rating_request(surfaces, gripper, c, contacts);
  if (!r) return std::nullopt;
  switch (figures) {
    case WeightFigures::kExact:
      return rater.rate_exact(r->contacts, r->pads);
    case WeightFigures::kReported:
      return rater.rate_with_pads_figures(r->contacts, r->pads);
    case WeightFigures::kRanking:
      break;
  }
  return rater.rate(r->contacts, r->pads);
}

namespace {

// Feasible first, then by hold class, then by score.
bool ranks_before(const PlannedGrasp& a, const PlannedGrasp& b) {
  if (a.candidate.feasible() != b.candidate.feasible()) return a.candidate.feasible();
  if (!a.candidate.feasible()) return a.seed < b.seed;
  // The class the bounds allow; exact for the grasps plan reports (see plan_grasps).
  const int ca = a.rating ? static_cast<int>(a.rating->hold_class_bound) : 3;
  const int cb = b.rating ? static_cast<int>(b.rating->hold_class_bound) : 3;
  if (ca != cb) return ca < cb;
  if (a.score() != b.score()) return a.score() > b.score();
  return a.seed < b.seed;
}

bool near_duplicate(const Candidate& a, const Candidate& b, double distance, double angle) {
  if ((a.tcp.translation() - b.tcp.translation()).norm() > distance) return false;
  const double c = a.tcp.linear().col(2).normalized().dot(b.tcp.linear().col(2).normalized());
  return std::acos(std::clamp(c, -1.0, 1.0)) <= angle;
}

// Marks near-duplicates (see plan.hpp) and puts the grasps in the documented order.
void suppress_duplicates(std::vector<PlannedGrasp>& grasps, double distance, double angle) {
  std::vector<size_t> kept;
  std::vector<int> duplicate_of(grasps.size(), -1);  // index into grasps
  for (size_t i = 0; i < grasps.size() && grasps[i].candidate.feasible(); ++i) {
    for (size_t k : kept) {
      if (near_duplicate(grasps[k].candidate, grasps[i].candidate, distance, angle)) {
        duplicate_of[i] = static_cast<int>(k);
        ++grasps[k].alternatives;
        break;
      }
    }
    if (duplicate_of[i] < 0) kept.push_back(i);
  }
  std::vector<size_t> order = kept;
  for (size_t i = 0; i < grasps.size(); ++i)
    if (duplicate_of[i] >= 0) order.push_back(i);
  for (size_t i = 0; i < grasps.size(); ++i)
    if (!grasps[i].candidate.feasible()) order.push_back(i);
  std::vector<int> rank_of(grasps.size(), 0);
  for (size_t r = 0; r < order.size(); ++r) rank_of[order[r]] = static_cast<int>(r) + 1;
  std::vector<PlannedGrasp> out;
  out.reserve(grasps.size());
  for (size_t i : order) {
    PlannedGrasp g = std::move(grasps[i]);
    g.rank = rank_of[i];
    g.duplicate_of = duplicate_of[i] >= 0 ? rank_of[static_cast<size_t>(duplicate_of[i])] : 0;
    out.push_back(std::move(g));
  }
  grasps = std::move(out);
}

}  // namespace

Plan plan_grasps(const TriangleMesh& mesh, const Topology& topology,
                 const MassProperties& mass_properties, const Gripper& gripper,
                 const PlanOptions& options) {
  ObjectModelOptions model_options;
  model_options.mass = options.mass;
  model_options.with_hull = false;  // planning does not read it
  return plan_grasps(build_object_model(mesh, topology, mass_properties, model_options), gripper,
                     options);
}

Plan plan_grasps(const ObjectModel& object, const Gripper& gripper, const PlanOptions& options) {
  if (!(object.mass > 0.0) || !std::isfinite(object.mass))
    throw std::invalid_argument("object mass must be positive");
  const TriangleMesh& mesh = object.mesh();
  Plan plan;
  plan.mass = object.mass;
  plan.center_of_mass = object.center_of_mass();
  plan.torque_scale = object.torque_scale;
  plan.friction = gripper.friction;
  plan.sampling = options.rating.sampling;

  auto start = Clock::now();
  plan.segmentation = segment(mesh, object.topology, options.segmentation);
  plan.timing.segment_s = seconds_since(start);

  start = Clock::now();
  const std::vector<Surface>& surfaces = plan.segmentation.surfaces;
  CandidateOptions candidate_options = options.candidates;
  candidate_options.pad_width = gripper.pad_width;
  candidate_options.pad_height = gripper.pad_height;
  candidate_options.friction = gripper.friction;
  const std::vector<Candidate> seeds =
      generate_candidates(object.surface, surfaces, candidate_options);
  const ContactModel contact_model = options.screening.contacts;
  const MeshUnderPads under = mesh_under_pads(object.surface);
  const MeshUnderPads* pads_close_on = contact_model == ContactModel::kMesh ? &under : nullptr;
  // Screening closed the pads onto the mesh: what stands out of a pad face by more than the
  // rubber would have collided, so the mesh is looked for no further out than that.
  const MeshContactContext mesh_contacts =
      make_mesh_contact_context(object.surface, surfaces, contact_model,
                                options.segmentation.tolerance, gripper.pad_thickness);
  // Ranking needs the classes; the pads' figures only for the grasps reported (below).
  RatingOptions rating_options = options.rating;
  rating_options.pads_hull_only_to_decide = true;
  GraspRater rater(object, gripper, rating_options, &mesh_contacts);
  double rating_s = 0.0;
  const PostureRating rate = [&](const Candidate& c) {
    const auto rating_start = Clock::now();
    std::optional<GraspRating> r = rate_posture(rater, surfaces, gripper, c, contact_model);
    rating_s += seconds_since(rating_start);
    return r;
  };
  PostureSearch search(mesh, surfaces, object.collision, gripper, options.screening, options.search,
                       plan.center_of_mass, pads_close_on);
  // The search in its steps (search.hpp): what gets rated depends on the screening alone,
  // so the screening and then the ratings run ahead on options.jobs threads; choosing in seed
  // order then reads the ratings as one thread would have made them.
  std::vector<SearchTrial> trials(seeds.size());
  parallel_for(seeds.size(), options.jobs,
               [&](size_t i) { trials[i] = search.screen_seed(seeds[i]); });
  for (const SearchTrial& t : trials) search.prepare(t);
  parallel_for(trials.size(), options.jobs, [&](size_t i) { search.screen_placements(trials[i]); });
  if (options.jobs > 1) {
    const auto ahead_start = Clock::now();
    std::vector<GraspRater::Request> requests;
    for (const SearchTrial& t : trials)
      for (const Candidate& c : t.to_rate)
        if (std::optional<GraspRater::Request> r =
                rating_request(surfaces, gripper, c, contact_model))
          requests.push_back(std::move(*r));
    rater.rate_ahead(requests, options.jobs);
    rating_s += seconds_since(ahead_start);
  }
  plan.grasps.reserve(seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) {
    SearchResult r = search.choose(trials[i], rate);
    plan.placements_screened += static_cast<size_t>(r.screened);
    plan.placements_rated += static_cast<size_t>(r.rated);
    PlannedGrasp g;
    g.candidate = std::move(r.candidate);
    g.rating = std::move(r.rating);
    g.seed = static_cast<int>(i);
    plan.grasps.push_back(std::move(g));
  }
  // Where the surfaces give no feasible posture that can hold the weight (the class the
  // rating's upper bounds allow is none for each): antipodal pairs sampled on the mesh, those
  // whose closing lines pass nearest the centre of mass (the weight's torque arm).
  const bool any_holding =
      std::any_of(plan.grasps.begin(), plan.grasps.end(), [](const PlannedGrasp& g) {
        return g.candidate.feasible() && g.rating && g.rating->hold_class_bound != HoldClass::kNone;
      });
  if (!any_holding && candidate_options.antipodal) {
    candidate_options.antipodal_sampling.center_of_mass = plan.center_of_mass;
    std::vector<Candidate> sampled =
        screened_antipodal_candidates(object.surface, object.collision, surfaces, gripper,
                                      candidate_options, options.screening, pads_close_on);
    for (Candidate& c : sampled) {
      PlannedGrasp g;
      g.rating = rate(c);
      g.candidate = std::move(c);
      g.seed = static_cast<int>(plan.grasps.size());
      plan.grasps.push_back(std::move(g));
    }
  }
  // Rank by the classes the bounds allow; give the first exact_weight_top distinct grasps
  // whose class the bounds leave open their exact figures (which can only lower the class)
  // and rank again, until those classes are all exact: then no other grasp can rank above
  // them (its bound is at most its class).
  const auto exact_start = Clock::now();
  if (options.exact_weight_top < 0)
    for (PlannedGrasp& g : plan.grasps)
      if (g.rating)
        g.rating = rate_posture(rater, surfaces, gripper, g.candidate, contact_model,
                                WeightFigures::kExact);
  for (;;) {
    for (PlannedGrasp& g : plan.grasps) g.alternatives = g.duplicate_of = 0;
    std::sort(plan.grasps.begin(), plan.grasps.end(), ranks_before);
    suppress_duplicates(plan.grasps, options.duplicate_distance, options.duplicate_angle);
    bool changed = false;
    int distinct = 0;
    for (PlannedGrasp& g : plan.grasps) {
      if (!g.distinct() || distinct++ >= options.exact_weight_top) break;
      const bool open = g.rating && g.rating->hold_class != g.rating->hold_class_bound;
      if (g.rating && !g.rating->weight_exact && (open || options.exact_weight_figures)) {
        g.rating = rate_posture(rater, surfaces, gripper, g.candidate, contact_model,
                                WeightFigures::kExact);
        // A rating that stays inexact (no wrench set to build the exact one from) cannot
        // change the order again: the loop ends.
        changed = changed || (g.rating && g.rating->weight_exact);
      }
    }
    if (!changed) break;
  }
  // The classes decided the order; the grasps reported also get the pads' figures where the
  // ranking left the soft contacts' (the same classes, so the same order).
  int reported = 0;
  for (PlannedGrasp& g : plan.grasps) {
    if (!g.distinct() || reported++ >= options.exact_weight_top) break;
    if (g.rating && g.rating->weight_from_soft)
      g.rating = rate_posture(rater, surfaces, gripper, g.candidate, contact_model,
                              WeightFigures::kReported);
  }
  rating_s += seconds_since(exact_start);
  plan.contacts_rated = rater.contacts_rated();
  plan.pairs_rated = rater.grasps_rated();
  const double searched_s = seconds_since(start);
  plan.timing.rating_s = rating_s;
  plan.timing.candidates_s = searched_s - rating_s;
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
