#include "quadgrasp/geometry/ray_convex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadgrasp {
namespace {

// |n . u| below this: the ray runs parallel to the plane.
constexpr double kParallelRate = 1e-12;

}  // namespace

std::optional<double> ray_convex_entry(const std::vector<Eigen::Vector4d>& planes,
                                       const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& direction) {
  double t_enter = 0.0, t_exit = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector4d& p : planes) {
    const double distance = p.head<3>().dot(origin) + p[3];  // > 0 outside this plane
    const double rate = p.head<3>().dot(direction);
    if (std::abs(rate) < kParallelRate) {
      if (distance > 0.0) return std::nullopt;
      continue;
    }
    const double t = -distance / rate;
    if (rate < 0.0)
      t_enter = std::max(t_enter, t);
    else
      t_exit = std::min(t_exit, t);
    if (t_enter > t_exit) return std::nullopt;
  }
  return t_enter;
}

}  // namespace quadgrasp
