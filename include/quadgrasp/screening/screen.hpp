// Screening posture candidates into realisable ones for a given gripper.
//
// Input: candidates (candidates/generate.hpp), the object mesh as a collision model built
// once per object, and the gripper. Output: the same candidates with `screened` set and,
// where a test fails, `rejection` (too_narrow, too_wide, collision) and, for collisions,
// the colliding gripper parts. Candidates already rejected by a pair test keep that reason.
//
// Tests, in order:
//  - opening: min_width <= width and width + width_margin <= max_width (the fingers must
//    open a little wider than the object to get around it);
//  - support (with a support plane only): every corner of every gripper box (gripper_boxes,
//    at the opening) lies at least support_clearance above the plane, else below_support;
//    Candidate::support_clearance is the lowest corner's height (m);
//  - collision at the grasp pose, with the pads closed to the contacts (opening = width):
//    finger and palm boxes (gripper_boxes) must not intersect the object; the pads may
//    indent the gripped surfaces by up to contact_allowance (soft rubber), so each pad box
//    is tested without its inner contact_allowance layer (geometry/collision_model.hpp:
//    FCL, and point-in-mesh for a box entirely inside).
//  - the pads close until they touch: a fitted surface is an average, and a scanned face
//    stands out of it by up to the surface's max_error (Surface::max_error), so when only
//    pads collide at the width, the opening is widened, by at most that deviation per side
//    (and at most the pad thickness: a bump deeper than the rubber is not a face contact),
//    to the smallest collision-free opening (bisection to touch_resolution). That opening is
//    Candidate::closing_width; the contacts stay on the fitted surfaces.
//  With contacts = mesh (the default), before the collision test each pad closes onto the
//  mesh under it (candidates/pad_gap.hpp): the opening becomes the distance between the two
//  first touches (a pad on a recessed lid closes onto the rim around it), the TCP moves to
//  their midpoint along the closing axis, and a contact whose touch stands out of its fitted
//  surface by more than the surface's max_error moves to the touch (normal of the touched
//  face). width is then that opening; the opening tests run again on it.
// The approach path (fingers open, moving in along z) is not tested.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/candidates/pad_gap.hpp"
#include "quadgrasp/geometry/collision_model.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/model/object_model.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// The plane the object rests on: the points x (object frame, m) with normal . x = offset,
/// the object on the side the unit normal points to.
struct SupportPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  ///< m
  double height(const Eigen::Vector3d& x) const { return normal.dot(x) - offset; }
};

/// The plane z = the mesh's lowest z, normal +z (the object resting in its file's pose).
SupportPlane lowest_support(const TriangleMesh& mesh);

/// The plane normal . x = offset (m), the normal scaled to unit length (and the offset with
/// it). Throws std::invalid_argument for a zero or non-finite normal or offset.
SupportPlane support_plane(const Eigen::Vector3d& normal, double offset);

/// m, the lowest height above the support of a corner of the gripper's boxes at this TCP pose
/// (object frame) and opening.
double support_clearance(const Gripper& gripper, const Eigen::Isometry3d& tcp, double opening,
                         const SupportPlane& support);

struct ScreeningOptions {
  /// m: the gripper must open this much wider than the width to get around the object.
  double width_margin = 0.002;
  /// m: how deep the soft pads may indent the gripped surfaces without it counting as a
  /// collision (a third of the usual 3 mm pad).
  double contact_allowance = 0.001;
  /// m: how finely the closing search locates the opening at which the pads touch.
  double touch_resolution = 0.0001;
  /// Where the pads touch: the fitted surfaces (the paper's) or the mesh under the pads.
  ContactModel contacts = ContactModel::kMesh;
  /// The support plane, if the object stands on one (then the support test runs).
  std::optional<SupportPlane> support;
  /// m: how far every gripper part must stay above the support plane.
  double support_clearance = 0.002;
  /// false: a candidate that collides with a part other than a pad lists that part alone in
  /// colliding_parts (its rejection is the same: the parts other than the pads are tested
  /// first, and one is enough); for callers that drop rejected candidates (the posture
  /// search's placements).
  bool all_colliding_parts = true;
};

