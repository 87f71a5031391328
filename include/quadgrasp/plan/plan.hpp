// Planning: segment the mesh, generate and screen grasp postures, rate them, rank them.
//
// Input: the object mesh (metres) with its topology and mass properties, a gripper and
// PlanOptions. Output: a Plan value: the segmentation, every posture candidate with its
// rating (feasible ones; a rejected posture keeps its reason and is not rated), ranked, the
// per-plan constants a rating needs (centre of mass, mass, torque scale, friction,
// limit-surface sampling) and the time each stage took. No I/O.
//
// Ranking: feasible postures first, by score (descending), then the rejected ones; ties keep
// the generator's order, so the result is deterministic.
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
#include "quadgrasp/quality/rating.hpp"
#include "quadgrasp/screening/screen.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp {

struct PlanOptions {
  SegmentationOptions segmentation;
  CandidateOptions candidates;
  ScreeningOptions screening;  ///< screening.contacts also chooses the rating's contact model
  RatingOptions rating;
  /// kg; unset: the mesh's volume x density (mass properties). Only for the mesh overload of
  /// plan_grasps: the ObjectModel overload uses the model's mass.
  std::optional<double> mass;
};

struct PlannedGrasp {
  Candidate candidate;
  std::optional<GraspRating> rating;  ///< set for feasible postures with two contacts
  int rank = 0;                       ///< 1-based position in the ranking
  double score() const { return rating ? rating->score : 0.0; }
};

/// Seconds per stage (load_s and total_s are the caller's: plan does not load).
struct PlanTiming {
  double load_s = 0.0;
  double segment_s = 0.0;
  double candidates_s = 0.0;  ///< generation and screening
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
  std::size_t contacts_rated = 0;  ///< distinct contacts rated (the cache's size)
  std::size_t pairs_rated = 0;     ///< distinct contact pairs (wrench spaces) built
  PlanTiming timing;

  int feasible_count() const;
};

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
