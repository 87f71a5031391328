#include "quadgrasp/geometry/faces_in_box.hpp"

#include <algorithm>

namespace quadgrasp {

std::vector<int> faces_in_box(const MeshBvh& bvh, const Eigen::Vector3d& lo,
                              const Eigen::Vector3d& hi) {
  // The box lies inside the ball about its centre through its corners: the BVH's point query
  // over that ball visits a superset of the faces meeting the box, the exact test keeps them.
  return faces_in_box_near(bvh, lo, hi, 0.5 * (lo + hi), 0.5 * (hi - lo).norm());
}

std::vector<int> faces_in_box_near(const MeshBvh& bvh, const Eigen::Vector3d& lo,
                                   const Eigen::Vector3d& hi, const Eigen::Vector3d& center,
                                   double radius) {
  std::vector<int> out;
  if (!(lo.array() <= hi.array()).all()) return out;
  const TriangleMesh& mesh = bvh.mesh();
  bvh.visit_near(center, radius, [&](int face, double r) {
    const auto [a, b, c] = mesh.corners(face);
    const Eigen::Vector3d face_lo = a.cwiseMin(b).cwiseMin(c);
    const Eigen::Vector3d face_hi = a.cwiseMax(b).cwiseMax(c);
    if ((face_lo.array() <= hi.array()).all() && (face_hi.array() >= lo.array()).all())
      out.push_back(face);
    return r;
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace quadgrasp
