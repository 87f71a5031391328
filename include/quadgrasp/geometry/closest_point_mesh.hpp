// The point of a mesh's surface closest to a point, over the mesh's BVH (each candidate face
// by closest_point_on_triangle), ties by face index: the same as a loop over every face.
//
// Input: the BVH and a point (m). Output: the closest point, its face and the distance (m);
// face -1 and an infinite distance for an empty mesh.
#pragma once

#include <Eigen/Core>

#include "quadgrasp/geometry/mesh_bvh.hpp"

namespace quadgrasp {

struct MeshPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< m, the mesh's frame
  int face = -1;
  double distance = 0.0;  ///< m
};

MeshPoint closest_point_on_mesh(const MeshBvh& bvh, const Eigen::Vector3d& point);

}  // namespace quadgrasp
