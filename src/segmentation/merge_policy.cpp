#include "quadgrasp/segmentation/merge_policy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace quadgrasp::segmentation {

MergePolicy::MergePolicy(const SegmentationOptions& options, const FitFrame& frame)
    : options_(options),
      tolerance_(options.tolerance / frame.scale),
      plane_first_(options.plane_first_fraction * tolerance_),
      fold_min_area_(tolerance_ * tolerance_),
      growth_floor_(options.part_growth_floor * tolerance_),
      lambda_(std::pow(options.normal_weight_length / frame.scale, 2)) {}

namespace {

// join_moments(a) + join_moments(b), entry by entry the same sums, written once.
QuadricMoments joined_sum(const ClusterView& a, const ClusterView& b) {
  QuadricMoments m;
  for (int k = 0; k < kPlaneMomentCount; ++k) m.monomial[k] = a.plane[k] + b.plane[k];
  for (size_t k = 0; k < a.higher.monomial.size(); ++k)
    m.monomial[k + kPlaneMomentCount] = a.higher.monomial[k] + b.higher.monomial[k];
  for (size_t k = 0; k < m.normal.size(); ++k)
    m.normal[k] = a.higher.normal[k] + b.higher.normal[k];
  return m;
}

}  // namespace

MergeCost MergePolicy::evaluate(const ClusterView& a, const ClusterView& b) const {
  return evaluate(a, b, plane_mean_squared_distance(a.plane, b.plane));
}

MergeCost MergePolicy::evaluate(const ClusterView& a, const ClusterView& b,
                                double plane_mean_squared_distance) const {
  const double plane_rms = std::sqrt(plane_mean_squared_distance);
  // Two parts facing away from each other on average (the faces of a thin plate) are never
  // one plane, however close their points: they may still be one quadric (an ellipsoid's
  // halves). A refused plane costs more than the tolerance.
  const bool folded = may_fold(a.plane, b.plane) && facing_away(a, b);
  MergeCost plane{folded ? tolerance_ + plane_rms : plane_rms, false};
  if (!folded && plane_rms <= plane_first_) return plane;  // Occam: the plane wins, no solve
  const QuadricFit quadric = fit_quadric(assemble_system(joined_sum(a, b)), lambda_);
  const double rival = folded ? std::numeric_limits<double>::infinity() : plane_rms;
  if (!acceptable(quadric, rival, a, b)) return plane;
  return {quadric.rms(), true};
}

std::optional<MergeCost> MergePolicy::plane_decides(const PlaneMoments& a, const PlaneMoments& b,
                                                    double plane_mean_squared_distance) const {
  if (may_fold(a, b)) return std::nullopt;
  const double plane_rms = std::sqrt(plane_mean_squared_distance);
  if (plane_rms <= plane_first_) return MergeCost{plane_rms, false};
  return std::nullopt;
}

// Folding is refused only where both parts are at least a tolerance-sized patch
// (tolerance^2 of area): a smaller piece has no facing of its own (a sliver flipped by
// noise), and exempting it saves a quadric solve per such pair (the noisy 100k-face
// ellipsoid benchmark: 584 ms without, 380 ms with).
bool MergePolicy::may_fold(const PlaneMoments& a, const PlaneMoments& b) const {
  return options_.refuse_folded_planes && std::min(a[0], b[0]) >= fold_min_area_;
}

// The area-weighted normals of the two clusters point into opposite half-spaces.
bool MergePolicy::facing_away(const ClusterView& a, const ClusterView& b) const {
  const auto& na = a.higher.normal;
  const auto& nb = b.higher.normal;
  return na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2] < 0.0;
}

// The degenerate-quadric gates.
bool MergePolicy::acceptable(const QuadricFit& quadric, double rival_rms, const ClusterView& a,
                             const ClusterView& b) const {
  if (!quadric.solved || quadric.rms() >= rival_rms) return false;
  if (quadric.normal_misfit > options_.max_normal_misfit) return false;
  const double part_limit = options_.part_error_ratio * std::max(tolerance_, quadric.rms());
  // b first: the caller's b is the neighbour, which fails far more often (on the bowl 8,573
  // times against 154), so that a's test is mostly skipped; the outcome is the same.
  for (const ClusterView* part : std::array<const ClusterView*, 2>{&b, &a}) {
    QuadricSystemCache assembled;  // when the caller keeps none
    QuadricSystemCache& own = part->system != nullptr ? *part->system : assembled;
    if (!own.assembled) {
      assemble_system(join_moments(part->plane, part->higher), own.system);
      own.assembled = true;
    }
    const QuadricFit on_part = evaluate_quadric(own.system, quadric.coefficients);
    if (on_part.rms() > part_limit) return false;
    // A part that its own fit approximates closely must stay close: two exact pieces (a
    // bottle's flat and the cylinder arc beside it) do not merge into one loose quadric just
    // because the loose fit is within the tolerance.
    if (on_part.rms() > std::max(options_.part_growth_ratio * part->own_error, growth_floor_))
      return false;
  }
  return !homogeneous_rank_at_most_two(to_quadric(quadric.coefficients), options_.rank_tolerance);
}

}  // namespace quadgrasp::segmentation
