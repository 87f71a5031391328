// Solids of revolution about z for tests: a closed profile (r, z) from the axis to the axis,
// revolved. The recessed-lid can and the open cup of issue 13 are generated with it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/primitives.hpp"

namespace quadgrasp::testing {

/// The profile's points (r >= 0, m), first and last on the axis (r = 0); `slices` around.
/// Wound outward (flipped if the profile's order would wind it inward).
inline TriangleMesh make_revolved(const std::vector<Eigen::Vector2d>& profile, int slices) {
  TriangleMesh m;
  const int n = static_cast<int>(profile.size());
  std::vector<std::vector<int>> ring(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = profile[static_cast<size_t>(i)];
    if (p.x() == 0.0) {
      ring[static_cast<size_t>(i)].assign(static_cast<size_t>(slices), m.vertex_count());
      m.vertices.emplace_back(0.0, 0.0, p.y());
      continue;
    }
    for (int s = 0; s < slices; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / slices;
      ring[static_cast<size_t>(i)].push_back(m.vertex_count());
      m.vertices.emplace_back(p.x() * std::cos(phi), p.x() * std::sin(phi), p.y());
    }
  }
  for (int i = 0; i + 1 < n; ++i)
    for (int s = 0; s < slices; ++s) {
      const int t = (s + 1) % slices;
      const auto& a = ring[static_cast<size_t>(i)];
      const auto& b = ring[static_cast<size_t>(i + 1)];
      const int a0 = a[static_cast<size_t>(s)], a1 = a[static_cast<size_t>(t)];
      const int b0 = b[static_cast<size_t>(s)], b1 = b[static_cast<size_t>(t)];
      if (a0 != a1) m.faces.emplace_back(a0, a1, b1);
      if (b0 != b1) m.faces.emplace_back(a0, b1, b0);
    }
  if (enclosed_volume(m) < 0.0)
    for (Eigen::Vector3i& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

/// A can `diameter` across and `height` high, standing on z = 0, whose two lids are recessed
/// `recess` inside rims `rim` thick (radially).
inline TriangleMesh make_recessed_can(double diameter, double height, double rim, double recess,
                                      int slices = 128) {
  const double r = 0.5 * diameter, ri = r - rim;
  return make_revolved({{0.0, recess},
                        {ri, recess},
                        {ri, 0.0},
                        {r, 0.0},
                        {r, height},
                        {ri, height},
                        {ri, height - recess},
                        {0.0, height - recess}},
                       slices);
}

/// An open cup: outer radius `radius`, wall `wall` thick, `height` high, base `base` thick,
/// standing on z = 0, open at the top.
inline TriangleMesh make_open_cup(double radius, double height, double wall, double base,
                                  int slices = 128) {
  const double ri = radius - wall;
  return make_revolved(
      {{0.0, 0.0}, {radius, 0.0}, {radius, height}, {ri, height}, {ri, base}, {0.0, base}}, slices);
}

/// A flared (conical) cup: the outer wall a cone from radius `bottom` at z = 0 to `top` at
/// `height`, the wall `wall` thick perpendicular to it, base `base` thick, open at the top.
/// Its wall's normal is tilted atan((top - bottom) / height) below the horizontal.
inline TriangleMesh make_flared_cup(double bottom, double top, double height, double wall,
                                    double base, int slices = 128) {
  const double slope = (top - bottom) / height;
  const double radial = wall * std::sqrt(1.0 + slope * slope);  // the wall, measured radially
  return make_revolved({{0.0, 0.0},
                        {bottom, 0.0},
                        {top, height},
                        {top - radial, height},
                        {bottom - radial + slope * base, base},
                        {0.0, base}},
                       slices);
}

}  // namespace quadgrasp::testing
