// A grasp posture candidate: where the two pads go on the object, and (after screening)
// whether the gripper can realise it.
//
// All positions and directions in the object (mesh) frame, metres. The pose is the TCP frame
// of gripper.hpp: origin midway between the two contacts, x the closing axis, z the approach
// direction (palm toward object), y = z x x.
#pragma once

#include <algorithm>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace quadgrasp {

/// Which generator made the posture: the paper's surface pairs, the single-surface
/// baseline (grasps across one quadric), thin walls (wall.hpp) or antipodal pairs sampled on
/// the mesh (antipodal.hpp).
enum class CandidateKind {
  kEllipsoidPlane,
  kCylinderPlane,
  kPlanePlane,
  kEllipsoid,
  kCylinder,
  kHyperboloid,
  kWall,
  kAntipodal,
};

/// "ellipsoid-plane", "cylinder-plane", "plane-plane", "ellipsoid", "cylinder", "hyperboloid",
/// "wall", "antipodal".
std::string to_string(CandidateKind kind);

/// Why a posture is not realisable. Pair tests (set by generation): off_surface (the
/// quadric's point p_e is not on its cluster's mesh), no_overlap (two parallel planes do not
/// face each other), missed_surface (the closing line misses a patch), degenerate_approach
/// (the approach axis is parallel to the closing axis). Gripper tests (set by screening):
/// too_narrow, too_wide, below_support (a gripper part comes closer than the clearance to the
/// support plane, or passes below it), collision.
enum class Rejection {
  kNone,
  kOffSurface,
  kNoOverlap,
  kMissedSurface,
  kDegenerateApproach,
  kTooNarrow,
  kTooWide,
  kBelowSupport,
  kCollision,
};

/// Where the posture's pads sit: the paper's generator placed them, or the posture search
/// (plan/search.hpp) moved them from there.
enum class Placement { kPaper, kSearched };

/// "paper", "searched".
std::string to_string(Placement placement);

/// "none", "off_surface", "no_overlap", "missed_surface", "degenerate_approach",
/// "too_narrow", "too_wide", "below_support", "collision".
std::string to_string(Rejection rejection);

/// Where a pad touches the object.
struct Contact {
  int surface = -1;                                    ///< Surface::id of the touched patch
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, on the patch's faces
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    ///< unit, the object's outward normal
};

struct Candidate {
  CandidateKind kind = CandidateKind::kPlanePlane;
  std::vector<int> surfaces;  ///< ids: pairs (plane, quadric) or (plane, plane); one for singles
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();  ///< TCP pose in the object frame
  /// m, distance between the two contacts (the opening the pads close to); when a contact is
  /// missing, between the generator's reference points.
  double width = 0.0;
  /// m, the opening at which the pads, closing, first touch the mesh at this pose (screening):
  /// width, or wider where the scanned surface stands out of its fit under a pad. 0 until
  /// screened.
  double closing_width = 0.0;
  /// The pad at -x first ("left" in gripper.hpp), then +x; empty when the closing line missed.
  std::vector<Contact> contacts;
  Rejection rejection = Rejection::kNone;
  /// Gripper parts (gripper_boxes names) found intersecting the object; collision only.
  std::vector<std::string> colliding_parts;
  /// Set by screening: true once the gripper tests ran (or a pair test rejected it).
  bool screened = false;
  /// m, set by screening when there is a support plane: the lowest height of a gripper part
  /// above it (negative: below it). NaN without a support plane or before the test.
  double support_clearance = std::numeric_limits<double>::quiet_NaN();
  Placement placement = Placement::kPaper;

  /// Realisable: screened and not rejected.
  bool feasible() const { return screened && rejection == Rejection::kNone; }
  /// m, what the hand closes to: the closing width once screened, else the width.
  double hand_opening() const { return std::max(width, closing_width); }
};

}  // namespace quadgrasp
