// A bounding-volume hierarchy over a triangle mesh's faces, for the ray and closest-point
// queries of this folder (line_hits.hpp, ray_mesh.hpp, closest_point_mesh.hpp,
// point_in_mesh.hpp).
//
// The hierarchy is Embree 3's (Wald et al., "Embree: A Kernel Framework for Efficient CPU Ray
// Tracing", ACM TOG 33(4), 2014), built over the faces as user primitives: Embree only culls,
// by single-precision boxes widened by kBvhBoxPadding of the mesh's size, and every face it
// cannot exclude is tested in double precision by this folder's own routines. So a query's
// result is the same as a loop over every face, and deterministic: it does not depend on the
// order in which Embree visits faces (each query breaks ties by face index).
//
// Input: a mesh (metres, object frame). The BVH shares the mesh (no copy when given a
// shared_ptr), is immutable after construction and cheap to copy. Queries are thread-safe.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>

#include "quadgrasp/geometry/face_tree.hpp"
#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

/// Boxes are widened by this fraction of the mesh's bounding-box diagonal (plus the same in
/// absolute metres), far above single-precision rounding (~1e-7 relative), so that Embree's
/// float culling never drops a face the double-precision test would hit.
inline constexpr double kBvhBoxPadding = 1e-5;

class MeshBvh {
 public:
  struct Impl;
  explicit MeshBvh(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  /// The BVH of an empty mesh (every query finds nothing).
  MeshBvh();

  const TriangleMesh& mesh() const;
  const BoundingBox& bounds() const;
  /// The same faces in a double-precision box tree (face_tree.hpp), for branch-and-bound
  /// queries that test the boxes themselves.
  const FaceTree& tree() const;

  /// Calls visit(face, t_max) for every face whose box the segment origin + t direction,
  /// t in [t_min, t_max], may cross (a superset of the faces it hits; infinite bounds allowed:
  /// a line). visit returns the new t_max: its argument unchanged to see every face, smaller
  /// to skip faces farther along. direction need not be unit; t is in its units.
  void visit_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min,
                 double t_max, const std::function<double(int face, double t_max)>& visit) const;

  /// Calls visit(face, radius) for every face whose box may lie within `radius` (m, may be
  /// infinite) of point: a superset of the faces within it. visit returns the new radius
  /// (never larger; faces at exactly that distance are still visited).
  void visit_near(const Eigen::Vector3d& point, double radius,
                  const std::function<double(int face, double radius)>& visit) const;

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Builds the BVH over every face of the mesh (shared, not copied). Throws std::runtime_error
/// when Embree cannot be initialised.
MeshBvh build_mesh_bvh(std::shared_ptr<const TriangleMesh> mesh);
/// The same over a copy of the mesh.
MeshBvh build_mesh_bvh(const TriangleMesh& mesh);

}  // namespace quadgrasp
