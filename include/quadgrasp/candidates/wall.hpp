// Thin-wall (rim) grasps: one pad inside, one outside, across the wall of a cup, mug, bowl or
// pitcher. A pair the paper does not have.
//
// Input: the mesh's BVH (geometry/mesh_bvh.hpp) and two surfaces that bound one wall, coaxial
// surfaces of revolution: elliptic cylinders, or a tapered wall's cone-like fits (cone, hyperboloid
// of one or two sheets), or ellipsoids (a bowl's cap, its axis through the patch's centroid and the
// centre), axes parallel within parallel_tolerance, the inner one's axis within R - r of the
// outer's (R, r the patches' mean distances from the outer axis), overlapping along it; the outer
// one's fitted normal points away from the axis, the inner one's toward it. Output: postures at
// `wall_azimuths` points around each open end of the overlap (a rim: the inner axis meets no
// mesh beyond it; a cup's base closes its bottom), closing along the outer wall's fitted
// normal where the line out from the axis leaves its patch at the pad's level (both senses;
// approaching along the axis, also tilted about the rim's tangent: kWallTiltQuarters),
// approaching along the axis into the wall's end or along the rim's tangent (both senses), at
// the depths of kWallLevelEighths. Contacts are where the closing line meets each patch's faces
// nearest the outer point (inner: the nearest hit inward of the outer one); missed_surface when
// it meets either not at all.
#pragma once

#include <array>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// Approach directions per rim point: along the axis, and along the rim's tangent both ways.
inline constexpr int kWallApproaches = 3;
/// Depths per approach: the pad's centre this many eighths of its extent along the axis in
/// from the mesh's rim: from a quarter above it (only the pad's lower three quarters on the
/// wall) to its top edge level with the rim in eighths, then one pad's extent further in
/// (below a rounded rim, where the walls are parallel). Near a lip the section under the pads
/// changes within a few mm: on the shared mug the only depth that holds its weight (the pad's
/// centre 2 eighths, 4.5 mm, below the rim, tilted 3/4 of the cone) was not among the former
/// levels (-2, 0, 4, 12 eighths).
inline constexpr std::array<int, 10> kWallLevelEighths = {-2, -1, 0, 1, 2, 3, 4, 6, 8, 12};
inline constexpr int kWallLevels = static_cast<int>(kWallLevelEighths.size());
/// Tilts of the closing axis about the rim's tangent (in the wall's section), approaching
/// into the wall's end: k quarters of the friction cone's half-angle atan(mu), k = -3..3.
/// Where the section under the pads is not two parallel lines (a flared or beaded lip, a
/// rounded rim, a tapered wall), closing along the fitted wall's normal leaves a contact
/// normal outside the cone; a tilt within 1/8 of the cone of any direction up to 7/8 of it
/// lets the rating find the one along which both pads press within their cones. The shared
/// mug (docs/executable-grasps.md): its lip stands 5.4 mm out of a 1.3 mm wall over the top
/// 3.5 mm, the outer finger cannot reach under it, and horizontal pads leave the inner
/// contact 28-39 degrees off the grasp line at every depth (26.6 allowed); tilted 3/4 of
/// the cone (19.9 deg) the outer pad bridges the lip and the wall below it, the inner pad
/// presses the start of the inner flare, and both lie within 6-12 degrees of the line.
inline constexpr int kWallTiltQuarters = 3;
inline constexpr int kWallTilts = 2 * kWallTiltQuarters + 1;

/// Whether the two surfaces bound one wall (see the top); outer convex, inner concave.
bool is_wall_pair(const TriangleMesh& mesh, const Surface& outer, const Surface& inner,
                  const CandidateOptions& options);

/// The wall postures of one pair (empty when it is not a wall pair): 2 rims x wall_azimuths x
/// (kWallTilts axial approaches + 2 tangential) x kWallLevels x 2 senses. The lines are cast
/// over the mesh's BVH (the object model's).
std::vector<Candidate> wall_candidates(const MeshBvh& bvh, const Surface& outer,
                                       const Surface& inner, const CandidateOptions& options);

}  // namespace quadgrasp
