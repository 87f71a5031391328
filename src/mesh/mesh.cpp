#include "quadgrasp/mesh/mesh.hpp"

#include <cmath>
#include <limits>

namespace quadgrasp {

Eigen::Vector3d face_area_vector(const TriangleMesh& mesh, int f) {
  const auto [a, b, c] = mesh.corners(f);
  return (b - a).cross(c - a);
}

double face_area(const TriangleMesh& mesh, int f) { return 0.5 * face_area_vector(mesh, f).norm(); }

Eigen::Vector3d face_normal(const TriangleMesh& mesh, int f) {
  const Eigen::Vector3d n = face_area_vector(mesh, f);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d face_centroid(const TriangleMesh& mesh, int f) {
  const auto [a, b, c] = mesh.corners(f);
  return (a + b + c) / 3.0;
}

Eigen::Vector3d facing_normal(const TriangleMesh& mesh, const std::vector<int>& faces,
                              const Eigen::Vector3d& normal, double max_angle,
                              const Eigen::Vector3d& center, double radius) {
  const double min_cosine = std::cos(max_angle);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int f : faces) {
    if (f < 0 || f >= mesh.face_count()) continue;
    if ((face_centroid(mesh, f) - center).squaredNorm() > radius * radius) continue;
    const Eigen::Vector3d area = face_area_vector(mesh, f);
    const double length = area.norm();
    if (length > 0.0 && area.dot(normal) >= min_cosine * length) sum += area;
  }
  return sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : normal;
}

BoundingBox bounding_box(const TriangleMesh& mesh) {
  BoundingBox box;
  if (mesh.faces.empty()) {
    return box;
  }
  box.min.setConstant(std::numeric_limits<double>::infinity());
  box.max.setConstant(-std::numeric_limits<double>::infinity());
  for (const Eigen::Vector3i& t : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = mesh.vertices[static_cast<size_t>(t[k])];
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  }
  return box;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (int f = 0; f < mesh.face_count(); ++f) {
    area += face_area(mesh, f);
  }
  return area;
}

TriangleMesh scaled(const TriangleMesh& mesh, double scale) {
  TriangleMesh out = mesh;
  for (Eigen::Vector3d& v : out.vertices) {
    v *= scale;
  }
  return out;
}

}  // namespace quadgrasp
