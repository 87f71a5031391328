#include "quadgrasp/geometry/point_in_mesh.hpp"

#include "quadgrasp/geometry/line_hits.hpp"

namespace quadgrasp {

bool point_in_mesh(const MeshBvh& bvh, const Eigen::Vector3d& point) {
  const BoundingBox& box = bvh.bounds();
  for (int i = 0; i < 3; ++i) {
    if (point[i] < box.min[i] || point[i] > box.max[i]) return false;
  }
  int crossings = 0;
  for (const LineHit& h : intersect_line(bvh, point, kParityDirection)) {
    if (h.t > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace quadgrasp
