// Whether a point lies inside a closed mesh: the parity of the crossings of a ray from it
// (line_hits.hpp over the BVH, t > 0) along kParityDirection, a fixed direction chosen off
// the axes and diagonals so that it does not run along the faces or edges of axis-aligned
// meshes. Points outside the mesh's bounding box are outside.
//
// Closed meshes only: on a mesh with holes the answer depends on whether the ray leaves
// through a hole (a point may be reported outside although enclosed, or inside a cup's open
// side). A point on the surface may go either way.
#pragma once

#include <Eigen/Core>

#include "quadgrasp/geometry/mesh_bvh.hpp"

namespace quadgrasp {

/// Unit direction of the parity ray.
inline const Eigen::Vector3d kParityDirection =
    Eigen::Vector3d(0.5773, 0.5921, 0.5623).normalized();

bool point_in_mesh(const MeshBvh& bvh, const Eigen::Vector3d& point);

}  // namespace quadgrasp
