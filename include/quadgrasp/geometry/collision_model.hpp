// Does a box meet a solid mesh? FCL (Pan, Chitta, Manocha, "FCL: A general purpose library
// for collision and proximity queries", ICRA 2012) over a BVHModel<OBBRSS> of the faces finds
// a box crossing a face; a box entirely inside a closed mesh crosses none and is found by
// point_in_mesh (its centre).
//
// Input: the mesh's BVH (mesh_bvh.hpp; the mesh, metres, object frame, is shared, not copied),
// a box pose in the object frame and its half extents (m). Output: true when they intersect.
// Closed meshes only for boxes inside (see point_in_mesh.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "quadgrasp/geometry/mesh_bvh.hpp"

namespace quadgrasp {

/// The object as FCL sees it, built once per mesh. Immutable; cheap to copy (shared).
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

/// Builds FCL's hierarchy of the BVH's mesh and keeps the BVH for the inside test.
CollisionModel build_collision_model(const MeshBvh& surface);
/// The same from a mesh (copied once into the BVH).
CollisionModel build_collision_model(const TriangleMesh& mesh);

/// Whether the box (pose: box frame to object frame; half extents, m) meets the solid.
bool box_intersects_solid(const CollisionModel& object, const Eigen::Isometry3d& pose,
                          const Eigen::Vector3d& half_extents);

}  // namespace quadgrasp
