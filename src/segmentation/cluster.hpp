// Internal: the clustering driver and the description of clusters as surfaces.
#pragma once

#include <vector>

#include "../core/large_buffer_allocator.hpp"
#include "quadgrasp/segmentation/fit.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::segmentation {

/// The degree <= 2 moments of every face (and, during clustering, of every cluster, at the
/// slot of one of its faces): what every candidate merge's plane test reads, 80 bytes a face.
/// The rest of a face's moments (296 bytes) is computed where it is needed rather than stored
/// for every face.
using PlaneMomentArray = std::vector<PlaneMoments, LargeBufferAllocator<PlaneMoments>>;

/// Moments of face f in the frame (the same numbers wherever computed: the clustering and
/// the description each compute them rather than share an array of 376 bytes a face).
QuadricMoments face_moment(const TriangleMesh& mesh, const FitFrame& frame, int f);

/// The degree <= 2 part of face_moment() of every face.
PlaneMomentArray face_plane_moments(const TriangleMesh& mesh, const FitFrame& frame);

/// Runs the greedy merging to the end and returns the merge tree. face_planes as
/// face_plane_moments(mesh, frame): the working copy, a merge is `a += b` (taken by value, so
/// a caller that does not need them again moves them in).
MergeTree cluster_faces(const TriangleMesh& mesh, PlaneMomentArray face_planes,
                        const Topology& topology, const FitFrame& frame,
                        const SegmentationOptions& options);

/// Builds the segmentation after `merge_count` merges of tree (each cluster's moments summed
/// from face_moment(), face by face in ascending order).
Segmentation describe_clusters(const TriangleMesh& mesh, const Topology& topology,
                               const FitFrame& frame, MergeTree tree, int merge_count,
                               const SegmentationOptions& options);

}  // namespace quadgrasp::segmentation
