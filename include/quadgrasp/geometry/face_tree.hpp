// A bounding-box tree over a mesh's faces for branch-and-bound queries the caller bounds
// itself: a node is skipped when the caller's lower bound over its box exceeds the caller's
// current cutoff (the pads' first touch, candidates/pad_gap.hpp: the depth along the closing
// direction; the faces under a turned prism: its own separating axes). Embree's BVH
// (mesh_bvh.hpp) culls only by rays and balls; this tree lets a query test the boxes itself,
// in double precision, and take the nearer child first.
//
// Input: a mesh (metres). Built by median splits of the faces' centroids along the longest
// axis of their bounds, at most kFaceTreeLeaf faces a leaf; node boxes are the exact (double)
// bounds of their faces' corners. Immutable after construction; queries are thread-safe.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

/// Faces per leaf at most.
inline constexpr int kFaceTreeLeaf = 4;
/// Entries a search's stack holds at most: one pending child per level below the root and
/// the next node, so the tree's depth plus one; a median-split tree of 4-face leaves is 29
/// levels deep for 2^31 faces (the constructor checks the depth).
inline constexpr int kFaceTreeStackSize = 64;

class FaceTree {
 public:
  struct Node {
    Eigen::Vector3d lo, hi;  ///< m, the bounds of the faces' corners
    /// The bounds of the faces' unit normals (a query for faces turned toward a direction d
    /// skips the node when even the least n . d over this box is positive).
    Eigen::Vector3d normal_lo, normal_hi;
    int first = 0;  ///< leaf: first index into faces(); inner: the left child
    int count = 0;  ///< leaf: number of faces; inner: 0 (right child = left + 1)
  };

  FaceTree() = default;
  explicit FaceTree(const TriangleMesh& mesh);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<int>& faces() const { return faces_; }

  /// Branch and bound: bound(node) is a lower bound of the caller's key over a node's faces
  /// (+inf: nothing there); visit(face) sees each face of every leaf whose bound is at most the
  /// cutoff and returns the new cutoff (never larger). Children are taken lower bound first.
  template <class Bound, class Visit>
  void search(Bound&& bound, Visit&& visit, double cutoff) const {
    if (nodes_.empty()) return;
    // node, its bound; a fixed array (no allocation per search), never overrun (see
    // kFaceTreeStackSize)
    struct Entry {
      int index;
      double key;
    };
    std::array<Entry, kFaceTreeStackSize> stack;  // left uninitialised: written before read
    size_t size = 0;
    stack[size++] = {0, bound(nodes_[0])};
    while (size > 0) {
      const auto [index, key] = stack[--size];
      if (!(key <= cutoff) || !(key < std::numeric_limits<double>::infinity())) continue;
      const Node& n = nodes_[static_cast<size_t>(index)];
      if (n.count > 0) {
        for (int k = n.first; k < n.first + n.count; ++k)
          cutoff = visit(faces_[static_cast<size_t>(k)]);
        continue;
      }
      const Node& l = nodes_[static_cast<size_t>(n.first)];
      const Node& r = nodes_[static_cast<size_t>(n.first + 1)];
      const double kl = bound(l), kr = bound(r);
      // The lower bound is popped first; +inf is nothing to visit.
      if (kl <= kr) {
        if (kr < std::numeric_limits<double>::infinity()) stack[size++] = {n.first + 1, kr};
        if (kl < std::numeric_limits<double>::infinity()) stack[size++] = {n.first, kl};
      } else {
        if (kl < std::numeric_limits<double>::infinity()) stack[size++] = {n.first, kl};
        if (kr < std::numeric_limits<double>::infinity()) stack[size++] = {n.first + 1, kr};
      }
    }
  }

 private:
  std::vector<Node> nodes_;  // root first
  std::vector<int> faces_;   // the leaves' faces, leaf by leaf
};

}  // namespace quadgrasp
