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

/// m: rounding to spare in the tests below against the whole box (coordinates taken from the
/// box's centre rather than a cell's differ by ~1e-17 m), far below kCullMargin.
constexpr double kPreTestSlack = 1e-9;

}  // namespace

struct CollisionModel::Impl {
  MeshBvh surface;  // candidate faces by its box tree, the inside test by parity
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
  const Eigen::Vector3d& center = pose.translation();
  // The box is tiled by near-cubic cells, each a cull of its own: a face goes to FCL when some
  // cell's separating-axis test (box axes and the face's normal) does not drop it. Every face
  // within kCullMargin of the box does (the box's point nearest it lies in some cell); the
  // faces it adds to those are farther, and FCL does not count them as touching (libccd's
  // tolerance is 1e-6 m). So the answer is FCL's over the faces near the box, as it was with
  // Embree's ball query per cell (whose faces beyond the margin depended on its hierarchy).
  const double shortest = std::max(half_extents.minCoeff(), kCullMargin);
  Eigen::Vector3i cells;
  for (int k = 0; k < 3; ++k)
    cells[k] =
        std::clamp(static_cast<int>(std::lround(half_extents[k] / shortest)), 1, kMaxCellsPerAxis);
  const Eigen::Vector3d cell_half = half_extents.cwiseQuotient(cells.cast<double>());
  // Each cell's centre in the box frame (per axis) and the object frame.
  std::array<std::array<double, kMaxCellsPerAxis>, 3> cell_offset{};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < cells[k]; ++i)
      cell_offset[static_cast<size_t>(k)][static_cast<size_t>(i)] =
          (2.0 * i + 1.0 - cells[k]) * cell_half[k];
  // The object-frame centres only once a face comes near the box (most boxes meet none).
  std::array<Eigen::Vector3d, kMaxCellsPerAxis * kMaxCellsPerAxis * kMaxCellsPerAxis> cell_center;
  bool centers_ready = false;
  const auto prepare_centers = [&] {
    for (int i = 0; i < cells.x(); ++i)
      for (int j = 0; j < cells.y(); ++j)
        for (int k = 0; k < cells.z(); ++k)
          cell_center[static_cast<size_t>((i * kMaxCellsPerAxis + j) * kMaxCellsPerAxis + k)] =
              pose * Eigen::Vector3d(cell_offset[0][static_cast<size_t>(i)],
                                     cell_offset[1][static_cast<size_t>(j)],
                                     cell_offset[2][static_cast<size_t>(k)]);
    centers_ready = true;
  };
  // Branch and bound over the face tree for the faces whose corners, in the box frame, overlap
  // the box widened by kCullMargin on all three box axes (every face a cell's test keeps
  // does): a node is skipped when its box misses the oriented box's axis-aligned bounds or,
  // on a box axis, the box.
  const Eigen::Vector3d h = half_extents.array() + kCullMargin + kPreTestSlack;
  const Eigen::Matrix3d abs_to_box = to_box.cwiseAbs();
  const Eigen::Vector3d world_reach = abs_to_box.transpose() * h;  // the box's bounds' half sides
  const Eigen::Vector3d world_lo = center - world_reach, world_hi = center + world_reach;
  const Eigen::Vector3d reach = cell_half.array() + kCullMargin + kPreTestSlack;
  bool hit = false;
  surface.tree().search(
      [&](const FaceTree::Node& node) {
        // The node's box against the widened box's bounds. Its rounding (~1e-17 m) only
        // decides for faces at the border of those bounds, beyond kCullMargin of the box:
        // faces FCL does not count as touching (see below).
        if ((node.lo.array() > world_hi.array()).any() ||
            (node.hi.array() < world_lo.array()).any())
          return kInfinity;
        const Eigen::Vector3d c = 0.5 * (node.lo + node.hi) - center;
        const Eigen::Vector3d r = 0.5 * (node.hi - node.lo);
        if (((to_box * c).cwiseAbs() - abs_to_box * r - h).maxCoeff() > 0.0) return kInfinity;
        return 0.0;
      },
      [&](int f) {
        if (hit) return -kInfinity;  // the rest of a leaf after the hit
        const std::array<Eigen::Vector3d, 3> p = mesh.corners(f);
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
        for (const Eigen::Vector3d& x : p) {
          const Eigen::Vector3d q = to_box * (x - center);
          lo = lo.cwiseMin(q);
          hi = hi.cwiseMax(q);
        }
        if (!((lo.array() <= h.array()).all() && (hi.array() >= -h.array()).all())) return 0.0;
        if (!centers_ready) prepare_centers();
        // The cells a box axis does not already separate from the face (with the slack).
        std::array<std::array<bool, kMaxCellsPerAxis>, 3> near{};
        for (size_t k = 0; k < 3; ++k)
          for (size_t i = 0; i < static_cast<size_t>(cells[static_cast<Eigen::Index>(k)]); ++i)
            near[k][i] = lo[static_cast<Eigen::Index>(k)] <=
                             cell_offset[k][i] + reach[static_cast<Eigen::Index>(k)] &&
                         hi[static_cast<Eigen::Index>(k)] >=
                             cell_offset[k][i] - reach[static_cast<Eigen::Index>(k)];
        for (size_t i = 0; i < static_cast<size_t>(cells.x()); ++i)
          for (size_t j = 0; j < static_cast<size_t>(cells.y()); ++j)
            for (size_t k = 0; k < static_cast<size_t>(cells.z()); ++k) {
              if (!near[0][i] || !near[1][j] || !near[2][k]) continue;
              const Eigen::Vector3d& cell =
                  cell_center[(i * kMaxCellsPerAxis + j) * kMaxCellsPerAxis + k];
              std::array<Eigen::Vector3d, 3> q;
              for (size_t c = 0; c < 3; ++c) q[c] = to_box * (p[c] - cell);
              if (separated_along_box_axes_or_normal(q, cell_half)) continue;
              // FCL tests the whole box: once per face is enough.
              hit = solver.shapeTriangleIntersect(box, box_pose, p[0], p[1], p[2], mesh_pose,
                                                  nullptr, nullptr, nullptr);
              return hit ? -kInfinity : 0.0;  // one hit is enough
            }
        return 0.0;
      },
      0.0);
  if (hit) return true;
  return point_in_mesh(surface, pose.translation());
}

}  // namespace quadgrasp
