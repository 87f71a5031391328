// Posture search around the paper's postures (issue 13, item 1).
//
// The paper places the TCP midway between the contacts its closing line meets, at the
// patches' reference points; a flat box whose faces reach further than the finger from that
// point to every edge is then never grasped (the palm hits it). The search keeps the paper's
// postures as seeds and moves each one that collides, passes below the support or, on two
// planes that are not parallel (a scanned face bulges), is too wide at the paper's placement
// (a feasible paper placement is kept as it is: searching those too cost
// several times the rating time on the soup can, each placement having contacts of its own
// to rate) in the plane of the pads:
//  - the pads' centre line (closing axis x fixed) over a grid in the seed's (y, z) plane
//    (step: half the smaller pad side), which covers the TCP's position over the contact
//    region and its depth along the approach axis;
//  - roll about the closing axis: the approach turned by k * roll_step, |k| <= roll_steps.
// A placement is admissible where each pad still has a contact region: on a plane patch at
// least min_pad_coverage of the pad's area lies over the patch (the patch's faces projected
// along x, sampled at coverage_samples^2 points of the pad); on a quadric the contact is the
// fixed point where the pad is tangent (the seed's contact), which must lie on the pad.
// Along a pad side that the patch is narrower than (a small part's face: its extent e under
// the side's length l, e >= l / 4), no pad position puts half the pad over it; there
// min_pad_coverage (f) is asked of the fraction e / l it can fill, the pad's centre may lie up
// to l / 2 + (1/2 - f) e from the patch's middle (the pad then overlaps f e of it), the grid
// step across it is e / 2 and the samples are 2 coverage_samples per e: a 10 mm part on the
// table is taken by the upper part of its faces, the fingertips clear of the table. With a
// support plane, a grid point whose gripper would pass below it by at most a grid step is
// raised, in the pads' plane, to the clearance: the band of depths where a pad still touches
// a low part and the fingertips clear the table can be narrower than the step (a rod 8 mm
// across under the Robotiq's 30 mm pads: 2 mm). One lower than that, by more than the pads'
// closing could move the fingers, is dropped unscreened (it cannot pass the support test).
// The contact on a plane is where the pad's centre line meets the plane; the TCP is midway
// between the contacts along x; the width their distance along x (placements whose width
// does not fit the opening are skipped unscreened).
//
// Admissible placements are screened (screening/screen.hpp: opening, support, collision) in
// order of the TCP's distance from the centre of mass (then the smaller roll, then the
// paper's placement first), at most max_screened of them past the support test (placements
// below the support do not count: that test is cheap); the first max_rated collision-free
// ones are rated by the caller's rating function (one place: the contact model plugs in
// there) and the best kept: by hold class, then score; ties go to the placement nearer the
// centre of mass, then to the paper's. Rating only the collision-free placements nearest
// the centre of mass bounds the cost; it is the placement a soft-finger rating favours (the
// torque arm of the weight grows with the distance), not an exhaustive maximum.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/quality/rating.hpp"
#include "quadgrasp/screening/screen.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

struct PostureSearchOptions {
  bool enabled = true;  ///< false: the paper's postures only (`--postures paper`)
  /// m, grid step of the pads' centre line; 0: half the smaller pad side.
  double position_step = 0.0;
  double roll_step = 22.5 * 3.14159265358979323846 / 180.0;  ///< rad
  int roll_steps = 2;                                        ///< rolls -n..n steps
  double min_pad_coverage = 0.5;  ///< fraction of a pad's area over its plane patch
  int coverage_samples = 5;       ///< per pad side
  int max_screened = 128;         ///< placements screened per seed (below the support: not counted)
  int max_rated = 2;              ///< collision-free placements rated per seed
};

/// Rates a feasible posture with two contacts; nullopt if it cannot be rated.
using PostureRating = std::function<std::optional<GraspRating>(const Candidate&)>;

struct SearchResult {
  Candidate candidate;                ///< the kept posture: a searched one, or the seed
  std::optional<GraspRating> rating;  ///< its rating when feasible
  int screened = 0;                   ///< placements screened (the seed's own included)
  int rated = 0;                      ///< placements rated
};

/// What the search screens for one seed before it rates anything: which placements get
/// rated depends on the screening alone (the first max_rated collision-free ones), so the
/// screening can run ahead of the rating, and on several threads (plan --jobs).
struct SearchTrial {
  Candidate seed;                  ///< the posture searched around (aligned), unscreened
  Candidate screened_seed;         ///< seed, screened
  bool searchable = false;         ///< the seed is searched around (see the top)
  std::vector<Candidate> to_rate;  ///< the collision-free postures to rate, in order
  int screened = 0;                ///< placements screened (the seed's own included)
};

/// The search over one object. Holds the patches' footprints (built by prepare or search,
/// per surface and closing line, the first request's kept), so one instance serves every
/// seed of a plan. search and prepare are not thread-safe; screen_seed and, for a trial
/// already prepared, screen_placements are (const, over immutable data).
class PostureSearch {
 public:
  /// All references must outlive the instance.
  PostureSearch(const TriangleMesh& mesh, const std::vector<Surface>& surfaces,
                const CollisionModel& object, const Gripper& gripper,
                const ScreeningOptions& screening, const PostureSearchOptions& options,
                const Eigen::Vector3d& center_of_mass, const MeshUnderPads* under = nullptr);
  ~PostureSearch();
  PostureSearch(const PostureSearch&) = delete;
  PostureSearch& operator=(const PostureSearch&) = delete;

  /// Screens the seed (a generated, unscreened paper posture) and, unless the search is off
  /// or a pair test or the opening rejected it, searches around it (see the top).
  SearchResult search(const Candidate& seed, const PostureRating& rate);

  /// search() in its steps: screen the seed, build the footprints its placements need (in
  /// seed order, as search() would), screen the placements, then rate and keep the best.
  /// choose(screen_placements(prepare(screen_seed(s)))) gives search(s)'s result.
  SearchTrial screen_seed(const Candidate& seed) const;
  void prepare(const SearchTrial& trial);
  void screen_placements(SearchTrial& trial) const;
  SearchResult choose(const SearchTrial& trial, const PostureRating& rate) const;

  struct Footprint;

 private:
  using FootprintKey = std::pair<int, std::array<long long, 3>>;
  static FootprintKey footprint_key(int surface, const Eigen::Vector3d& closing);
  const Footprint& footprint(int surface, const Eigen::Vector3d& closing);
  const Footprint& prepared_footprint(int surface, const Eigen::Vector3d& closing) const;
  Candidate screened(Candidate c, const ScreeningOptions& options) const;

  const TriangleMesh& mesh_;
  const std::vector<Surface>& surfaces_;
  const CollisionModel& object_;
  const Gripper& gripper_;
  const ScreeningOptions& screening_;
  PostureSearchOptions options_;
  Eigen::Vector3d center_of_mass_;
  const MeshUnderPads* under_;  ///< the mesh the pads close onto (contacts = mesh), or null
  std::map<FootprintKey, std::unique_ptr<Footprint>> footprints_;
};

}  // namespace quadgrasp
