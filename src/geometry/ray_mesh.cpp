#include "quadgrasp/geometry/ray_mesh.hpp"

#include <limits>

#include "quadgrasp/geometry/ray_triangle.hpp"

namespace quadgrasp {

std::optional<LineHit> first_ray_hit(const MeshBvh& bvh, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction) {
  std::optional<LineHit> best;
  bvh.visit_ray(
      origin, direction, 0.0, std::numeric_limits<double>::infinity(), [&](int face, double t_max) {
        const auto [a, b, c] = bvh.mesh().corners(face);
        const std::optional<double> t = line_triangle_intersection(origin, direction, a, b, c);
        if (!t || *t < 0.0) return t_max;
        if (!best || *t < best->t || (*t == best->t && face < best->face))
          best = LineHit{*t, face, origin + *t * direction};
        return best->t;
      });
  return best;
}

}  // namespace quadgrasp
