// The clustering driver: greedy pairwise merging over the dual graph (Garland et al. 2001),
// with plane-or-quadric fits from summed moments.
#include "quadgrasp/segmentation/segment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "cluster.hpp"
#include "quadgrasp/segmentation/cluster_graph.hpp"
#include "quadgrasp/segmentation/merge_heap.hpp"

namespace quadgrasp {
namespace segmentation {
namespace {

// Costs closer than this fraction of the tolerance are ties (broken by cluster size, then place).
constexpr double kTieQuantumFraction = 1e-3;
// The heap is compacted when its stale entries outnumber the live candidates this many times
// over (plus a floor, so small meshes never compact).
constexpr long kHeapCompactionFactor = 2;
constexpr long kHeapCompactionFloor = 4096;

// The small per-slot fields together: a candidate's validity check reads one cache line.
struct Slot {
  double error = 0.0;  // normalised RMS error of the cluster's own fit (0 for a face)
  int size = 1;        // faces
  std::uint32_t version = 0;
  int node = 0;  // merge tree node
};

struct ClusterState {
  SplitMoments moments;
  std::vector<Slot> slots;
  bool current(const MergeCandidate& c) const {
    return slots[static_cast<size_t>(c.a)].version == c.version_a &&
           slots[static_cast<size_t>(c.b)].version == c.version_b;
  }
};

// Where a merged cluster lies: its centroid along a fixed generic direction (no symmetry
// axis of a generated mesh), so that ties go the same way whatever the face order.
float place(const PlaneMoments& a, const PlaneMoments& b) {
  constexpr double kX = 0.5773502691896258, kY = 0.3141592653589793, kZ = 0.7536847478;
  const double area = a[0] + b[0];
  if (!(area > 0.0)) return 0.0f;
  return static_cast<float>((kX * (a[1] + b[1]) + kY * (a[2] + b[2]) + kZ * (a[3] + b[3])) / area);
}

class PairEvaluator {
 public:
  PairEvaluator(const ClusterState& state, const FitFrame& frame, const SegmentationOptions& o)
      : state_(state),
        options_(o),
        scale_(frame.scale),
        tolerance_(o.tolerance / frame.scale),
        plane_first_(o.plane_first_fraction * tolerance_),
        fold_min_area_(tolerance_ * tolerance_),
        growth_ratio_(o.part_growth_ratio),
        growth_floor_(o.part_growth_floor * tolerance_),
        lambda_(std::pow(o.normal_weight_length / frame.scale, 2)) {}

  MergeCandidate operator()(int a, int b) const {
    MergeCandidate c;
    c.a = std::min(a, b);
    c.b = std::max(a, b);
    c.version_a = state_.slots[static_cast<size_t>(c.a)].version;
    c.version_b = state_.slots[static_cast<size_t>(c.b)].version;
    c.place = place(state_.moments.plane[static_cast<size_t>(a)],
                    state_.moments.plane[static_cast<size_t>(b)]);
    const double plane_rms =
        std::sqrt(plane_mean_squared_distance(state_.moments.plane[static_cast<size_t>(a)],
                                              state_.moments.plane[static_cast<size_t>(b)]));
    // Two parts facing away from each other on average (the faces of a thin plate) are never
    // one plane, however close their points: they may still be one quadric (an ellipsoid's
    // halves). A refused plane costs more than the tolerance.
    const bool folded = options_.refuse_folded_planes && facing_away(a, b);
    c.set_fit(static_cast<float>((folded ? tolerance_ + plane_rms : plane_rms) * scale_),
              ClusterModel::kPlane);
    if (!folded && plane_rms <= plane_first_) return c;  // Occam: the plane wins, no solve
    const QuadricMoments ma = state_.moments.at(static_cast<size_t>(a));
    const QuadricMoments mb = state_.moments.at(static_cast<size_t>(b));
    const QuadricFit quadric = fit_quadric(assemble_system(ma + mb), lambda_);
    const double rival = folded ? std::numeric_limits<double>::infinity() : plane_rms;
    if (!acceptable(quadric, rival, ma, mb, a, b)) return c;
    c.set_fit(static_cast<float>(quadric.rms() * scale_), ClusterModel::kQuadric);
    return c;
  }

