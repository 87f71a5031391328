// Mesh topology: the dual graph (faces adjacent across shared edges), boundary and
// non-manifold edges, orientation consistency and connected components.
//
// Input: a TriangleMesh. Output: a Topology value. An edge shared by exactly two faces makes
// them neighbours; faces meeting at a non-manifold edge (three or more faces) are not
// neighbours there, so segmentation never merges across it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

inline constexpr int kNoNeighbor = -1;

struct Topology {
  /// face_neighbors[f][k]: the face across edge (t[k], t[(k+1)%3]) of face f, or kNoNeighbor
  /// (boundary or non-manifold edge).
  std::vector<std::array<int, 3>> face_neighbors;
  /// Undirected edges (vertex pairs, smaller index first) used by exactly one face.
  std::vector<Eigen::Vector2i> boundary_edges;
  /// Undirected edges used by three or more faces.
  std::vector<Eigen::Vector2i> nonmanifold_edges;
  /// Manifold edges whose two faces traverse it in the same direction (inconsistent winding).
  int inconsistent_edges = 0;
  /// Connected component of each face (faces sharing a vertex are connected), 0-based, in
  /// order of each component's first face.
  std::vector<int> face_component;
  int component_count = 0;

  bool closed() const { return boundary_edges.empty(); }
  /// Closed, every edge manifold, winding consistent: a proper solid's surface.
  bool watertight() const {
    return boundary_edges.empty() && nonmanifold_edges.empty() && inconsistent_edges == 0;
  }
};

/// Builds the topology of mesh in O(F log F).
Topology compute_topology(const TriangleMesh& mesh);

/// Result of orient_outward().
struct Orientation {
  TriangleMesh mesh;            ///< consistently wound, outward where the component is closed
  int flipped_faces = 0;        ///< faces whose winding was reversed
  int inverted_components = 0;  ///< closed components that were inside-out as a whole
  /// The topology of the mesh as given, computed on the way: also the result's own when
  /// flipped_faces == 0 (no face changed).
  Topology input_topology;
};

/// Makes the winding consistent across manifold edges (breadth-first over the dual graph,
/// lowest face index first, so the result is deterministic) and turns every closed
/// component whose signed volume is negative outward.
Orientation orient_outward(TriangleMesh mesh);

}  // namespace quadgrasp
