#include "quadgrasp/quality/wrench_space.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace quadgrasp {

std::vector<Eigen::Vector3d> limit_surface_directions(const LimitSurfaceSampling& s) {
  if (s.azimuths < 3 || s.rings < 0)
    throw std::invalid_argument("limit surface sampling needs >= 3 azimuths and >= 0 rings");
  std::vector<Eigen::Vector3d> d;
  d.reserve(static_cast<size_t>(s.count()));
  d.emplace_back(0.0, 0.0, 1.0);
  d.emplace_back(0.0, 0.0, -1.0);
  auto ring = [&](double latitude) {
    for (int k = 0; k < s.azimuths; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / s.azimuths;
      d.emplace_back(std::cos(latitude) * std::cos(phi), std::cos(latitude) * std::sin(phi),
                     std::sin(latitude));
    }
  };
  ring(0.0);
  for (int j = 1; j <= s.rings; ++j) {
    const double latitude = 0.5 * std::numbers::pi * j / (s.rings + 1);
    ring(latitude);
    ring(-latitude);
  }
  return d;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> contact_wrenches(const SoftContact& c,
                                                          const Eigen::Vector3d& center_of_mass,
                                                          double torque_scale,
                                                          const LimitSurfaceSampling& sampling) {
  if (!(torque_scale > 0.0)) throw std::invalid_argument("torque scale must be positive");
  if (!(c.friction >= 0.0) || !(c.torsion_radius >= 0.0))
    throw std::invalid_argument("friction and torsion radius must be non-negative");
  const Eigen::Vector3d n_in = -c.normal.normalized();
  const Eigen::Vector3d t_u = (c.tangent_u - c.tangent_u.dot(n_in) * n_in).normalized();
  const Eigen::Vector3d t_v = n_in.cross(t_u);
  const Eigen::Vector3d arm = c.position - center_of_mass;
  std::vector<Eigen::Vector3d> dirs = limit_surface_directions(sampling);
  if (c.torsion_radius == 0.0) {
    // Point contact: the equator only (the poles and rings would add interior points).
    dirs.assign(dirs.begin() + 2, dirs.begin() + 2 + sampling.azimuths);
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, static_cast<Eigen::Index>(dirs.size()));
  for (size_t i = 0; i < dirs.size(); ++i) {
    const Eigen::Vector3d& s = dirs[i];
    const Eigen::Vector3d f = n_in + c.friction * (s.x() * t_u + s.y() * t_v);
    const double tau = c.friction * c.torsion_radius * s.z();
    const Eigen::Index col = static_cast<Eigen::Index>(i);
    w.block<3, 1>(0, col) = f;
    w.block<3, 1>(3, col) = (arm.cross(f) + tau * n_in) / torque_scale;
  }
  return w;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> support_wrenches(const SoftContact& c,
                                                          const Eigen::Vector3d& center_of_mass,
                                                          double torque_scale) {
  if (!(torque_scale > 0.0)) throw std::invalid_argument("torque scale must be positive");
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : c.region_support)
    if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
  const Eigen::Vector3d n_in = -c.normal.normalized();
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Index col = static_cast<Eigen::Index>(i);
    w.block<3, 1>(0, col) = n_in;
    w.block<3, 1>(3, col) = (points[i] - center_of_mass).cross(n_in) / torque_scale;
  }
  return w;
}

WrenchSpace grasp_wrench_space(const std::vector<SoftContact>& contacts,
                               const Eigen::Vector3d& center_of_mass, double torque_scale,
                               const LimitSurfaceSampling& sampling) {
  WrenchSpace ws;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> parts;
  Eigen::Index total = 0;
  for (const SoftContact& c : contacts) {
    parts.push_back(contact_wrenches(c, center_of_mass, torque_scale, sampling));
    total += parts.back().cols();
  }
  ws.wrenches.resize(6, total);
  Eigen::Index at = 0;
  for (const auto& p : parts) {
    ws.wrenches.middleCols(at, p.cols()) = p;
    at += p.cols();
  }
  ws.hull = convex_hull(ws.wrenches);
  ws.epsilon = inner_distance(ws.hull, Eigen::VectorXd::Zero(6));
  return ws;
}

}  // namespace quadgrasp
