// Every place a line crosses a mesh: all t (either side of the origin) at which the line
// origin + t * direction meets a face (ray_triangle.hpp), sorted by t then face index, hits
// closer than kDuplicateHit along the line merged into the first (a line through a shared
// edge or vertex crosses once). Used to find contacts on a surface's faces and for the
// parity of point_in_mesh.hpp.
//
// Input: direction a unit vector (t in metres). Output: the hits as values.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

/// m: crossings closer than this along the line are one (shared edges and vertices).
inline constexpr double kDuplicateHit = 1e-9;

struct LineHit {
  double t = 0.0;  ///< signed parameter: point = origin + t * direction, m
  int face = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< m, the mesh's frame
};

/// The hits with the listed faces only (e.g. one surface's), by testing each of them.
std::vector<LineHit> intersect_line(const TriangleMesh& mesh, const std::vector<int>& faces,
                                    const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction);

/// The hits with every face of the mesh, over its BVH: the same result as listing all faces.
std::vector<LineHit> intersect_line(const MeshBvh& bvh, const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction);

/// The hits with the faces f for which selected[f] (one entry per face of the mesh; e.g. one
/// surface's faces, face_selection), over the BVH: the same result as listing those faces,
/// without testing every one of them along each line.
std::vector<LineHit> intersect_line(const MeshBvh& bvh, const std::vector<bool>& selected,
                                    const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction);

/// The selection of the listed faces for intersect_line: true at each of them, one entry per
/// face of the mesh. Indices outside [0, face_count) are ignored.
std::vector<bool> face_selection(int face_count, const std::vector<int>& faces);

}  // namespace quadgrasp
