// Collision parts built around one grasp: convex pieces of the mesh under each pad, and the
// coarse decomposition's parts elsewhere.
//
// MuJoCo 2.2.2 collides every mesh geom as its convex hull, so a concave object is a union of
// convex parts; a voxel decomposition (V-HACD) resolves a groove or a waist only at many parts
// and voxels (docs/validation.md). Only the pads touch the object in a test, so the parts need
// to be the mesh there only:
//  - the mesh's faces under each pad (its footprint widened by the held displacement, from
//    the pad up to the planned contact plus `contact_depth`) that face the pad are split into
//    edge-connected pieces, each convex within `tolerance` / 2: every piece vertex lies at
//    most that far outside every piece face's plane, so a piece's hull stands out of its faces
//    by at most that much (a groove's two lands never share a piece, a convex curve does);
//  - each piece is swept inward along the closing direction by the local wall thickness
//    (a ray from each of its vertices to the mesh's far side), at most `contact_depth`, so the
//    part lies inside the object and is deeper than any indentation the width check accepts;
//  - a swept piece whose hull stands out of the object by more than `tolerance` / 2 (on lines
//    along the closing direction over it, 1 mm apart: the distance to the mesh of the hull's
//    points outside the object) is split in two across the direction its faces' normals turn
//    most, again until each stands out no more, at most 64 pieces per pad: the hull of a
//    concave patch bridges it in front, the hull of a convex one swept through a thin wall
//    bridges the wall's concave far side (a cup's rim), and thin slabs follow both;
//  - a base part that stands out of the mesh by more than `tolerance` on a ray from a pad or
//    finger face (same footprint), or from the palm's front face along the approach, toward
//    the object is left out (it would meet the pad, the finger or the palm where the object is
//    not); the other base parts stay, for the rest of the object.
// The result is then checked like any decomposition (concavity.hpp's pad_region_on_parts).
//
// Input: mesh BVH and base parts (metres, object frame), gripper, TCP pose, the simulated
// opening and the planned width (m). Output: the parts, as values. No state.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/simulation/decomposition.hpp"

namespace quadgrasp {

struct LocalPartsSettings {
  double tolerance = 0.0015;      ///< m, parts within this of the mesh (part_tolerance)
  double contact_depth = 0.003;   ///< m, how far past the planned contact the pads may press
  double footprint_margin = 0.0;  ///< m, added around each pad and finger face
};

struct LocalParts {
  ConvexDecomposition parts;  ///< kept base parts first, then the pad pieces
  int base_kept = 0;          ///< base parts kept
  int base_removed = 0;       ///< base parts left out (standing out near the fingers)
  int pad_pieces = 0;         ///< convex pieces of the mesh under the pads
};

LocalParts grasp_local_parts(const MeshBvh& mesh, const ConvexDecomposition& base,
                             const Gripper& gripper, const Eigen::Isometry3d& tcp, double opening,
                             double planned_width, const LocalPartsSettings& settings);

struct PalmClearance {
  double mesh = 0.0;       ///< m, smallest gap from the palm's front face to the mesh
  double parts = 0.0;      ///< m, the same to the parts
  double stand_out = 0.0;  ///< m, largest (mesh gap - parts gap) over the rays, >= 0
  /// m, smallest parts gap over the rays where the parts stand out by more than the
  /// tolerance: how far the object must move toward the palm before the palm meets a part
  /// where the mesh is not (+infinity: nowhere).
  double standing_out_gap = 0.0;
};

/// How far the parts stand out of the mesh toward the palm: rays along the approach
/// direction from the palm's front face (gripper_boxes' palm, a grid at `spacing` m), each
/// compared where it meets the mesh and where it meets the first part (+infinity: neither).
/// grasp_local_parts() leaves out the base parts that stand out there by more than its
/// tolerance; this measures what is left (docs/validation.md).
PalmClearance palm_clearance(const MeshBvh& mesh, const ConvexDecomposition& parts,
                             const Gripper& gripper, const Eigen::Isometry3d& tcp, double spacing,
                             double tolerance);

/// A convex part (vertices, outward triangles, facet planes, volume) from the hull of the
/// points (geometry/convex_hull.hpp); nullopt when the points are flat.
std::optional<ConvexPart> convex_part_of(const std::vector<Eigen::Vector3d>& points);

}  // namespace quadgrasp
