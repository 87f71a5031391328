// The merge policy of face clustering: what a candidate merge of two clusters costs and as
// which model (plane or quadric) it is accepted, from the clusters' summed moments alone.
//
// A merged cluster is a plane whenever the plane fits within plane_first_fraction of the
// tolerance (Occam: the quadric is then not even solved); otherwise the better of the plane
// and the normal-constrained quadric (fit.hpp), unless that quadric is degenerate or
// misleading (scale-free normal misfit too large, either part fitted worse than the
// tolerance or than its own fit allows, or a homogeneous matrix of rank <= 2: plane pairs at
// creases), in which case the pair can only merge as a plane. Two broad parts facing away
// from each other are never one plane (a refused plane costs more than the tolerance).
//
// Inputs: each cluster's moments (normalised frame, moments.hpp) and the error of its own fit
// (normalised; 0 for a face). Output: MergeCost, normalised (multiply by FitFrame::scale for
// metres). The thresholds come from SegmentationOptions (metres) and are normalised once here.
#pragma once

#include <optional>

#include "quadgrasp/segmentation/fit.hpp"
#include "quadgrasp/segmentation/moments.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::segmentation {

/// A cluster's own fitting system (assemble_system of its moments), once assembled.
struct QuadricSystemCache {
  QuadricSystem system;
  bool assembled = false;
};

/// One cluster as the policy sees it.
struct ClusterView {
  const PlaneMoments& plane;
  const HigherMoments& higher;
  double own_error = 0.0;  ///< normalised RMS error of the fit that made it (0 for a face)
  /// Where the cluster's own system is kept, for a caller testing one cluster against each of
  /// its neighbours; null: assembled at each test that needs it.
  QuadricSystemCache* system = nullptr;
};

struct MergeCost {
  double cost = 0.0;  ///< normalised RMS error of the merged cluster's accepted fit
  bool quadric = false;
};

class MergePolicy {
 public:
  MergePolicy(const SegmentationOptions& options, const FitFrame& frame);
  /// Cost and model of merging a and b.
  MergeCost evaluate(const ClusterView& a, const ClusterView& b) const;
  /// The same, given plane_mean_squared_distance(a.plane, b.plane).
  MergeCost evaluate(const ClusterView& a, const ClusterView& b,
                     double plane_mean_squared_distance) const;
  /// evaluate()'s result when the degree <= 2 moments decide it (the plane fits within
  /// plane_first_fraction and neither part is broad enough to be folded), else nothing: a
  /// caller that does not store the higher moments of every cluster computes them only then.
  std::optional<MergeCost> plane_decides(const PlaneMoments& a, const PlaneMoments& b,
                                         double plane_mean_squared_distance) const;

 private:
  bool facing_away(const ClusterView& a, const ClusterView& b) const;
  bool may_fold(const PlaneMoments& a, const PlaneMoments& b) const;
  bool acceptable(const QuadricFit& quadric, double rival_rms, const ClusterView& a,
                  const ClusterView& b) const;

  const SegmentationOptions& options_;
  double tolerance_;      // normalised
  double plane_first_;    // normalised
  double fold_min_area_;  // normalised
  double growth_floor_;   // normalised
  double lambda_;         // normalised squared length
};

}  // namespace quadgrasp::segmentation
