// The clustering driver: greedy pairwise merging over the dual graph (Garland et al. 2001),
// with plane-or-quadric fits from summed moments.
#include "quadgrasp/segmentation/segment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>

#include "cluster.hpp"
#include "quadgrasp/segmentation/cluster_graph.hpp"
#include "quadgrasp/segmentation/merge_heap.hpp"
#include "quadgrasp/segmentation/merge_policy.hpp"

namespace quadgrasp {
namespace segmentation {
namespace {

// Costs closer than this fraction of the tolerance are ties (broken by cluster size, then place).
constexpr double kTieQuantumFraction = 1e-3;
// The heap is compacted when its stale entries outnumber the live candidates this many times
// over (plus a floor, so small meshes never compact).
constexpr long kHeapCompactionFactor = 2;
constexpr long kHeapCompactionFloor = 4096;
// Slot::higher's codes below the pool's entries.
constexpr int kSingleFace = -1;
constexpr int kPairFirst = -2;

// The per-slot fields a merge reads. The versions (which every popped entry's validity check
// and every compaction reads) and the sizes (every pushed candidate's tie-break) are arrays
// of their own, 4 bytes a slot, mostly cached.
struct Slot {
  double error = 0.0;  // normalised RMS error of the cluster's own fit (0 for a face)
  int node = 0;        // merge tree node
  // Where the cluster's higher moments are: kSingleFace; kPairFirst - g for the pair of this
  // slot's face and face g; otherwise the entry in the pool.
  int higher = kSingleFace;
};

void add_to(HigherMoments& h, const HigherMoments& g) {
  for (size_t k = 0; k < h.monomial.size(); ++k) h.monomial[k] += g.monomial[k];
  for (size_t k = 0; k < h.normal.size(); ++k) h.normal[k] += g.normal[k];
}

// add_to(h, higher_part(m)) without the copy.
void add_higher_part(HigherMoments& h, const QuadricMoments& m) {
  for (size_t k = 0; k < h.monomial.size(); ++k) h.monomial[k] += m.monomial[k + kPlaneMomentCount];
  for (size_t k = 0; k < h.normal.size(); ++k) h.normal[k] += m.normal[k];
}

// The clusters' moments: the degree <= 2 part of every slot; the rest, in a pool whose
// entries are reused as clusters are absorbed, only of the clusters whose higher moments were
// asked for (the policy asks when the plane test does not decide) or that have three faces or
// more. A single face's are computed from the mesh when first asked for, a pair's as the sum
// of its two faces'. Storing them for every face was a third of the segmentation's memory
// (296 bytes a face); on a smooth mesh most faces are never asked for. The numbers are those
// of summing stored face moments: a merge adds the same two operands either way.
struct ClusterState {
  const TriangleMesh& mesh;
  const FitFrame& frame;
  PlaneMomentArray plane;
  std::vector<HigherMoments, LargeBufferAllocator<HigherMoments>> higher_pool;
  std::vector<int> free_entries;  // of higher_pool
  std::vector<Slot> slots;
  std::vector<std::uint32_t> versions;  // of the slots: a merge changes both of its slots'
  std::vector<int> sizes;               // of the slots' clusters, faces

