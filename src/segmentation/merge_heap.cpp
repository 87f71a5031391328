#include "quadgrasp/segmentation/merge_heap.hpp"

#include <algorithm>
#include <limits>

namespace quadgrasp::segmentation {
namespace {

constexpr int kSizeBits = 24;  // merged sizes beyond 2^24 faces saturate (ties only)
constexpr std::uint64_t kSizeMask = (std::uint64_t{1} << kSizeBits) - 1;
constexpr double kMaxBucket = static_cast<double>(std::uint64_t{1} << (64 - kSizeBits)) - 1.0;

// x comes out of the heap before y: the order of the header (a strict total order on the
// entries that are current; equal entries are the same pair, and at most one is current).
bool earlier(const MergeCandidate& x, const MergeCandidate& y) {
  if (x.key != y.key) return x.key < y.key;
  if (x.place != y.place) return x.place < y.place;
  if (x.a != y.a) return x.a < y.a;
  return x.b < y.b;
}

// A 4-ary heap: half the levels of a binary one, and a node's four children are adjacent
// (128 bytes), so a pop touches half as many cache lines of a heap much larger than the
// cache (the heap of a 16k-face mesh is a few MB). Any heap pops the current entries in the
// same order, the order being total on them.
constexpr std::size_t kArity = 4;

// Moves c down from the hole at `hole` to its place among the first `size` entries.
void sift_down(std::vector<MergeCandidate>& heap, std::size_t hole, const MergeCandidate& c) {
  const std::size_t size = heap.size();
  for (;;) {
    const std::size_t first = kArity * hole + 1;
    if (first >= size) break;
    const std::size_t last = std::min(first + kArity, size);
    std::size_t best = first;
    for (std::size_t child = first + 1; child < last; ++child)
      if (earlier(heap[child], heap[best])) best = child;
    if (!earlier(heap[best], c)) break;
    heap[hole] = heap[best];
    hole = best;
  }
  heap[hole] = c;
}

}  // namespace

void MergeHeap::push(MergeCandidate c, int merged_size) {
  const double bucket = std::min(static_cast<double>(c.cost()) * inverse_quantum_, kMaxBucket);
  const auto size = std::min(static_cast<std::uint64_t>(merged_size), kSizeMask);
  c.key = (static_cast<std::uint64_t>(bucket) << kSizeBits) | size;
  std::size_t hole = heap_.size();
  heap_.emplace_back();
  while (hole > 0) {
    const std::size_t parent = (hole - 1) / kArity;
    if (!earlier(c, heap_[parent])) break;
    heap_[hole] = heap_[parent];
    hole = parent;
  }
  heap_[hole] = c;
}

void MergeHeap::rebuild() {
  if (heap_.size() < 2) return;
  for (std::size_t node = (heap_.size() - 2) / kArity + 1; node-- > 0;)
    sift_down(heap_, node, MergeCandidate(heap_[node]));
}

MergeCandidate MergeHeap::pop() {
  const MergeCandidate top = heap_.front();
  const MergeCandidate last = heap_.back();
  heap_.pop_back();
  if (heap_.empty()) return top;
  // Floyd's pop: the hole goes down to a leaf along the least children (no comparison with
  // `last` on the way, which mostly belongs near the bottom), then `last` rises from there.
  // Written out rather than through helpers shared with sift_down and push: so folded, the
  // 1M-face segmentation ran 15% slower (docs/profile.md, stop 24).
  const std::size_t size = heap_.size();
  std::size_t hole = 0;
  for (;;) {
    const std::size_t first = kArity * hole + 1;
    if (first >= size) break;
    const std::size_t end = std::min(first + kArity, size);
    std::size_t best = first;
    for (std::size_t child = first + 1; child < end; ++child)
      if (earlier(heap_[child], heap_[best])) best = child;
    heap_[hole] = heap_[best];
    hole = best;
  }
  while (hole > 0) {
    const std::size_t parent = (hole - 1) / kArity;
    if (!earlier(last, heap_[parent])) break;
    heap_[hole] = heap_[parent];
    hole = parent;
  }
  heap_[hole] = last;
  return top;
}

}  // namespace quadgrasp::segmentation
