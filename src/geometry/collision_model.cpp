#include "quadgrasp/geometry/collision_model.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "quadgrasp/geometry/point_in_mesh.hpp"

namespace quadgrasp {
namespace {

/// m: the cull below keeps faces this close to the box. libccd's GJK, which decides, counts
/// a box touching a face within its tolerance (1e-6, FCL's collision_tolerance) as a
/// collision, so a box resting flush on a face must reach it.
constexpr double kCullMargin = 1e-5;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Cells per box axis at most (a thin pad is cut into at most 4 x 4 near-square cells).
constexpr int kMaxCellsPerAxis = 4;

// Whether a box axis or the face's normal separates the face from the box (box frame: the
// box is [-h, h]; q the face's corners), with kCullMargin to spare. Only a cull: a face that
// passes is tested by FCL.
bool separated_along_box_axes_or_normal(const std::array<Eigen::Vector3d, 3>& q,
                                        const Eigen::Vector3d& half_extents) {
  const Eigen::Vector3d h = half_extents.array() + kCullMargin;
  for (int k = 0; k < 3; ++k) {
    if (q[0][k] > h[k] && q[1][k] > h[k] && q[2][k] > h[k]) return true;
    if (q[0][k] < -h[k] && q[1][k] < -h[k] && q[2][k] < -h[k]) return true;
  }
  const Eigen::Vector3d n = (q[1] - q[0]).cross(q[2] - q[0]);
  const double reach = n.cwiseAbs().dot(h);  // the box's extent along n (Akenine-Moller 2001)
  return std::abs(n.dot(q[0])) > reach + kCullMargin * n.norm();
}

/// m: rounding to spare in the pre-test below (coordinates taken from the box's centre rather
/// than a cell's differ by ~1e-17 m), far below kCullMargin.
constexpr double kPreTestSlack = 1e-9;

// Whether some face's corners, in the box frame (to_box, about centre), overlap the box
// [-h, h] widened by kCullMargin on all three box axes: every face the cull below passes to
// FCL does (it overlaps one of the box's cells so widened). Branch and bound over the face
// tree: a node is skipped when its box misses the oriented box's axis-aligned bounds or, on
// a box axis, the box.
bool some_face_may_meet(const MeshBvh& surface, const Eigen::Vector3d& center,
                        const Eigen::Matrix3d& to_box, const Eigen::Vector3d& half_extents) {
  const Eigen::Vector3d h = half_extents.array() + kCullMargin + kPreTestSlack;
  const Eigen::Matrix3d abs_to_box = to_box.cwiseAbs();
  const Eigen::Vector3d world_reach = abs_to_box.transpose() * h;  // the box's bounds' half sides
  const TriangleMesh& mesh = surface.mesh();
  bool found = false;
  surface.tree().search(
      [&](const FaceTree::Node& node) {
        const Eigen::Vector3d c = 0.5 * (node.lo + node.hi) - center;
        const Eigen::Vector3d r = 0.5 * (node.hi - node.lo);
        if ((c.cwiseAbs() - r - world_reach).maxCoeff() > 0.0) return kInfinity;
        if (((to_box * c).cwiseAbs() - abs_to_box * r - h).maxCoeff() > 0.0) return kInfinity;
        return 0.0;
      },
      [&](int f) {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
        for (const Eigen::Vector3d& p : mesh.corners(f)) {
          const Eigen::Vector3d q = to_box * (p - center);
          lo = lo.cwiseMin(q);
          hi = hi.cwiseMax(q);
        }
        found = found || ((lo.array() <= h.array()).all() && (hi.array() >= -h.array()).all());
        return found ? -kInfinity : 0.0;  // one is enough
      },
      0.0);
  return found;
}

}  // namespace

struct CollisionModel::Impl {
  MeshBvh surface;  // candidate faces by Embree, the inside test by parity
};

CollisionModel build_collision_model(const MeshBvh& surface) {
  auto impl = std::make_shared<CollisionModel::Impl>();
  impl->surface = surface;
  return CollisionModel(std::move(impl));
}

CollisionModel build_collision_model(const TriangleMesh& mesh) {
  return build_collision_model(build_mesh_bvh(mesh));
}

bool box_intersects_solid(const CollisionModel& model, const Eigen::Isometry3d& pose,
                          const Eigen::Vector3d& half_extents) {
  if (model.empty()) return false;
  const MeshBvh& surface = model.impl().surface;
  const TriangleMesh& mesh = surface.mesh();
  const fcl::Boxd box(2.0 * half_extents);
  fcl::Transform3d box_pose = fcl::Transform3d::Identity();
  box_pose.linear() = pose.linear();
  box_pose.translation() = pose.translation();
  const fcl::Transform3d mesh_pose = fcl::Transform3d::Identity();
  // FCL's own narrow phase for a shape against a mesh triangle, with the solver fcl::collide
  // uses by default (libccd's GJK): the same test at the same inputs as FCL's mesh-shape
  // traversal, without FCL's hierarchy, whose OBB fitting cost more than all the queries.
  const fcl::detail::GJKSolver_libccd<double> solver;
  const Eigen::Matrix3d to_box = pose.linear().transpose();
  // No face near the box: the cells' cull would pass none to FCL.
  if (!some_face_may_meet(surface, pose.translation(), to_box, half_extents))
    return point_in_mesh(surface, pose.translation());
  // The box is tiled by near-cubic cells, each found faces by the sphere around it (a long
  // box's own sphere would take in much more of the surface beside it). A face that meets
  // the box meets some cell, whose sphere holds it and whose cull keeps it.
  const double shortest = std::max(half_extents.minCoeff(), kCullMargin);
  Eigen::Vector3i cells;
  for (int k = 0; k < 3; ++k)
    cells[k] =
        std::clamp(static_cast<int>(std::lround(half_extents[k] / shortest)), 1, kMaxCellsPerAxis);
  const Eigen::Vector3d cell_half = half_extents.cwiseQuotient(cells.cast<double>());
  bool hit = false;
  for (int i = 0; i < cells.x() && !hit; ++i) {
    for (int j = 0; j < cells.y() && !hit; ++j) {
      for (int k = 0; k < cells.z() && !hit; ++k) {
        const Eigen::Vector3d offset =  // the cell's centre, box frame
            (2.0 * Eigen::Vector3d(i, j, k) + Eigen::Vector3d::Ones() - cells.cast<double>())
                .cwiseProduct(cell_half);
        const Eigen::Vector3d center = pose * offset;
        surface.visit_near(center, cell_half.norm() + kCullMargin, [&](int f, double radius) {
          if (hit) return 0.0;
          const std::array<Eigen::Vector3d, 3> p = mesh.corners(f);
          std::array<Eigen::Vector3d, 3> q;
          for (size_t c = 0; c < 3; ++c) q[c] = to_box * (p[c] - center);
          if (separated_along_box_axes_or_normal(q, cell_half)) return radius;
          hit = solver.shapeTriangleIntersect(box, box_pose, p[0], p[1], p[2], mesh_pose, nullptr,
                                              nullptr, nullptr);
          return hit ? 0.0 : radius;
        });
      }
    }
  }
  if (hit) return true;
  return point_in_mesh(surface, pose.translation());
}

}  // namespace quadgrasp
