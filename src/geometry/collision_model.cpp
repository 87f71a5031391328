#include "quadgrasp/geometry/collision_model.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <vector>

#include "quadgrasp/geometry/point_in_mesh.hpp"

namespace quadgrasp {

struct CollisionModel::Impl {
  MeshBvh surface;  // for the inside test
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
  // Built once: constructing an fcl::CollisionObject recomputes the BVH's AABB over all
  // vertices, which would dominate every query.
  std::shared_ptr<const fcl::CollisionObjectd> object;
};

CollisionModel build_collision_model(const MeshBvh& surface) {
  auto impl = std::make_shared<CollisionModel::Impl>();
  impl->surface = surface;
  const TriangleMesh& mesh = surface.mesh();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.faces.size());
  for (const Eigen::Vector3i& t : mesh.faces) {
    triangles.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]),
                           static_cast<size_t>(t[2]));
  }
  impl->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  impl->bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  impl->bvh->addSubModel(vertices, triangles);
  impl->bvh->endModel();
  impl->object = std::make_shared<const fcl::CollisionObjectd>(impl->bvh);
  return CollisionModel(std::move(impl));
}

CollisionModel build_collision_model(const TriangleMesh& mesh) {
  return build_collision_model(build_mesh_bvh(mesh));
}

bool box_intersects_solid(const CollisionModel& model, const Eigen::Isometry3d& pose,
                          const Eigen::Vector3d& half_extents) {
  if (model.empty()) return false;
  const CollisionModel::Impl& object = model.impl();
  const auto box = std::make_shared<fcl::Boxd>(2.0 * half_extents);
  fcl::Transform3d box_pose = fcl::Transform3d::Identity();
  box_pose.linear() = pose.linear();
  box_pose.translation() = pose.translation();
  const fcl::CollisionObjectd box_geom(box, box_pose);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(object.object.get(), &box_geom, request, result);
  if (result.isCollision()) return true;
  return point_in_mesh(object.surface, pose.translation());
}

}  // namespace quadgrasp
