#include "quadgrasp/geometry/closest_point_mesh.hpp"

#include <cmath>
#include <limits>

#include "quadgrasp/geometry/closest_point_triangle.hpp"

namespace quadgrasp {

MeshPoint closest_point_on_mesh(const MeshBvh& bvh, const Eigen::Vector3d& point) {
  MeshPoint best;
  double best_squared = std::numeric_limits<double>::infinity();
  bvh.visit_near(point, std::numeric_limits<double>::infinity(), [&](int face, double radius) {
    const auto [a, b, c] = bvh.mesh().corners(face);
    const Eigen::Vector3d q = closest_point_on_triangle(point, a, b, c);
    const double squared = (q - point).squaredNorm();
    if (squared < best_squared || (squared == best_squared && face < best.face)) {
      best_squared = squared;
      best.point = q;
      best.face = face;
    }
    return std::min(radius, std::sqrt(best_squared));
  });
  best.distance = std::sqrt(best_squared);
  return best;
}

}  // namespace quadgrasp
