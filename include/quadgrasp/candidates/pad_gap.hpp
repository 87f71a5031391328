// The gap between a pad's face and the mesh under it: the distance from the face to the
// first mesh face met along the closing direction, sampled on a regular grid of parallel
// rays over the pad rectangle. All rays are parallel, so the grid is cast as an orthographic
// depth raster (each triangle projected on the pad's plane writes the rays it covers), which
// costs O(faces under the pad + rays) instead of rays x faces.
//
// Inputs: the mesh's BVH (geometry/mesh_bvh.hpp: object frame, metres; the faces under the
// pad come from its box tree, geometry/face_tree.hpp, the boxes tested against the prism the
// rays sweep), the pad's face
// (centre, in-plane axes, closing direction toward the object), the window of the pad
// rectangle to sample, the grid size and the depth range. Output: a GapField value.
// Only faces turned toward the pad (outward normal against the closing direction) are seen:
// the first surface a closing pad meets.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

/// Where grasp contacts come from: the fitted surfaces alone (the paper's closed forms), or
/// the mesh under the pads (closed forms kept where the pad lies wholly on its fitted patch).
enum class ContactModel { kFitted, kMesh };

/// "fitted", "mesh".
const char* to_string(ContactModel model);

/// A pad's contact face in the object frame.
struct PadPlane {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();    ///< m, centre of the pad face
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitY();   ///< unit, in the face
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitZ();   ///< unit, in the face
  Eigen::Vector3d closing = Eigen::Vector3d::UnitX();  ///< unit, from the pad toward the object
  double half_u = 0.01;                                ///< m
  double half_v = 0.01;                                ///< m
};

/// The sampled gap. Ray (i, j) starts at center + u_i axis_u + v_j axis_v, u_i = u0 + (i+1/2) du,
/// v_j = v0 + (j+1/2) dv; gap is the signed distance along `closing` to the first face
/// (negative: the mesh stands out of the face plane), +infinity where none in range.
struct GapField {
  int nu = 0, nv = 0;
  double u0 = 0.0, v0 = 0.0, du = 0.0, dv = 0.0;  ///< m
  std::vector<double> gap;                        ///< m, index i * nv + j
  std::vector<int> face;                          ///< the face hit, -1 where none

  double cell_area() const { return du * dv; }
  Eigen::Vector2d cell_center(int i, int j) const {
    return {u0 + (i + 0.5) * du, v0 + (j + 0.5) * dv};
  }
  int hits() const;
  double min_gap() const;  ///< +infinity when nothing was hit
};

/// Samples the gap over the window [u_lo, u_hi] x [v_lo, v_hi] (pad coordinates, m) on an
/// nu x nv grid, seeing faces with gap in [-behind, ahead] (m). Throws std::invalid_argument
/// for an empty window or grid.
GapField pad_gap_field(const MeshBvh& bvh, const PadPlane& pad, const Eigen::Vector2d& window_lo,
                       const Eigen::Vector2d& window_hi, int nu, int nv, double behind,
                       double ahead);

/// The whole pad rectangle at the default resolution.
GapField pad_gap_field(const MeshBvh& bvh, const PadPlane& pad, double behind, double ahead);

/// Rays per pad side in pad_gap_field's default: 32 x 32 rays, cells of 0.6 mm on a 20 mm pad.
inline constexpr int kPadGapRays = 32;

/// Where a closing pad first touches: the default field's least gap, at its first cell
/// (lowest i nv + j) and that cell's face.
struct PadTouch {
  double gap = 0.0;                              ///< m, as GapField::gap
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();  ///< m, the cell's centre in pad coordinates
  int face = -1;
};

/// The same as the least gap of pad_gap_field(bvh, pad, behind, ahead) (bit for bit: the same
/// arithmetic per ray), found by branch and bound over the box tree, nearest boxes first:
/// boxes and faces wholly deeper than the least gap found so far are skipped, so only the
/// mesh in front of the first touch is rastered. None when no ray meets the mesh.
std::optional<PadTouch> pad_first_touch(const MeshBvh& bvh, const PadPlane& pad, double behind,
                                        double ahead);

/// Whether two pads sweep the same prism: the same centre, closing direction and half sides,
/// each in-plane axis the same or reversed (exactly: a posture's two closing senses put a pad
/// there with axis_u reversed, its approach reversed with both reversed).
bool sweeps_the_same_prism(const PadPlane& a, const PadPlane& b);

/// pad_first_touch for pads that all sweep the same prism (sweeps_the_same_prism; else throws
/// std::invalid_argument), each bit for bit its own pad_first_touch, from one search: the
/// boxes and faces are tested once and each face rastered for each pad.
std::vector<std::optional<PadTouch>> pad_first_touches(const MeshBvh& bvh,
                                                       const std::vector<PadPlane>& pads,
                                                       double behind, double ahead);

}  // namespace quadgrasp
