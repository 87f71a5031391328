#include "quadgrasp/segmentation/merge_heap.hpp"

#include <algorithm>
#include <limits>

namespace quadgrasp::segmentation {
namespace {

constexpr int kSizeBits = 24;  // merged sizes beyond 2^24 faces saturate (ties only)
constexpr std::uint64_t kSizeMask = (std::uint64_t{1} << kSizeBits) - 1;
constexpr double kMaxBucket = static_cast<double>(std::uint64_t{1} << (64 - kSizeBits)) - 1.0;

struct Later {
  bool operator()(const MergeCandidate& x, const MergeCandidate& y) const {
    if (x.key != y.key) return x.key > y.key;
    if (x.place != y.place) return x.place > y.place;
    if (x.a != y.a) return x.a > y.a;
    return x.b > y.b;
  }
};

}  // namespace

void MergeHeap::push(MergeCandidate c, int merged_size) {
  const double bucket = std::min(static_cast<double>(c.cost()) * inverse_quantum_, kMaxBucket);
  const auto size = std::min(static_cast<std::uint64_t>(merged_size), kSizeMask);
  c.key = (static_cast<std::uint64_t>(bucket) << kSizeBits) | size;
  heap_.push_back(c);
  std::push_heap(heap_.begin(), heap_.end(), Later{});  // smallest key on top
}

void MergeHeap::rebuild() { std::make_heap(heap_.begin(), heap_.end(), Later{}); }

MergeCandidate MergeHeap::pop() {
  std::pop_heap(heap_.begin(), heap_.end(), Later{});
  const MergeCandidate top = heap_.back();
  heap_.pop_back();
  return top;
}

}  // namespace quadgrasp::segmentation
