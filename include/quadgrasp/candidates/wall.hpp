// Thin-wall (rim) grasps: one pad inside, one outside, across the wall of a cup, mug, bowl or
// pitcher. A pair the paper does not have.
//
// Input: the mesh and two surfaces, one convex and one concave, that bound one wall: coaxial
// elliptic cylinders (axes parallel within parallel_tolerance, and the inner one's axis within
// R - r of the outer's, so the inner section lies inside the outer one; R, r the mean radii)
// that overlap along the axis. Output: postures at `wall_azimuths` points around each end of
// the overlap (the rims; a closed end is left to screening), closing along the outer wall's
// normal there (both senses), approaching along the axis into the wall's end or along the rim's
// tangent (both senses), the pad's edge level with the rim or one pad's extent further in. Contacts
// are where the closing line meets each patch's faces nearest the outer fitted point (inner: the
// nearest hit inward of the outer one); missed_surface when it meets either not at all.
#pragma once

#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/surfaces/surface.hpp"

namespace quadgrasp {

/// Approach directions per rim point: along the axis, and along the rim's tangent both ways.
inline constexpr int kWallApproaches = 3;
/// Depths per approach: the pad's edge level with the rim, and one pad's extent further in
/// (a scanned rim is often rounded or flared over the pad's first extent).
inline constexpr int kWallLevels = 2;

/// Whether the two surfaces bound one wall (see the top); outer convex, inner concave.
bool is_wall_pair(const Surface& outer, const Surface& inner, const CandidateOptions& options);

/// The wall postures of one pair (empty when it is not a wall pair):
/// 2 rims x wall_azimuths x kWallApproaches x kWallLevels x 2 senses.
std::vector<Candidate> wall_candidates(const TriangleMesh& mesh, const Surface& outer,
                                       const Surface& inner, const CandidateOptions& options);

}  // namespace quadgrasp