 private:
  // The area-weighted normals of the two clusters point into opposite half-spaces, and both
  // are at least a tolerance-sized patch (tolerance^2 of area): a smaller piece has no facing
  // of its own (a sliver flipped by noise), and exempting it saves a quadric solve per such
  // pair (the noisy 100k-face ellipsoid benchmark: 584 ms without, 380 ms with).
  bool facing_away(int a, int b) const {
    const PlaneMoments& pa = state_.moments.plane[static_cast<size_t>(a)];
    const PlaneMoments& pb = state_.moments.plane[static_cast<size_t>(b)];
    if (std::min(pa[0], pb[0]) < fold_min_area_) return false;
    const auto& na = state_.moments.higher[static_cast<size_t>(a)].normal;
    const auto& nb = state_.moments.higher[static_cast<size_t>(b)].normal;
    return na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2] < 0.0;
  }

  // The degenerate-quadric gates.
  bool acceptable(const QuadricFit& quadric, double plane_rms, const QuadricMoments& ma,
                  const QuadricMoments& mb, int a, int b) const {
    if (!quadric.solved || quadric.rms() >= plane_rms) return false;
    if (quadric.normal_misfit > options_.max_normal_misfit) return false;
    const double part_limit = options_.part_error_ratio * std::max(tolerance_, quadric.rms());
    const std::array<const QuadricMoments*, 2> parts{&ma, &mb};
    const std::array<double, 2> own{state_.slots[static_cast<size_t>(a)].error,
                                    state_.slots[static_cast<size_t>(b)].error};
    for (size_t i = 0; i < parts.size(); ++i) {
      const QuadricFit on_part = evaluate_quadric(assemble_system(*parts[i]), quadric.coefficients);
      if (on_part.rms() > part_limit) return false;
      // A part that its own fit approximates closely must stay close: two exact pieces (a
      // bottle's flat and the cylinder arc beside it) do not merge into one loose quadric just
      // because the loose fit is within the tolerance.
      if (on_part.rms() > std::max(growth_ratio_ * own[i], growth_floor_)) return false;
    }
    return !homogeneous_rank_at_most_two(to_quadric(quadric.coefficients), options_.rank_tolerance);
  }

 private:
  const ClusterState& state_;
  const SegmentationOptions& options_;
  double scale_;
  double tolerance_;      // normalised
  double plane_first_;    // normalised
  double fold_min_area_;  // normalised
  double growth_ratio_;
  double growth_floor_;  // normalised
  double lambda_;
};

}  // namespace

FitFrame fit_frame(const TriangleMesh& mesh) {
  const BoundingBox box = bounding_box(mesh);
  FitFrame frame;
  frame.origin = box.center();
  frame.scale = box.diagonal() > 0.0 ? 0.5 * box.diagonal() : 1.0;
  return frame;
}

void SplitMoments::absorb(std::size_t into, std::size_t from) {
  for (int k = 0; k < kPlaneMomentCount; ++k) plane[into][k] += plane[from][k];
  HigherMoments& h = higher[into];
  const HigherMoments& g = higher[from];
  for (size_t k = 0; k < h.monomial.size(); ++k) h.monomial[k] += g.monomial[k];
  for (size_t k = 0; k < h.normal.size(); ++k) h.normal[k] += g.normal[k];
}

SplitMoments face_moments(const TriangleMesh& mesh, const FitFrame& frame) {
  SplitMoments moments;
  moments.plane.reserve(static_cast<size_t>(mesh.face_count()));  // written once, never zeroed
  moments.higher.reserve(static_cast<size_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    moments.push_back(triangle_moments(frame.to_normalised(a), frame.to_normalised(b),
                                       frame.to_normalised(c), face_normal(mesh, f)));
  }
  return moments;
}

MergeTree cluster_faces(SplitMoments moments, const Topology& topology, const FitFrame& frame,
                        const SegmentationOptions& options) {
  const int face_count = static_cast<int>(moments.size());
  ClusterState state;
  state.moments = std::move(moments);
  state.slots.resize(static_cast<size_t>(face_count));
  for (int f = 0; f < face_count; ++f) state.slots[static_cast<size_t>(f)].node = f;

  ClusterGraph graph(topology);
  const PairEvaluator evaluate(state, frame, options);
  MergeHeap heap(options.tolerance * kTieQuantumFraction);
  heap.reserve(static_cast<size_t>(face_count) * 4);
  for (int f = 0; f < face_count; ++f)
    for (int g : graph.neighbors(f))
      if (g > f) heap.push(evaluate(f, g), 2);

  MergeTree tree;
  tree.leaf_count = face_count;
  tree.merges.reserve(static_cast<size_t>(face_count));
  while (!heap.empty()) {
    const MergeCandidate c = heap.pop();
    if (!state.current(c)) continue;
    Slot& a = state.slots[static_cast<size_t>(c.a)];
    Slot& b = state.slots[static_cast<size_t>(c.b)];
    tree.merges.push_back({a.node, b.node, c.cost(), c.model() == ClusterModel::kQuadric});
    a.node = face_count + static_cast<int>(tree.merges.size()) - 1;
    state.moments.absorb(static_cast<size_t>(c.a), static_cast<size_t>(c.b));
    a.error = c.cost() / frame.scale;
    a.size += b.size;
    ++a.version;
    ++b.version;  // b is absorbed: every entry naming it is stale
    graph.contract(c.a, c.b);
    if (static_cast<long>(heap.size()) >
        kHeapCompactionFactor * graph.edge_count() + kHeapCompactionFloor) {
      heap.compact([&state](const MergeCandidate& e) { return !state.current(e); });
    }
    for (int n : graph.neighbors(c.a))
      heap.push(evaluate(c.a, n), a.size + state.slots[static_cast<size_t>(n)].size);
  }
  return tree;
}

}  // namespace segmentation

