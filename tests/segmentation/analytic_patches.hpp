// Open analytic patches for the segmentation tests, meshed as regular grids.
#pragma once

#include <cmath>

#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp::testing {

// Two triangles per cell of an (nu + 1) x (nv + 1) vertex grid stored row by row.
inline void add_grid_faces(TriangleMesh& mesh, int nu, int nv) {
  auto index = [&](int i, int j) { return i * (nv + 1) + j; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      mesh.faces.emplace_back(index(i, j), index(i + 1, j), index(i + 1, j + 1));
      mesh.faces.emplace_back(index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
}

// An open sheet bent to a circular arc of the given radius about the y axis (centre of
// curvature below it), width along the arc, depth along y; outward normal ~ +z.
inline TriangleMesh bent_sheet(double radius, double width, double depth, int nu, int nv) {
  TriangleMesh mesh;
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double angle = (static_cast<double>(i) / nu - 0.5) * width / radius;
      mesh.vertices.emplace_back(radius * std::sin(angle),
                                 (static_cast<double>(j) / nv - 0.5) * depth,
                                 radius * std::cos(angle) - radius);
    }
  add_grid_faces(mesh, nu, nv);
  return mesh;
}

}  // namespace quadgrasp::testing
