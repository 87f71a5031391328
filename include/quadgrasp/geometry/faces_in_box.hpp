// The faces whose bounding boxes meet an axis-aligned box: the candidates for any query that
// sweeps a known region. (The pad gap raster of candidates/pad_gap.hpp, which used it, now
// tests the face tree's boxes against its prism itself: geometry/face_tree.hpp.)
//
// Input: the mesh's BVH (mesh_bvh.hpp) and the box's corners lo <= hi (m, object frame).
// Output: the faces, ascending, each once: exactly those whose corners' bounding box (double
// precision, unpadded) meets the closed box, the same as a loop over every face.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quadgrasp/geometry/mesh_bvh.hpp"

namespace quadgrasp {

std::vector<int> faces_in_box(const MeshBvh& bvh, const Eigen::Vector3d& lo,
                              const Eigen::Vector3d& hi);

/// As faces_in_box, searching only the BVH's boxes within `radius` (m) of `center`: for a
/// region much smaller than its axis-aligned box (a turned prism inside the ball), fewer faces
/// are visited. Output: ascending, each once; every face with a point both in the box and in
/// the ball is in it, and only faces whose bounding boxes meet the box are.
std::vector<int> faces_in_box_near(const MeshBvh& bvh, const Eigen::Vector3d& lo,
                                   const Eigen::Vector3d& hi, const Eigen::Vector3d& center,
                                   double radius);

}  // namespace quadgrasp
