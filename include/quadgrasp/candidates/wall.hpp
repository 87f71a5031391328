// Thin-wall (rim) grasps: one pad inside, one outside, across the wall of a cup, mug, bowl or
// pitcher. A pair the paper does not have.
//
// Input: the mesh and two surfaces, one convex and one concave, that bound one wall: coaxial
// elliptic cylinders (axes parallel within parallel_tolerance, and the inner one's axis within
// R - r of the outer's, so the inner section lies inside the outer one; R, r the mean radii)
// that overlap along the axis. Output: postures at `wall_azimuths` points around each end of
// the overlap (the rims; a closed end is left to screening), closing along the outer wall's
// normal there (both senses; approaching along the axis, also tilted about the rim's tangent:
// kWallTiltQuarters), approaching along the axis into the wall's end or along the rim's
// tangent (both senses), the pad's edge level with the rim or one pad's extent further in. Contacts
// are where the closing line meets each patch's faces nearest the outer fitted point (inner: the
// nearest hit inward of the outer one); missed_surface when it meets either not at all.
#pragma once

#include <array>
#include <vector>

#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/surfaces/surface.hpp"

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
/// (kWallTilts axial approaches + 2 tangential) x kWallLevels x 2 senses.
std::vector<Candidate> wall_candidates(const TriangleMesh& mesh, const Surface& outer,
                                       const Surface& inner, const CandidateOptions& options);

}  // namespace quadgrasp
