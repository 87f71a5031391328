// Does a box meet a solid mesh? The faces near the box come from the mesh's face tree
// (face_tree.hpp, kept by the BVH of mesh_bvh.hpp), a cheap separating-axis cull drops those
// clearly apart, and FCL's narrow
// phase (Pan, Chitta, Manocha, "FCL: A general purpose library for collision and proximity
// queries", ICRA 2012: libccd's GJK, the test fcl::collide runs at a mesh's leaves) decides
// for the rest. FCL's own hierarchy (BVHModel<OBBRSS>) gave the same answers but its build was
// a quarter of a 16k-face plan and 0.5 GB at 1M faces. A box entirely inside a closed mesh
// crosses no face and is found by point_in_mesh (its centre).
//
// Input: the mesh's BVH (the mesh, metres, object frame, is shared, not copied), a box pose
// in the object frame and its half extents (m). Output: true when they intersect (touching
// within libccd's tolerance counts). Closed meshes only for boxes inside (point_in_mesh.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "quadgrasp/geometry/mesh_bvh.hpp"

namespace quadgrasp {

/// The object for box queries, built once per mesh. Immutable; cheap to copy (shared).
class CollisionModel {
 public:
  struct Impl;
  /// The model of no object: no box meets it.
  CollisionModel() = default;
  explicit CollisionModel(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }
  bool empty() const { return !impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Keeps the BVH (shared) for the queries: no hierarchy of its own to build.
CollisionModel build_collision_model(const MeshBvh& surface);
/// The same from a mesh (copied once into the BVH).
CollisionModel build_collision_model(const TriangleMesh& mesh);

/// Whether the box (pose: box frame to object frame; half extents, m) meets the solid.
bool box_intersects_solid(const CollisionModel& object, const Eigen::Isometry3d& pose,
                          const Eigen::Vector3d& half_extents);

}  // namespace quadgrasp
