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

#include <array>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// Approach directions per rim point: along the axis, and along the rim's tangent both ways.
inline constexpr int kWallApproaches = 3;
/// Depths per approach: the pad's centre this many quarters of its extent along the axis in
/// from the mesh's rim. A quarter above the rim (only the top quarter of the pad on the
/// walls) and centred on it: on a flared lip the outer pad presses only the lip's band at the
/// top, and the inner pad must press the inner wall's top band too, else the two centres of
/// pressure lie one above the other, the grasp line leaves both friction cones and the grasp
/// has no force closure (the shared mug: 4 mm apart in height, 6.5 mm across the wall, 30-39
/// degrees off the normals with the pad centred on the rim, outside mu = 0.5's 26.6). Then the
/// pad's edge level with the rim, and one pad's extent further in (below a rounded rim).
inline constexpr std::array<int, 4> kWallLevelQuarters = {-1, 0, 2, 6};
inline constexpr int kWallLevels = static_cast<int>(kWallLevelQuarters.size());

/// Whether the two surfaces bound one wall (see the top); outer convex, inner concave.
bool is_wall_pair(const Surface& outer, const Surface& inner, const CandidateOptions& options);

/// The wall postures of one pair (empty when it is not a wall pair):
/// 2 rims x wall_azimuths x kWallApproaches x kWallLevels x 2 senses.
std::vector<Candidate> wall_candidates(const TriangleMesh& mesh, const Surface& outer,
                                       const Surface& inner, const CandidateOptions& options);

}  // namespace quadgrasp
