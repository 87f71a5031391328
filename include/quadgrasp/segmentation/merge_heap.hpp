// The priority queue of candidate merges, with lazy invalidation: entries are never updated
// in place; each carries the versions of its two clusters at the time it was computed, and a
// popped entry whose clusters have changed since is discarded. O(log n) per push and pop (a
// 4-ary heap).
//
// Order: smallest cost first, with costs equal up to cost_quantum counted as ties; ties go to
// the smaller merged cluster (so equally flat faces grow many clusters evenly instead of one
// cluster absorbing faces one by one), then to the smaller `place` (a property of the merged
// cluster's geometry, so that the order of the faces does not decide), and only when that is
// equal too to the smaller slot pair.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace quadgrasp::segmentation {

/// The fitted model of a cluster.
enum class ClusterModel : std::uint8_t { kPlane, kQuadric };

struct MergeCandidate {
  /// Sort key set by push: quantised cost in the high bits, merged size in the low ones.
  std::uint64_t key = 0;
  /// The last tie-break, a property of the merged cluster's geometry (not of face order).
  float place = 0.0f;
  int a = 0, b = 0;  ///< slots, a < b
  std::uint32_t version_a = 0, version_b = 0;

  /// m, RMS distance of the merged cluster to its fit.
  float cost() const { return std::fabs(signed_cost_); }
  ClusterModel model() const {
    return std::signbit(signed_cost_) ? ClusterModel::kQuadric : ClusterModel::kPlane;
  }
  void set_fit(float cost, ClusterModel model) {
    signed_cost_ = model == ClusterModel::kQuadric ? -std::fabs(cost) : std::fabs(cost);
  }

 private:
  // The cost with the model in its sign bit (-0 is a quadric of cost 0): 32 bytes an entry,
  // half a cache line, for the heap's sift loops.
  float signed_cost_ = 0.0f;
};
static_assert(sizeof(MergeCandidate) == 32);

class MergeHeap {
 public:
  explicit MergeHeap(double cost_quantum) : inverse_quantum_(1.0 / cost_quantum) {}
  void reserve(std::size_t n) { heap_.reserve(n); }
  /// merged_size: faces in the merged cluster (the tie-break).
  void push(MergeCandidate candidate, int merged_size);
  bool empty() const { return heap_.empty(); }
  /// Removes and returns the best entry (which may be stale: the caller checks versions).
  MergeCandidate pop();
  std::size_t size() const { return heap_.size(); }
  /// Drops the entries for which stale(entry) is true and restores the heap: O(size). Keeps
  /// the heap (and its cache footprint) proportional to the live candidates.
  template <typename Stale>
  void compact(Stale stale) {
    heap_.erase(std::remove_if(heap_.begin(), heap_.end(), stale), heap_.end());
    rebuild();
  }

 private:
  void rebuild();
  double inverse_quantum_;
  std::vector<MergeCandidate> heap_;
};

}  // namespace quadgrasp::segmentation
