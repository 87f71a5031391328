// The first face a ray meets: the smallest t >= 0 at which origin + t * direction crosses a
// face of the mesh (either side of the face; ray_triangle.hpp's test), ties by face index.
//
// Input: the mesh's BVH, origin (m) and direction (not zero; t in its units).
// Output: the hit, or none when the ray leaves the mesh's box without meeting a face.
#pragma once

#include <optional>

#include "quadgrasp/geometry/line_hits.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"

namespace quadgrasp {

std::optional<LineHit> first_ray_hit(const MeshBvh& bvh, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction);

}  // namespace quadgrasp