int merges_within(const MergeTree& tree, double tolerance) {
  int k = 0;
  while (k < static_cast<int>(tree.merges.size()) &&
         tree.merges[static_cast<size_t>(k)].cost <= tolerance)
    ++k;
  return k;
}

int merges_for_count(const MergeTree& tree, int surface_count) {
  const int wanted = tree.leaf_count - std::max(surface_count, 1);
  return std::clamp(wanted, 0, static_cast<int>(tree.merges.size()));
}

std::vector<int> cut_merge_tree(const MergeTree& tree, int merge_count) {
  const int leaves = tree.leaf_count;
  const int k = std::clamp(merge_count, 0, static_cast<int>(tree.merges.size()));
  std::vector<int> parent(static_cast<size_t>(leaves + k), -1);
  for (int i = 0; i < k; ++i) {
    const Merge& m = tree.merges[static_cast<size_t>(i)];
    parent[static_cast<size_t>(m.left)] = leaves + i;
    parent[static_cast<size_t>(m.right)] = leaves + i;
  }
  // Parents have larger ids than children: resolve roots from the top down.
  std::vector<int> root(parent.size());
  for (int node = leaves + k - 1; node >= 0; --node) {
    const int p = parent[static_cast<size_t>(node)];
    root[static_cast<size_t>(node)] = p < 0 ? node : root[static_cast<size_t>(p)];
  }
  root.resize(static_cast<size_t>(leaves));
  return root;
}

namespace {
void check_inputs(const TriangleMesh& mesh, const Topology& topology,
                  const SegmentationOptions& options) {
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("segmentation tolerance must be a positive length in metres");
  if (!(options.normal_weight_length > 0.0))
    throw std::invalid_argument("segmentation normal weight length must be positive");
  if (topology.face_neighbors.size() != mesh.faces.size())
    throw std::invalid_argument("topology does not belong to the mesh (face counts differ)");
}
}  // namespace

Segmentation segment(const TriangleMesh& mesh, const Topology& topology,
                     const SegmentationOptions& options) {
  check_inputs(mesh, topology, options);
  const segmentation::FitFrame frame = segmentation::fit_frame(mesh);
  MergeTree tree = segmentation::cluster_faces(segmentation::face_moments(mesh, frame), topology,
                                               frame, options);
  const int k = options.surface_count > 0 ? merges_for_count(tree, options.surface_count)
                                          : merges_within(tree, options.tolerance);
  return segmentation::describe_clusters(mesh, topology, frame, std::move(tree), k, options);
}

Segmentation cut_segmentation(const TriangleMesh& mesh, const Topology& topology,
                              const MergeTree& tree, int merge_count,
                              const SegmentationOptions& options) {
  check_inputs(mesh, topology, options);
  if (tree.leaf_count != mesh.face_count())
    throw std::invalid_argument("merge tree does not belong to the mesh (face counts differ)");
  const segmentation::FitFrame frame = segmentation::fit_frame(mesh);
  return segmentation::describe_clusters(mesh, topology, frame, tree, merge_count, options);
}

}  // namespace quadgrasp
