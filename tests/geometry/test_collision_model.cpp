// box_intersects_solid against FCL's own mesh-box collision (a BVHModel<OBBRSS> of the same
// faces, fcl::collide with its default solver) plus the inside test, on random boxes around
// a concave revolved can: the two must agree box for box.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <gtest/gtest.h>

#include <random>

#include "quadgrasp/geometry/collision_model.hpp"
#include "quadgrasp/geometry/point_in_mesh.hpp"
#include "revolved.hpp"

using namespace quadgrasp;

namespace {

bool reference_intersects(const fcl::CollisionObjectd& mesh_object, const MeshBvh& bvh,
                          const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) {
  const auto box = std::make_shared<fcl::Boxd>(2.0 * half);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = pose.linear();
  tf.translation() = pose.translation();
  const fcl::CollisionObjectd box_object(box, tf);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&mesh_object, &box_object, request, result);
  return result.isCollision() || point_in_mesh(bvh, pose.translation());
}

}  // namespace

TEST(CollisionModel, AgreesWithFclBvhCollisionOnRandomBoxes) {
  // 84 mm can with 3 mm rims around lids recessed 3 mm: boxes that touch rims, lids, walls.
  const TriangleMesh can = quadgrasp::testing::make_recessed_can(0.084, 0.034, 0.003, 0.003);
  const MeshBvh bvh = build_mesh_bvh(can);
  const CollisionModel model = build_collision_model(bvh);

  auto fcl_mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(can.vertices.begin(), can.vertices.end());
  std::vector<fcl::Triangle> triangles;
  for (const Eigen::Vector3i& t : can.faces)
    triangles.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]),
                           static_cast<size_t>(t[2]));
  fcl_mesh->beginModel();
  fcl_mesh->addSubModel(vertices, triangles);
  fcl_mesh->endModel();
  const fcl::CollisionObjectd mesh_object(fcl_mesh);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> position(-0.06, 0.06), size(0.0005, 0.03);
  int hits = 0, misses = 0;
  constexpr int kBoxes = 3000;
  for (int i = 0; i < kBoxes; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(position(rng), position(rng), 0.017 + 0.5 * position(rng));
    const Eigen::Vector3d half(size(rng), size(rng), size(rng));
    const bool expected = reference_intersects(mesh_object, bvh, pose, half);
    EXPECT_EQ(box_intersects_solid(model, pose, half), expected) << "box " << i;
    (expected ? hits : misses)++;
  }
  // Boxes lying flush on the rim's top (z = 34 mm) and on a recessed lid (z = 31 mm): touching
  // counts as a collision for FCL's GJK, and must here too.
  for (double top : {0.034, 0.031}) {
    for (int i = 0; i < 200; ++i) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      const Eigen::Vector3d half(size(rng), size(rng), size(rng));
      pose.linear() = Eigen::AngleAxisd(position(rng) * 50.0, Eigen::Vector3d::UnitZ()).matrix();
      pose.translation() = Eigen::Vector3d(position(rng), position(rng), top + half.z());
      const bool expected = reference_intersects(mesh_object, bvh, pose, half);
      EXPECT_EQ(box_intersects_solid(model, pose, half), expected) << "flush box " << i;
    }
  }
  // Both outcomes are well represented, so agreement is not trivial.
  EXPECT_GT(hits, kBoxes / 10);
  EXPECT_GT(misses, kBoxes / 10);
}
