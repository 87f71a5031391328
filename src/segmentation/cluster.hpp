// Internal: the clustering driver and the description of clusters as surfaces.
#pragma once

#include <vector>

#include "../core/large_buffer_allocator.hpp"
#include "quadgrasp/segmentation/fit.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::segmentation {

/// Moments of every face (and, during clustering, of every cluster, at the slot of one of its
/// faces), in two arrays: the degree <= 2 part that every candidate merge's plane test reads
/// (80 bytes a face) apart from the rest (296 bytes), so the merge loop's most frequent reads
/// stay within a fifth of the memory. Both are the largest arrays of the segmentation.
struct SplitMoments {
  std::vector<PlaneMoments, LargeBufferAllocator<PlaneMoments>> plane;
  std::vector<HigherMoments, LargeBufferAllocator<HigherMoments>> higher;

  std::size_t size() const { return plane.size(); }
  void push_back(const QuadricMoments& m) {
    plane.push_back(plane_part(m));
    higher.push_back(higher_part(m));
  }
  QuadricMoments at(std::size_t slot) const { return join_moments(plane[slot], higher[slot]); }
  /// Slot `into` takes the sum of both (a merge is `a += b`).
  void absorb(std::size_t into, std::size_t from);
};

/// Moments of face f in the frame (the same numbers wherever computed: the clustering and
/// the description each compute them rather than share an array of 376 bytes a face).
QuadricMoments face_moment(const TriangleMesh& mesh, const FitFrame& frame, int f);

/// Moments of every face in the frame.
SplitMoments face_moments(const TriangleMesh& mesh, const FitFrame& frame);

/// Runs the greedy merging to the end and returns the merge tree. face_moments as
/// face_moments(): the working copy, a merge is `a += b` (taken by value, so a caller that
/// does not need them again moves them in).
MergeTree cluster_faces(SplitMoments face_moments, const Topology& topology, const FitFrame& frame,
                        const SegmentationOptions& options);

/// Builds the segmentation after `merge_count` merges of tree (each cluster's moments summed
/// from face_moment(), face by face in ascending order).
Segmentation describe_clusters(const TriangleMesh& mesh, const Topology& topology,
                               const FitFrame& frame, MergeTree tree, int merge_count,
                               const SegmentationOptions& options);

}  // namespace quadgrasp::segmentation
