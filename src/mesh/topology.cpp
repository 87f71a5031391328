#include "quadgrasp/mesh/topology.hpp"

#include <algorithm>
#include <numeric>
#include <span>
#include <utility>

namespace quadgrasp {
namespace {

struct DirectedEdge {
  int lo, hi;  // undirected key
  int face;
  int local;     // edge k of face: t[k] -> t[(k+1)%3]
  bool forward;  // t[k] == lo
};

// Every face's edges ordered by (lo, hi, face): bucketed by lo (a counting sort, in face
// order), then each bucket (a vertex's edges to higher vertices, a handful) by hi, stably.
// The order of a sort by the three keys, in O(F) instead of O(F log F) over 3F edges.
std::vector<DirectedEdge> sorted_edges(const TriangleMesh& mesh) {
  std::vector<int> start(static_cast<size_t>(mesh.vertex_count()) + 1, 0);
  for (const Eigen::Vector3i& t : mesh.faces)
    for (int k = 0; k < 3; ++k) ++start[static_cast<size_t>(std::min(t[k], t[(k + 1) % 3])) + 1];
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<DirectedEdge> edges(static_cast<size_t>(mesh.face_count()) * 3);
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int f = 0; f < mesh.face_count(); ++f) {
    const Eigen::Vector3i& t = mesh.faces[static_cast<size_t>(f)];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k];
      const int b = t[(k + 1) % 3];
      const int lo = std::min(a, b);
      edges[static_cast<size_t>(next[static_cast<size_t>(lo)]++)] = {lo, std::max(a, b), f, k,
                                                                     a < b};
    }
  }
  for (size_t v = 0; v + 1 < start.size(); ++v) {
    // Insertion sort by hi: stable, so faces stay ascending within equal keys.
    const auto begin = edges.begin() + start[v], end = edges.begin() + start[v + 1];
    for (auto i = begin; i != end; ++i)
      for (auto j = i; j != begin && (j - 1)->hi > j->hi; --j) std::iter_swap(j - 1, j);
  }
  return edges;
}

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int x) {
    while (parent_[static_cast<size_t>(x)] != x) {
      parent_[static_cast<size_t>(x)] =
          parent_[static_cast<size_t>(parent_[static_cast<size_t>(x)])];
      x = parent_[static_cast<size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

// Signed volume of the faces in one component (divergence theorem, origin-independent when
// the component is closed).
double signed_volume(const TriangleMesh& mesh, std::span<const int> faces) {
  double six_volume = 0.0;
  for (int f : faces) {
    const auto [a, b, c] = mesh.corners(f);
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

}  // namespace

Topology compute_topology(const TriangleMesh& mesh) {
  Topology topo;
  const int face_count = mesh.face_count();
  topo.face_neighbors.assign(static_cast<size_t>(face_count),
                             {kNoNeighbor, kNoNeighbor, kNoNeighbor});
  const std::vector<DirectedEdge> edges = sorted_edges(mesh);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const size_t count = j - i;
    const Eigen::Vector2i key(edges[i].lo, edges[i].hi);
    if (count == 1) {
      topo.boundary_edges.push_back(key);
    } else if (count == 2) {
      const DirectedEdge& x = edges[i];
      const DirectedEdge& y = edges[i + 1];
      topo.face_neighbors[static_cast<size_t>(x.face)][static_cast<size_t>(x.local)] = y.face;
      topo.face_neighbors[static_cast<size_t>(y.face)][static_cast<size_t>(y.local)] = x.face;
      if (x.forward == y.forward) ++topo.inconsistent_edges;
    } else {
      topo.nonmanifold_edges.push_back(key);
    }
    i = j;
  }

  UnionFind sets(mesh.vertex_count());
  for (const Eigen::Vector3i& t : mesh.faces) {
    sets.unite(t[0], t[1]);
    sets.unite(t[0], t[2]);
  }
  std::vector<int> component_of_root(static_cast<size_t>(mesh.vertex_count()), -1);
  topo.face_component.resize(static_cast<size_t>(face_count));
  for (int f = 0; f < face_count; ++f) {
    const int root = sets.find(mesh.faces[static_cast<size_t>(f)][0]);
    int& component = component_of_root[static_cast<size_t>(root)];
    if (component < 0) component = topo.component_count++;
    topo.face_component[static_cast<size_t>(f)] = component;
  }
  return topo;
}

Orientation orient_outward(TriangleMesh mesh) {
  Orientation result;
  result.mesh = std::move(mesh);
  TriangleMesh& out = result.mesh;
  const int face_count = out.face_count();
  result.input_topology = compute_topology(out);  // of the mesh as given: before any flip
  const Topology& topo = result.input_topology;

  // Breadth-first over the dual graph: a neighbour that traverses the shared edge in the same
  // direction as an already-fixed face gets flipped.
  std::vector<char> visited(static_cast<size_t>(face_count), 0);
  std::vector<char> flipped(static_cast<size_t>(face_count), 0);
  // Edge-connected patches, each consistently wound: the faces in the order the search
  // reached them (the search's queue itself), patch p being order[patch_start[p],
  // patch_start[p + 1]).
  std::vector<int> order;
  order.reserve(static_cast<size_t>(face_count));
  std::vector<size_t> patch_start;
  for (int seed = 0; seed < face_count; ++seed) {
    if (visited[static_cast<size_t>(seed)]) continue;
    patch_start.push_back(order.size());
    order.push_back(seed);
    visited[static_cast<size_t>(seed)] = 1;
    for (size_t head = patch_start.back(); head < order.size(); ++head) {
      const int f = order[head];
      const Eigen::Vector3i& t = out.faces[static_cast<size_t>(f)];
      for (int k = 0; k < 3; ++k) {
        const int g = topo.face_neighbors[static_cast<size_t>(f)][static_cast<size_t>(k)];
        if (g == kNoNeighbor || visited[static_cast<size_t>(g)]) continue;
        // f (already final) traverses t[k] -> t[k+1]; g must traverse it the other way.
        const int a = t[k];
        const int b = t[(k + 1) % 3];
        const Eigen::Vector3i& s = out.faces[static_cast<size_t>(g)];
        bool same_direction = false;
        for (int m = 0; m < 3; ++m) {
          if (s[m] == a && s[(m + 1) % 3] == b) same_direction = true;
        }
        if (same_direction) {
          std::swap(out.faces[static_cast<size_t>(g)][1], out.faces[static_cast<size_t>(g)][2]);
          flipped[static_cast<size_t>(g)] = 1;
        }
        visited[static_cast<size_t>(g)] = 1;
        order.push_back(g);
      }
    }
  }

  // A closed patch with negative volume is inside-out as a whole.
  std::vector<char> on_boundary(static_cast<size_t>(face_count), 0);
  for (int f = 0; f < face_count; ++f) {
    for (int k = 0; k < 3; ++k) {
      if (topo.face_neighbors[static_cast<size_t>(f)][static_cast<size_t>(k)] == kNoNeighbor)
        on_boundary[static_cast<size_t>(f)] = 1;
    }
  }
  patch_start.push_back(order.size());
  for (size_t p = 0; p + 1 < patch_start.size(); ++p) {
    const std::span<const int> patch(order.data() + patch_start[p],
                                     patch_start[p + 1] - patch_start[p]);
    const bool closed = std::none_of(patch.begin(), patch.end(),
                                     [&](int f) { return on_boundary[static_cast<size_t>(f)]; });
    if (!closed || signed_volume(out, patch) >= 0.0) continue;
    ++result.inverted_components;
    for (int f : patch) {
      std::swap(out.faces[static_cast<size_t>(f)][1], out.faces[static_cast<size_t>(f)][2]);
      flipped[static_cast<size_t>(f)] ^= 1;
    }
  }
  result.flipped_faces = static_cast<int>(std::count(flipped.begin(), flipped.end(), 1));
  return result;
}

}  // namespace quadgrasp
