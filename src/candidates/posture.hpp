// Shared by the candidate generators (private to src/candidates).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp::detail {

/// The object's outward unit normal of a surface at a point on (or near) it.
Eigen::Vector3d object_normal(const Surface& s, const Eigen::Vector3d& x);

/// A contact on surface s at p, with its object normal.
Contact make_contact(const Surface& s, const Eigen::Vector3d& p);

/// The TCP frame from the contacts (or fallback points), the closing direction x and an
/// approach axis (orthogonalised against x); marks degenerate approaches.
Candidate make_posture(CandidateKind kind, std::vector<int> surfaces, const Eigen::Vector3d& x,
                       const Eigen::Vector3d& approach, const Eigen::Vector3d& minus_x_point,
                       const Eigen::Vector3d& plus_x_point, std::vector<Contact> contacts,
                       Rejection rejection);

}  // namespace quadgrasp::detail
