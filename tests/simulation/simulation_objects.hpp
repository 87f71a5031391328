// Shared pieces of the simulation tests: the analytic grooved box, top-down grasps, mass
// properties and one decomposition cache for a test binary.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <vector>

#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/simulation/decomposition.hpp"
#include "quadgrasp/simulation/validate.hpp"

namespace quadgrasp::testing {

// A box 2a (x) by L (y) by 2h (z) with a groove of depth d and height 2w, centred at z0, cut
// along y into both x faces: the cross-section in the x-z plane, extruded along y. Its
// volume is 2a L 2h - 2 d 2w L.
struct GroovedBox {
  double a = 0.025, length = 0.05, h = 0.05, d = 0.003, w = 0.002, z0 = 0.03;
  double volume() const { return 2 * a * length * 2 * h - 2 * d * 2 * w * length; }
};

inline TriangleMesh grooved_box(const GroovedBox& b) {
  // The outline, counter-clockwise in (x, z), and its three convex pieces (bottom slab,
  // the neck between the grooves, top slab), each listed by outline index.
  const std::vector<Eigen::Vector2d> outline = {{-b.a, -b.h},
                                                {b.a, -b.h},
                                                {b.a, b.z0 - b.w},
                                                {b.a - b.d, b.z0 - b.w},
                                                {b.a - b.d, b.z0 + b.w},
                                                {b.a, b.z0 + b.w},
                                                {b.a, b.h},
                                                {-b.a, b.h},
                                                {-b.a, b.z0 + b.w},
                                                {-b.a + b.d, b.z0 + b.w},
                                                {-b.a + b.d, b.z0 - b.w},
                                                {-b.a, b.z0 - b.w}};
  const std::vector<std::vector<int>> pieces = {
      {0, 1, 2, 3, 10, 11}, {10, 3, 4, 9}, {8, 9, 4, 5, 6, 7}};
  TriangleMesh mesh;
  const int n = static_cast<int>(outline.size());
  for (double y : {-0.5 * b.length, 0.5 * b.length})
    for (const Eigen::Vector2d& p : outline) mesh.vertices.emplace_back(p.x(), y, p.y());
  // Caps: (p1 - p0) x (p2 - p0) of a counter-clockwise (x, z) triangle points along -y, so
  // the +y cap is reversed; the walls run each outline edge backwards at -y.
  for (const std::vector<int>& piece : pieces) {
    for (size_t k = 1; k + 1 < piece.size(); ++k) {
      mesh.faces.emplace_back(piece[0], piece[k], piece[k + 1]);
      mesh.faces.emplace_back(n + piece[0], n + piece[k + 1], n + piece[k]);
    }
  }
  for (int i = 0; i < n; ++i) {  // side walls, outward
    const int j = (i + 1) % n;
    mesh.faces.emplace_back(i, n + j, j);
    mesh.faces.emplace_back(i, n + i, n + j);
  }
  return mesh;
}

/// One decomposition per mesh for a test binary, on disk too (ctest runs each test in its
/// own process).
inline std::shared_ptr<DecompositionCache> suite_cache() {
  static const auto cache = std::make_shared<DecompositionCache>(
      (std::filesystem::temp_directory_path() / "quadgrasp-test-decompositions").string());
  return cache;
}

/// The TCP at `position` approaching along -z (down), closing along x.
inline GraspPose top_down(const Eigen::Vector3d& position, double width) {
  GraspPose g;
  g.rank = 1;
  g.tcp.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  g.tcp.translation() = position;
  g.width = width;
  return g;
}

inline MassProperties mass_of(const TriangleMesh& mesh) {
  return compute_mass_properties(mesh, compute_topology(mesh), kDefaultDensity);
}

}  // namespace quadgrasp::testing