  bool current(const MergeCandidate& c) const {
    return versions[static_cast<size_t>(c.a)] == c.version_a &&
           versions[static_cast<size_t>(c.b)] == c.version_b;
  }
  HigherMoments face_higher(int f) const { return higher_part(face_moment(mesh, frame, f)); }
  // The higher moments of slot s, stored or not.
  HigherMoments higher_value(int s) const {
    const int at = slots[static_cast<size_t>(s)].higher;
    if (at >= 0) return higher_pool[static_cast<size_t>(at)];
    HigherMoments h = face_higher(s);
    if (at != kSingleFace) add_to(h, face_higher(kPairFirst - at));
    return h;
  }
  // A pool entry holding the higher moments of slot s, not stored yet: a face's, or a pair's
  // (the first face's plus the second's), written in the entry rather than copied there. The
  // pool never moves: it is reserved for one entry a slot.
  int store(int s) {
    int entry = 0;
    if (free_entries.empty()) {
      entry = static_cast<int>(higher_pool.size());
      higher_pool.emplace_back();
    } else {
      entry = free_entries.back();
      free_entries.pop_back();
    }
    HigherMoments& h = higher_pool[static_cast<size_t>(entry)];
    const QuadricMoments m = face_moment(mesh, frame, s);
    std::copy(m.monomial.begin() + kPlaneMomentCount, m.monomial.end(), h.monomial.begin());
    h.normal = m.normal;
    const int at = slots[static_cast<size_t>(s)].higher;
    if (at != kSingleFace) add_higher_part(h, face_moment(mesh, frame, kPairFirst - at));
    return entry;
  }
  // The higher moments of slot s, stored from now on (the policy may ask again).
  const HigherMoments& higher(int s) {
    Slot& slot = slots[static_cast<size_t>(s)];
    if (slot.higher < 0) slot.higher = store(s);
    return higher_pool[static_cast<size_t>(slot.higher)];
  }
  // Slot `into` takes the sum of both (a merge is `a += b`); `from` is absorbed.
  void absorb(int into, int from) {
    PlaneMoments& p = plane[static_cast<size_t>(into)];
    const PlaneMoments& q = plane[static_cast<size_t>(from)];
    for (int k = 0; k < kPlaneMomentCount; ++k) p[k] += q[k];
    Slot& kept = slots[static_cast<size_t>(into)];
    Slot& absorbed = slots[static_cast<size_t>(from)];
    if (kept.higher == kSingleFace && absorbed.higher == kSingleFace) {
      kept.higher = kPairFirst - from;
      return;
    }
    if (kept.higher < 0) kept.higher = store(into);
    HigherMoments& sum = higher_pool[static_cast<size_t>(kept.higher)];
    if (absorbed.higher >= 0) {
      // Added where it is stored, not copied (the pool never moves; the entry is freed after).
      add_to(sum, higher_pool[static_cast<size_t>(absorbed.higher)]);
      free_entries.push_back(absorbed.higher);
    } else if (absorbed.higher == kSingleFace) {
      add_higher_part(sum, face_moment(mesh, frame, from));
    } else {
      add_to(sum, higher_value(from));  // a pair: its own sum first
    }
    absorbed.higher = kSingleFace;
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

// A candidate merge of slots a and b: the policy's cost and model, the heap's bookkeeping.
// plane_msd: plane_mean_squared_distance of the two.
// a_system: where a's own fitting system is kept across its candidates (a does not change).
MergeCandidate candidate(ClusterState& state, const MergePolicy& policy, double scale, int a, int b,
                         double plane_msd, QuadricSystemCache& a_system) {
  MergeCandidate c;
  c.a = std::min(a, b);
  c.b = std::max(a, b);
  c.version_a = state.versions[static_cast<size_t>(c.a)];
  c.version_b = state.versions[static_cast<size_t>(c.b)];
  const auto ia = static_cast<size_t>(a), ib = static_cast<size_t>(b);
  const PlaneMoments& pa = state.plane[ia];
  const PlaneMoments& pb = state.plane[ib];
  c.place = place(pa, pb);
  MergeCost cost;
  if (const std::optional<MergeCost> decided = policy.plane_decides(pa, pb, plane_msd)) {
    cost = *decided;
  } else {
    cost = policy.evaluate({pa, state.higher(a), state.slots[ia].error, &a_system},
                           {pb, state.higher(b), state.slots[ib].error}, plane_msd);
  }
  c.set_fit(static_cast<float>(cost.cost * scale),
            cost.quadric ? ClusterModel::kQuadric : ClusterModel::kPlane);
  return c;
}

// Pushes the candidate merges of slot a with each slot of others (the heap's tie-break size
// from merged_size(other)), their plane tests two at a time (fit.hpp).
template <typename MergedSize>
void push_candidates(ClusterState& state, const MergePolicy& policy, double scale, int a,
                     std::span<const int> others, MergedSize merged_size, MergeHeap& heap) {
  const PlaneMoments& pa = state.plane[static_cast<size_t>(a)];
  auto plane = [&state](int slot) -> const PlaneMoments& {
    return state.plane[static_cast<size_t>(slot)];
  };
  QuadricSystemCache a_system;  // assembled by the first quadric test that needs it
  size_t i = 0;
  for (; i + 1 < others.size(); i += 2) {
    const int b0 = others[i], b1 = others[i + 1];
    const std::array<double, 2> msd = plane_mean_squared_distances(pa, plane(b0), plane(b1));
    heap.push(candidate(state, policy, scale, a, b0, msd[0], a_system), merged_size(b0));
    heap.push(candidate(state, policy, scale, a, b1, msd[1], a_system), merged_size(b1));
  }
  if (i < others.size()) {
    const int b = others[i];
    heap.push(
        candidate(state, policy, scale, a, b, plane_mean_squared_distance(pa, plane(b)), a_system),
        merged_size(b));
  }
}

}  // namespace

FitFrame fit_frame(const TriangleMesh& mesh) {
  const BoundingBox box = bounding_box(mesh);
  FitFrame frame;
  frame.origin = box.center();
  frame.scale = box.diagonal() > 0.0 ? 0.5 * box.diagonal() : 1.0;
  return frame;
}

QuadricMoments face_moment(const TriangleMesh& mesh, const FitFrame& frame, int f) {
  const auto [a, b, c] = mesh.corners(f);
  return triangle_moments(frame.to_normalised(a), frame.to_normalised(b), frame.to_normalised(c),
                          face_normal(mesh, f));
}

PlaneMomentArray face_plane_moments(const TriangleMesh& mesh, const FitFrame& frame) {
  PlaneMomentArray plane;
  plane.reserve(static_cast<size_t>(mesh.face_count()));  // written once, never zeroed
  for (int f = 0; f < mesh.face_count(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    plane.push_back(triangle_plane_moments(frame.to_normalised(a), frame.to_normalised(b),
                                           frame.to_normalised(c)));
  }
  return plane;
}

MergeTree cluster_faces(const TriangleMesh& mesh, PlaneMomentArray face_planes,
                        const Topology& topology, const FitFrame& frame,
                        const SegmentationOptions& options) {
  const int face_count = static_cast<int>(face_planes.size());
  ClusterState state{mesh, frame, std::move(face_planes), {}, {}, {}, {}, {}};
  // One entry a live cluster at most (reserved address space; only the entries used are
  // touched), so the pool never moves while the policy holds two of them.
  state.higher_pool.reserve(static_cast<size_t>(face_count) + 1);
  state.slots.resize(static_cast<size_t>(face_count));
  state.versions.resize(static_cast<size_t>(face_count));
  state.sizes.assign(static_cast<size_t>(face_count), 1);
  for (int f = 0; f < face_count; ++f) state.slots[static_cast<size_t>(f)].node = f;

  ClusterGraph graph(topology);
  const MergePolicy policy(options, frame);
  MergeHeap heap(options.tolerance * kTieQuantumFraction);
  heap.reserve(static_cast<size_t>(face_count) * 4);
  for (int f = 0; f < face_count; ++f) {
    const ClusterGraph::NeighborList& n = graph.neighbors(f);
    const auto later = std::upper_bound(n.begin(), n.end(), f);  // each edge once
    push_candidates(
        state, policy, frame.scale, f,
        std::span<const int>(n.data() + (later - n.begin()), static_cast<size_t>(n.end() - later)),
        [](int) { return 2; }, heap);
  }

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
    state.absorb(c.a, c.b);
    a.error = c.cost() / frame.scale;
    state.sizes[static_cast<size_t>(c.a)] += state.sizes[static_cast<size_t>(c.b)];
    ++state.versions[static_cast<size_t>(c.a)];
    ++state.versions[static_cast<size_t>(c.b)];  // b is absorbed: every entry naming it is stale
    graph.contract(c.a, c.b);
    if (static_cast<long>(heap.size()) >
        kHeapCompactionFactor * graph.edge_count() + kHeapCompactionFloor) {
      heap.compact([&state](const MergeCandidate& e) { return !state.current(e); });
    }
    const ClusterGraph::NeighborList& n = graph.neighbors(c.a);
    push_candidates(
        state, policy, frame.scale, c.a, std::span<const int>(n.data(), n.size()),
        [&](int other) {
          return state.sizes[static_cast<size_t>(c.a)] + state.sizes[static_cast<size_t>(other)];
        },
        heap);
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
  MergeTree tree = segmentation::cluster_faces(mesh, segmentation::face_plane_moments(mesh, frame),
                                               topology, frame, options);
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
