// Internal: the clustering driver and the description of clusters as surfaces.
#pragma once

#include <vector>

#include "../core/large_buffer_allocator.hpp"
#include "quadgrasp/segmentation/fit.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::segmentation {

/// The normalised frame of a mesh: bounding-box centre, half diagonal.
FitFrame fit_frame(const TriangleMesh& mesh);

/// Per-face moments: 376 bytes a face, the largest array of the segmentation.
using MomentsBuffer = std::vector<QuadricMoments, LargeBufferAllocator<QuadricMoments>>;

/// Moments of every face in the frame.
MomentsBuffer face_moments(const TriangleMesh& mesh, const FitFrame& frame);

/// Runs the greedy merging to the end and returns the merge tree.
MergeTree cluster_faces(MomentsBuffer moments, const Topology& topology, const FitFrame& frame,
                        const SegmentationOptions& options);

/// Builds the segmentation after `merge_count` merges of tree.
Segmentation describe_clusters(const TriangleMesh& mesh, const Topology& topology,
                               const FitFrame& frame, MergeTree tree, int merge_count,
                               const SegmentationOptions& options);

}  // namespace quadgrasp::segmentation
