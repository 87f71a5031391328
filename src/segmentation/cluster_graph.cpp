#include "quadgrasp/segmentation/cluster_graph.hpp"

#include <algorithm>
#include <iterator>

namespace quadgrasp::segmentation {
namespace {

using NeighborList = ClusterGraph::NeighborList;

// In a sorted list naming `from`, names `to` instead (once), keeping it sorted: one shift.
void rename_neighbor(NeighborList& list, int from, int to) {
  const auto at = std::lower_bound(list.begin(), list.end(), from);
  if (at == list.end() || *at != from) return;
  if (std::binary_search(list.begin(), list.end(), to)) {
    list.erase(at);
    return;
  }
  *at = to;
  // Move `to` to its place: rotate it left or right past the neighbours it now precedes.
  if (to < from) {
    const auto place = std::lower_bound(list.begin(), at, to);
    std::rotate(place, at, at + 1);
  } else {
    const auto place = std::lower_bound(at + 1, list.end(), to);
    std::rotate(at, at + 1, place);
  }
}

}  // namespace

ClusterGraph::ClusterGraph(const Topology& topology) : neighbors_(topology.face_neighbors.size()) {
  for (size_t f = 0; f < topology.face_neighbors.size(); ++f) {
    NeighborList& list = neighbors_[f];
    for (int g : topology.face_neighbors[f])
      if (g != kNoNeighbor && g != static_cast<int>(f)) list.push_back(g);
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    edge_count_ += static_cast<long>(list.size());
  }
  edge_count_ /= 2;
}

void ClusterGraph::contract(int kept, int absorbed) {
  NeighborList& k = neighbors_[static_cast<size_t>(kept)];
  NeighborList& a = neighbors_[static_cast<size_t>(absorbed)];
  const long before = static_cast<long>(k.size() + a.size()) - 1;
  for (int n : a)
    if (n != kept) rename_neighbor(neighbors_[static_cast<size_t>(n)], absorbed, kept);
  scratch_.clear();
  std::set_union(k.begin(), k.end(), a.begin(), a.end(), std::back_inserter(scratch_));
  scratch_.erase(std::remove_if(scratch_.begin(), scratch_.end(),
                                [&](int n) { return n == kept || n == absorbed; }),
                 scratch_.end());
  k.assign(scratch_.begin(), scratch_.end());
  a.clear();
  edge_count_ += static_cast<long>(k.size()) - before;
}

}  // namespace quadgrasp::segmentation
