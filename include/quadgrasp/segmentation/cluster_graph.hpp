// The dual graph of face clustering: clusters are nodes, adjacency across shared edges links
// them. Starts as the mesh's dual graph (Topology::face_neighbors) and contracts on merges.
// Clusters are named by a slot: the index of one of their faces.
#pragma once

#include <boost/container/small_vector.hpp>
#include <vector>

#include "quadgrasp/mesh/topology.hpp"

namespace quadgrasp::segmentation {

class ClusterGraph {
 public:
  /// Most clusters are single triangles with at most three neighbours, and clusters seldom
  /// touch more than a handful: that many live inline, without a heap allocation each.
  static constexpr int kInlineNeighbors = 6;
  using NeighborList = boost::container::small_vector<int, kInlineNeighbors>;

  /// One cluster per face; neighbours from the topology (boundary and non-manifold edges
  /// link nothing).
  explicit ClusterGraph(const Topology& topology);

  /// Neighbour slots of a live cluster, ascending.
  const NeighborList& neighbors(int slot) const { return neighbors_[static_cast<size_t>(slot)]; }

  /// Contracts the edge (kept, absorbed): kept inherits absorbed's neighbours, absorbed
  /// becomes isolated. O(degree) plus the neighbours' degrees.
  void contract(int kept, int absorbed);

  /// Number of edges between live clusters.
  long edge_count() const { return edge_count_; }

 private:
  long edge_count_ = 0;
  std::vector<NeighborList> neighbors_;
  NeighborList scratch_;  // the union being built by contract(), reused
};

}  // namespace quadgrasp::segmentation
