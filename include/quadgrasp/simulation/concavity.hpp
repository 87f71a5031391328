// Where MuJoCo's convex-hull collision can be trusted on a concave object.
//
// MuJoCo collides a mesh as its convex hull. analyse_convexity() compares the hull volume
// (Qhull) with the mesh volume; above the ratio the object is concave and a simulated grasp
// is only trusted where the hull and the mesh agree:
//  - pad_region_on_hull(): rays along the closing direction from each open pad, on a grid
//    over the pad, meet the hull; where the hull surface is within `contact_depth` of the
//    nearest hull point (the part of the hull the pad presses), the mesh must be within
//    `tolerance` behind the hull. A pad that starts inside the hull fails.
//  - distance_to_mesh(): each contact point of a simulation must lie on the mesh surface
//    within a tolerance (checked by the simulation after closing and at the end).
// Input: mesh (metres, object frame); output: plain values. No state.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "quadgrasp/geometry/convex_hull.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

/// Hull volume over mesh volume above which an object is treated as concave (every grasp
/// then checked against the mesh). Scans of convex objects (YCB lemon 1.008, tennis ball
/// 1.005) stay within 1%; a dented box scan (sugar box 1.036) is already checked.
inline constexpr double kConcaveVolumeRatio = 1.02;

struct ConvexityAnalysis {
  double mesh_volume = 0.0;  ///< m^3
  double hull_volume = 0.0;  ///< m^3
  double volume_ratio = 1.0;
  bool concave = false;
  /// Hull facets as planes (n, d): n . x + d <= 0 inside, n unit outward.
  std::vector<Eigen::Vector4d> hull_planes;
};

/// Convex hull of the mesh's vertices (geometry/convex_hull.hpp) against the mesh volume. Throws
/// InputError if the hull cannot be built (flat or degenerate mesh).
ConvexityAnalysis analyse_convexity(const TriangleMesh& mesh, double mesh_volume,
                                    double concave_ratio = kConcaveVolumeRatio);
/// The same from the hull already built (with its volume; ObjectModel::hull).
ConvexityAnalysis analyse_convexity(const HalfspaceHull& hull, double mesh_volume,
                                    double concave_ratio = kConcaveVolumeRatio);

struct HullAgreement {
  bool agrees = true;
  std::string reason;      ///< empty when agrees
  double worst_gap = 0.0;  ///< m, largest mesh-behind-hull distance over the pressed rays
};

/// The pads' region check above, for the pads at `opening` (m) with the TCP pose in the
/// object frame.
HullAgreement pad_region_on_hull(const MeshBvh& mesh, const ConvexityAnalysis& hull,
                                 const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                 double opening, double contact_depth, double tolerance);

/// Distance from a point to the mesh surface (closest_point_mesh.hpp), m.
double distance_to_mesh(const MeshBvh& mesh, const Eigen::Vector3d& point);

}  // namespace quadgrasp