/// Names of the gripper boxes that intersect the object at this TCP pose (object frame) and
/// opening, pads tested without their inner contact_allowance layer. Empty: collision-free.
std::vector<std::string> colliding_parts(const CollisionModel& object, const Gripper& gripper,
                                         const Eigen::Isometry3d& tcp, double opening,
                                         double contact_allowance);

/// Screens one candidate (see the top of this header). surface_deviation: m, how far the mesh
/// may stand out of the candidate's fitted contact surfaces (the largest of their max_error);
/// 0 tests the width only.
/// The mesh under the pads, for contacts = mesh: the object's BVH (not owned; the object
/// model's, ObjectModel::surface).
/// touches: the pads' first touches found so far (candidates/pad_gap.hpp), kept per prism the
/// pads sweep: a posture's other closing sense, or its approach reversed, puts a pad on the
/// same prism with its in-plane axes reversed, and one search finds both first touches
/// (pad_first_touches), each bit for bit its own search's. Copies share it; thread-safe.
class PadTouchCache;
struct MeshUnderPads {
  const MeshBvh* bvh = nullptr;
  std::shared_ptr<PadTouchCache> touches;  ///< null: each pad searched on its own
};

/// The mesh under the pads from the BVH (which must outlive the result), with an empty cache.
MeshUnderPads mesh_under_pads(const MeshBvh& bvh);

/// under: the mesh under the pads; without it the pads are not closed onto the mesh (as with
/// contacts = fitted).
Candidate screen_candidate(Candidate candidate, const CollisionModel& object,
                           const Gripper& gripper, const ScreeningOptions& options = {},
                           double surface_deviation = 0.0, const MeshUnderPads* under = nullptr);

/// Screens every candidate; with the surfaces the candidates were generated on, each may
/// close to touch (surface_deviation from its surfaces' max_error), without them not.
std::vector<Candidate> screen_candidates(std::vector<Candidate> candidates,
                                         const CollisionModel& object, const Gripper& gripper,
                                         const ScreeningOptions& options = {},
                                         const std::vector<Surface>& surfaces = {},
                                         const MeshUnderPads* under = nullptr);

/// Antipodal pairs sampled on the mesh (candidates/antipodal.hpp; the gripper's friction and
/// opening), screened: the generator for objects whose surfaces give no feasible posture.
/// With the sampling's centre of mass set, every pair is taken nearest it first and screened
/// until antipodal_sampling.max_pairs pairs have a feasible posture (those screened and
/// rejected on the way are returned too).
std::vector<Candidate> screened_antipodal_candidates(
    const MeshBvh& surface, const CollisionModel& object, const std::vector<Surface>& surfaces,
    const Gripper& gripper, const CandidateOptions& candidate_options,
    const ScreeningOptions& screening_options, const MeshUnderPads* under);

/// The whole stage for the object: generate every posture on its surfaces, then screen it
/// against the object's collision model. When none is feasible and
/// candidate_options.antipodal, antipodal pairs sampled on the mesh (candidates/antipodal.hpp;
/// the gripper's friction and opening) are generated and screened too, after the others.
std::vector<Candidate> plan_candidates(const ObjectModel& object,
                                       const std::vector<Surface>& surfaces, const Gripper& gripper,
                                       const CandidateOptions& candidate_options = {},
                                       const ScreeningOptions& screening_options = {});

/// The same from a mesh, building the collision model once.
std::vector<Candidate> plan_candidates(const TriangleMesh& mesh,
                                       const std::vector<Surface>& surfaces, const Gripper& gripper,
                                       const CandidateOptions& candidate_options = {},
                                       const ScreeningOptions& screening_options = {});

}  // namespace quadgrasp
