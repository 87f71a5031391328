#include "quadgrasp/geometry/line_hits.hpp"

#include <algorithm>
#include <limits>

#include "quadgrasp/geometry/ray_triangle.hpp"

namespace quadgrasp {
namespace {

void add_hit(const TriangleMesh& mesh, int face, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& direction, std::vector<LineHit>& hits) {
  const auto [a, b, c] = mesh.corners(face);
  if (const std::optional<double> t = line_triangle_intersection(origin, direction, a, b, c))
    hits.push_back({*t, face, origin + *t * direction});
}

std::vector<LineHit> sorted_unique(std::vector<LineHit> hits) {
  std::sort(hits.begin(), hits.end(), [](const LineHit& x, const LineHit& y) {
    return x.t < y.t || (x.t == y.t && x.face < y.face);
  });
  std::vector<LineHit> unique;
  for (const LineHit& h : hits) {
    if (unique.empty() || h.t - unique.back().t > kDuplicateHit) unique.push_back(h);
  }
  return unique;
}

}  // namespace

std::vector<LineHit> intersect_line(const TriangleMesh& mesh, const std::vector<int>& faces,
                                    const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction) {
  std::vector<LineHit> hits;
  for (int f : faces) add_hit(mesh, f, origin, direction, hits);
  return sorted_unique(std::move(hits));
}

std::vector<LineHit> intersect_line(const MeshBvh& bvh, const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<LineHit> hits;
  bvh.visit_ray(origin, direction, -kInf, kInf, [&](int face, double t_max) {
    add_hit(bvh.mesh(), face, origin, direction, hits);
    return t_max;
  });
  return sorted_unique(std::move(hits));
}

std::vector<LineHit> intersect_line(const MeshBvh& bvh, const std::vector<bool>& selected,
                                    const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<LineHit> hits;
  bvh.visit_ray(origin, direction, -kInf, kInf, [&](int face, double t_max) {
    if (selected[static_cast<size_t>(face)]) add_hit(bvh.mesh(), face, origin, direction, hits);
    return t_max;
  });
  return sorted_unique(std::move(hits));
}

std::vector<bool> face_selection(int face_count, const std::vector<int>& faces) {
  std::vector<bool> selected(static_cast<size_t>(std::max(face_count, 0)), false);
  for (int f : faces)
    if (f >= 0 && f < face_count) selected[static_cast<size_t>(f)] = true;
  return selected;
}

}  // namespace quadgrasp
