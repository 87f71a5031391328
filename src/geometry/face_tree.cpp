#include "quadgrasp/geometry/face_tree.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace quadgrasp {
namespace {

// A face and its centroid side by side, permuted together: the splits' selection reads
// the centroids in order instead of through the face index (at 1M faces, a cache miss per
// comparison). The comparisons, and so the permutation, are those of sorting face indices.
struct Entry {
  Eigen::Vector3d centroid;
  int face = 0;
};

struct Builder {
  const TriangleMesh& mesh;
  std::vector<Entry> entries;
  std::vector<Eigen::Vector3d> normal;
  std::vector<FaceTree::Node>& nodes;

  void bounds(FaceTree::Node& n, int begin, int end) const {
    n.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    n.hi = -n.lo;
    n.normal_lo = n.lo;
    n.normal_hi = n.hi;
    for (int k = begin; k < end; ++k) {
      const int f = entries[static_cast<size_t>(k)].face;
      for (const Eigen::Vector3d& p : mesh.corners(f)) {
        n.lo = n.lo.cwiseMin(p);
        n.hi = n.hi.cwiseMax(p);
      }
      n.normal_lo = n.normal_lo.cwiseMin(normal[static_cast<size_t>(f)]);
      n.normal_hi = n.normal_hi.cwiseMax(normal[static_cast<size_t>(f)]);
    }
  }

  int depth = 0;  // the deepest node's level (the root's is 0)

  // Fills node `index`, at `level`, with faces[begin, end).
  void build(int index, int begin, int end, int level) {
    depth = std::max(depth, level);
    if (end - begin <= kFaceTreeLeaf) {
      bounds(nodes[static_cast<size_t>(index)], begin, end);
      nodes[static_cast<size_t>(index)].first = begin;
      nodes[static_cast<size_t>(index)].count = end - begin;
      return;
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (int k = begin; k < end; ++k) {
      lo = lo.cwiseMin(entries[static_cast<size_t>(k)].centroid);
      hi = hi.cwiseMax(entries[static_cast<size_t>(k)].centroid);
    }
    Eigen::Index axis = 0;
    (hi - lo).maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    // Ties by face index: the same tree on every platform.
    std::nth_element(entries.begin() + begin, entries.begin() + mid, entries.begin() + end,
                     [axis](const Entry& a, const Entry& b) {
                       const double ca = a.centroid(axis);
                       const double cb = b.centroid(axis);
                       return ca < cb || (ca == cb && a.face < b.face);
                     });
    const int left = static_cast<int>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[static_cast<size_t>(index)].first = left;
    nodes[static_cast<size_t>(index)].count = 0;
    build(left, begin, mid, level + 1);
    build(left + 1, mid, end, level + 1);
    // An inner node's bounds are its children's: each face's corners are read once.
    FaceTree::Node& n = nodes[static_cast<size_t>(index)];
    const FaceTree::Node& l = nodes[static_cast<size_t>(left)];
    const FaceTree::Node& r = nodes[static_cast<size_t>(left + 1)];
    n.lo = l.lo.cwiseMin(r.lo);
    n.hi = l.hi.cwiseMax(r.hi);
    n.normal_lo = l.normal_lo.cwiseMin(r.normal_lo);
    n.normal_hi = l.normal_hi.cwiseMax(r.normal_hi);
  }
};

// Nodes of the tree over n faces (the splits are at the middle, so the count depends on n
// alone): reserving exactly this many keeps the vector from doubling past it (at 1M faces
// about 524k nodes, 54 MB, where a doubled capacity is 104 MB).
std::size_t node_count(int n) {
  if (n <= kFaceTreeLeaf) return 1;
  return 1 + node_count(n / 2) + node_count(n - n / 2);
}

}  // namespace

FaceTree::FaceTree(const TriangleMesh& mesh) {
  const int n = mesh.face_count();
  if (n == 0) return;
  Builder b{mesh, std::vector<Entry>(static_cast<size_t>(n)), {}, nodes_};
  b.normal.resize(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) {
    const auto [p, q, r] = mesh.corners(f);
    b.entries[static_cast<size_t>(f)] = {(p + q + r) / 3.0, f};
    // A degenerate face's normal is unknown: the whole range, so no node is skipped for it.
    const Eigen::Vector3d a = face_area_vector(mesh, f);
    const double length = a.norm();
    b.normal[static_cast<size_t>(f)] =
        length > 0.0 ? Eigen::Vector3d(a / length) : Eigen::Vector3d::Zero();
  }
  nodes_.reserve(node_count(n));
  nodes_.emplace_back();
  b.build(0, 0, n, 0);
  // A search's stack holds at most the depth plus one entries.
  if (b.depth + 1 > kFaceTreeStackSize) throw std::length_error("face tree too deep");
  faces_.resize(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    faces_[static_cast<size_t>(k)] = b.entries[static_cast<size_t>(k)].face;
}

}  // namespace quadgrasp
