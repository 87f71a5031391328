#include "quadgrasp/geometry/ray_triangle.hpp"

#include <cmath>

namespace quadgrasp {

std::optional<double> line_triangle_intersection(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& direction,
                                                 const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                 const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d p = direction.cross(e2);
  const double det = e1.dot(p);
  // 1e-300: a zero-length edge never counts as non-parallel.
  if (std::abs(det) <= kParallelDeterminant * e1.squaredNorm() + 1e-300) return std::nullopt;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) * inv;
  if (u < -kBarycentricSlack || u > 1.0 + kBarycentricSlack) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = direction.dot(q) * inv;
  if (v < -kBarycentricSlack || u + v > 1.0 + kBarycentricSlack) return std::nullopt;
  return e2.dot(q) * inv;
}

}  // namespace quadgrasp
