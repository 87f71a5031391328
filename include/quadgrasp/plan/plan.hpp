// Planning: segment the mesh, generate the paper's postures, search around each (search.hpp),
// screen and rate them, rank them, suppress near-duplicates.
//
// Input: the object mesh (metres) with its topology and mass properties, a gripper and
// PlanOptions. Output: a Plan value: the segmentation, one posture per generated seed (the
// best placement the search kept, or the paper's) with its rating (feasible ones; a rejected
// posture keeps its reason and is not rated), ranked, the per-plan constants a rating needs
// (centre of mass, mass, torque scale, friction, limit-surface sampling) and the time each
// stage took. No I/O.
//
// Ranking: feasible postures first, by hold class (every_orientation, approach_down, none;
// rating.hpp), then by score (descending); ties keep the generator's order, so the result is
// deterministic. Distinct grasps: walking the feasible ones in that order, a grasp whose TCP
// lies within duplicate_distance of a kept grasp's and whose approach axis is within
// duplicate_angle of its approach is a near-duplicate of it (the kept grasp's alternatives
// counts them). Order of Plan::grasps: the distinct feasible grasps, then the near-duplicates,
// then the rejected postures; rank is the 1-based position in that order.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/model/object_model.hpp"
#include "quadgrasp/plan/search.hpp"
#include "quadgrasp/quality/rating.hpp"
#include "quadgrasp/screening/screen.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp {

struct PlanOptions {
  SegmentationOptions segmentation;
  CandidateOptions candidates;
  ScreeningOptions screening;  ///< screening.contacts also chooses the rating's contact model
  RatingOptions rating;
  PostureSearchOptions search;
  /// kg; unset: the mesh's volume x density (mass properties). Only for the mesh overload of
  /// plan_grasps: the ObjectModel overload uses the model's mass.
  std::optional<double> mass;
  double duplicate_distance = 0.01;                              ///< m, between TCPs
  double duplicate_angle = 20.0 * 3.14159265358979323846 / 180;  ///< rad, between approach axes
  /// Among the first this many distinct grasps, those whose hold class the bounds leave open
  /// get the exact per-finger weight figures (GraspRating::weight_exact), so their classes are
  /// exact; < 0: every feasible posture gets them.
  int exact_weight_top = 5;
  /// Give the first exact_weight_top distinct grasps the exact figures even where the bounds
  /// decide the class (the figures otherwise are the conservative lower bounds: the pads'
  /// pooled P's for those grasps, and for the others possibly the soft contacts' alone,
  /// GraspRating::weight_from_soft, which decide their classes all the same).
  bool exact_weight_figures = false;
  /// Threads for the posture search's screening and the ratings (plan --jobs); the plan is
  /// the same for any count (see plan_grasps).
  int jobs = 1;
};

struct PlannedGrasp {
  Candidate candidate;
  std::optional<GraspRating> rating;  ///< set for feasible postures with two contacts
  int rank = 0;                       ///< 1-based position in the ranking
  int seed = -1;                      ///< index of the paper posture it came from (generator order)
  int alternatives = 0;  ///< distinct grasps only: how many near-duplicates it stands for
  int duplicate_of = 0;  ///< near-duplicates only: the rank of the kept grasp; 0 otherwise
  double score() const { return rating ? rating->score : 0.0; }
  /// Feasible and not a near-duplicate.
  bool distinct() const { return candidate.feasible() && duplicate_of == 0; }
};

/// Seconds per stage (load_s, model_s and total_s are the caller's: plan neither loads nor
/// builds the object model).
struct PlanTiming {
  double load_s = 0.0;   ///< read, weld, clean, orient, topology, mass properties
  double model_s = 0.0;  ///< the object model: BVH, hull, collision model
  double segment_s = 0.0;
  double candidates_s = 0.0;  ///< generation, search and screening (rating excluded)
  double rating_s = 0.0;
  double total_s = 0.0;
};

struct Plan {
  Segmentation segmentation;
  std::vector<PlannedGrasp> grasps;                          ///< ranked (see the top)
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< m, object frame
  double mass = 0.0;                                         ///< kg
  double torque_scale = 0.0;  ///< rho, m: the largest distance from the CoM to the mesh
  double friction = 0.0;      ///< mu (the gripper's)
  LimitSurfaceSampling sampling;
  std::size_t contacts_rated = 0;       ///< distinct contacts rated (the cache's size)
  std::size_t pairs_rated = 0;          ///< distinct contact pairs (wrench spaces) built
  std::size_t placements_screened = 0;  ///< by the search, the paper's placements included
  std::size_t placements_rated = 0;
  PlanTiming timing;

  int feasible_count() const;
  int distinct_count() const;
};

/// The options with exactly the paper's method (`quadgrasp plan --postures paper`): its
/// generators only (no wall or antipodal postures), its placements (no search) and its
/// contacts on the fitted surfaces.
PlanOptions paper_method(PlanOptions options);

/// The method's choices as `quadgrasp plan` and the Python module name them: postures
/// "search" | "paper" (paper_method), contacts "mesh" | "fitted" (ContactModel), weight model
/// "patch" | "point" (RatingOptions::patch_moments).
struct PlanMethod {
  std::string postures = "search";
  std::string contacts = "mesh";
  std::string weight_model = "patch";
};

/// The options with those choices applied. Throws std::invalid_argument naming the choice and
/// its words for any other word.
PlanOptions with_method(PlanOptions options, const PlanMethod& method);

/// What the rater is asked for a feasible two-contact posture: its contacts and the pads'
/// frames (rate_posture). nullopt for a posture that is not feasible or lacks two contacts.
std::optional<GraspRater::Request> rating_request(const std::vector<Surface>& surfaces,
                                                  const Gripper& gripper,
                                                  const Candidate& candidate,
                                                  ContactModel contacts = ContactModel::kMesh);

/// The weight figures rate_posture asks the rater for: those the rater's options give
/// (ranking: with RatingOptions::pads_hull_only_to_decide, possibly the soft contacts' alone),
/// the pads' where those were the soft contacts' (reported grasps), or the exact per-finger
/// ones.
enum class WeightFigures { kRanking, kReported, kExact };

/// Rates one feasible two-contact posture with the plan's rater: the single place where the
/// contact model meets the rating (a contact on no surface, surface -1, is rated on the mesh;
/// with mesh contacts the pads sit at the hand's closing opening). nullopt for a posture that
/// is not feasible or lacks two contacts. Throws std::logic_error for a contact that names a
/// surface beyond `surfaces`.
std::optional<GraspRating> rate_posture(GraspRater& rater, const std::vector<Surface>& surfaces,
                                        const Gripper& gripper, const Candidate& candidate,
                                        ContactModel contacts = ContactModel::kMesh,
                                        WeightFigures figures = WeightFigures::kRanking);

/// Plans for the object; see the top of this header. Throws std::invalid_argument when the
/// object's mass is not positive, WorkLimitError when a bound of options.candidates is hit.
Plan plan_grasps(const ObjectModel& object, const Gripper& gripper,
                 const PlanOptions& options = {});

/// The same, building the object model first (options.mass). Throws std::invalid_argument for
/// a non-positive mass.
Plan plan_grasps(const TriangleMesh& mesh, const Topology& topology,
                 const MassProperties& mass_properties, const Gripper& gripper,
                 const PlanOptions& options = {});

/// The model that ships with quadgrasp for `quadgrasp plan` without a mesh: the path of
/// data/models/demo_bottle.stl in the install prefix or the source tree, or "" when neither
/// exists (then use make_flattened_bottle(), the generator it was made with).
std::string demo_model_path();

}  // namespace quadgrasp
