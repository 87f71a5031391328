// Antipodal pairs sampled on the mesh: the generator of Dex-Net and GPD, for objects whose
// surfaces give no pair (a further generator, not the paper's).
//
// Input: the mesh's BVH (object frame, metres; the far side is found by intersect_line over
// it, geometry/line_hits.hpp), the surface id of each face (-1 where none), and
// AntipodalOptions. Output: postures of kind antipodal. Sampling, deterministic: `points`
// points spread over the surface by area (point k at the (k + 1/2)/points quantile of the
// cumulative face area; inside its face by the square-root barycentric map of that quantile
// and the golden-ratio sequence). From each, the line along the inward face normal to the
// first face it leaves the object through (the far side); the pair is kept when it is at most
// max_width apart and the far side's outward normal lies inside the friction cone about the
// line (angle <= atan(mu); the near side is on the line's axis by construction). Where the far
// normal is outside, the line along the bisector of the near inward and the far outward
// normal (the two planes' common normal, as deep inside both cones as they allow) is cast
// instead and kept when both normals lie inside its cone: a cone's sides, each within the
// friction angle of the horizontal but twice that apart, pair only so. At most
// max_pairs pairs: in sample order, or with a centre of mass those whose closing lines pass
// nearest it (ties in sample order; a soft finger resists the weight's torque about the
// contacts only by torsional friction, mu N e with e a few mm, so the weight's arm, the
// line's distance from the centre of mass, decides whether a pair can hold it); for each,
// `approaches` approach directions evenly spaced about the closing axis (from Eigen's
// unitOrthogonal of the closing axis). Contacts: the two sample points with their face normals; the
// left (-x) pad on the sampled point.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

struct AntipodalOptions {
  int points = 256;         ///< surface samples
  int max_pairs = 64;       ///< pairs kept
  int approaches = 8;       ///< approach directions per pair
  double friction = 0.5;    ///< mu: the friction cone's half-angle is atan(mu)
  double max_width = 0.08;  ///< m, the widest pair kept (the gripper's opening)
  double min_width = 0.0;   ///< m
  /// m, object frame: when set, the pairs kept are those whose lines pass nearest it.
  std::optional<Eigen::Vector3d> center_of_mass;
};

std::vector<Candidate> antipodal_candidates(const MeshBvh& bvh,
                                            const std::vector<int>& face_surface,
                                            const AntipodalOptions& options = {});

}  // namespace quadgrasp
