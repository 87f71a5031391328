#include "quadgrasp/screening/screen.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "quadgrasp/candidates/raycast.hpp"

namespace quadgrasp {

namespace {

// A fixed, generic direction for the point-in-mesh parity ray (components far from
// multiples of each other, so it does not run along the edges or faces of axis-aligned
// meshes).
const Eigen::Vector3d kParityDirection = Eigen::Vector3d(0.5773, 0.5921, 0.5623).normalized();
// Cells per side of the parity grid: about sqrt(faces), so a cell holds O(1) to
// O(sqrt(faces)) triangles.
constexpr int kMinGridCells = 1;
constexpr int kMaxGridCells = 512;

}  // namespace

// The mesh, its FCL BVH, and a uniform grid over the mesh projected along kParityDirection,
// so a parity ray only tests the triangles whose projection covers its start point.
struct CollisionModel::Impl {
  TriangleMesh mesh;
  BoundingBox bounds;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
  // Built once: constructing an fcl::CollisionObject recomputes the BVH's AABB over all
  // vertices, which would dominate every query.
  std::shared_ptr<const fcl::CollisionObjectd> object;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();  // projection plane basis, orthogonal to the ray
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector2d grid_min = Eigen::Vector2d::Zero();
  double cell_size = 1.0;
  int cells = 1;
  std::vector<std::vector<int>> grid;  // cell (i, j) -> faces, at i * cells + j

  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {u.dot(p), v.dot(p)}; }
  int cell_index(double coordinate, int axis) const {
    const int i = static_cast<int>(std::floor((coordinate - grid_min[axis]) / cell_size));
    return std::clamp(i, 0, cells - 1);
  }
};

namespace {

// Point-in-mesh by the parity of crossings of a ray (the mesh is assumed closed).
bool inside(const CollisionModel::Impl& object, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) {
    if (p[i] < object.bounds.min[i] || p[i] > object.bounds.max[i]) return false;
  }
  const Eigen::Vector2d q = object.project(p);
  const int cell = object.cell_index(q.x(), 0) * object.cells + object.cell_index(q.y(), 1);
  int crossings = 0;
  for (const LineHit& h :
       intersect_line(object.mesh, object.grid[static_cast<size_t>(cell)], p, kParityDirection)) {
    if (h.t > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

void build_parity_grid(CollisionModel::Impl& m) {
  m.u = kParityDirection.unitOrthogonal();
  m.v = kParityDirection.cross(m.u);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector3d& p : m.mesh.vertices) {
    lo = lo.cwiseMin(m.project(p));
    hi = hi.cwiseMax(m.project(p));
  }
  if (m.mesh.vertices.empty()) lo = hi = Eigen::Vector2d::Zero();
  const double extent = std::max((hi - lo).maxCoeff(), 1e-12);
  m.cells = std::clamp(static_cast<int>(std::sqrt(double(m.mesh.face_count()))), kMinGridCells,
                       kMaxGridCells);
  m.cell_size = extent / m.cells;
  m.grid_min = lo;
  m.grid.assign(static_cast<size_t>(m.cells) * static_cast<size_t>(m.cells), {});
  for (int f = 0; f < m.mesh.face_count(); ++f) {
    Eigen::Vector2d a = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d b = -a;
    for (const Eigen::Vector3d& p : m.mesh.corners(f)) {
      a = a.cwiseMin(m.project(p));
      b = b.cwiseMax(m.project(p));
    }
    // Widen by a hair so a start point on a cell border still sees the triangle.
    const double pad = 1e-9 * extent;
    for (int i = m.cell_index(a.x() - pad, 0); i <= m.cell_index(b.x() + pad, 0); ++i) {
      for (int j = m.cell_index(a.y() - pad, 1); j <= m.cell_index(b.y() + pad, 1); ++j) {
        m.grid[static_cast<size_t>(i * m.cells + j)].push_back(f);
      }
    }
  }
}

bool box_intersects(const CollisionModel::Impl& object, const Eigen::Isometry3d& pose,
                    const Eigen::Vector3d& half_extents) {
  const auto box = std::make_shared<fcl::Boxd>(2.0 * half_extents);
  fcl::Transform3d box_pose = fcl::Transform3d::Identity();
  box_pose.linear() = pose.linear();
  box_pose.translation() = pose.translation();
  const fcl::CollisionObjectd box_geom(box, box_pose);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(object.object.get(), &box_geom, request, result);
  if (result.isCollision()) return true;
  return inside(object, pose.translation());
}

}  // namespace

CollisionModel build_collision_model(const TriangleMesh& mesh) {
  auto impl = std::make_shared<CollisionModel::Impl>();
  impl->mesh = mesh;
  impl->bounds = bounding_box(mesh);
  build_parity_grid(*impl);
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

SupportPlane lowest_support(const TriangleMesh& mesh) {
  SupportPlane plane;
  plane.offset = mesh.vertices.empty() ? 0.0 : bounding_box(mesh).min.z();
  return plane;
}

double support_clearance(const Gripper& gripper, const Eigen::Isometry3d& tcp, double opening,
                         const SupportPlane& support) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const GripperBox& box : gripper_boxes(gripper, opening)) {
    const Eigen::Isometry3d pose = tcp * box.pose;
    // The lowest corner: the centre's height less the half-extents along the normal.
    const Eigen::Vector3d n_box = pose.linear().transpose() * support.normal;
    lowest = std::min(lowest,
                      support.height(pose.translation()) - n_box.cwiseAbs().dot(box.half_extents));
  }
  return lowest;
}

std::vector<std::string> colliding_parts(const CollisionModel& object, const Gripper& gripper,
                                         const Eigen::Isometry3d& tcp, double opening,
                                         double contact_allowance) {
  std::vector<std::string> parts;
  for (GripperBox box : gripper_boxes(gripper, opening)) {
    if (box.part.rfind("pad", 0) == 0) {
      // Drop the inner layer the soft rubber may indent: keep [w/2 + allowance, w/2 + t].
      const double kept = gripper.pad_thickness - contact_allowance;
      if (kept <= 0.0) continue;
      const double side = box.pose.translation().x() < 0.0 ? -1.0 : 1.0;
      box.half_extents.x() = 0.5 * kept;
      box.pose.translation().x() = side * (0.5 * opening + contact_allowance + 0.5 * kept);
    }
    if (box_intersects(object.impl(), tcp * box.pose, box.half_extents)) parts.push_back(box.part);
  }
  return parts;
}

namespace {

bool only_pads(const std::vector<std::string>& parts) {
  return std::all_of(parts.begin(), parts.end(),
                     [](const std::string& part) { return part.rfind("pad", 0) == 0; });
}

// The smallest opening in (width, widest] at which no gripper part meets the object, found by
// bisection (pad collisions only shrink as the pads move apart); none when even widest collides.
std::optional<double> touching_opening(const CollisionModel& object, const Gripper& gripper,
                                       const Candidate& c, double widest,
                                       const ScreeningOptions& options) {
  if (!(widest > c.width) ||
      !colliding_parts(object, gripper, c.tcp, widest, options.contact_allowance).empty())
    return std::nullopt;
  // 60 halvings take any stroke below a nanometre: the bound holds even for a resolution of 0.
  constexpr int kMaxBisections = 60;
  double colliding = c.width, free = widest;
  for (int step = 0; step < kMaxBisections && free - colliding > options.touch_resolution; ++step) {
    const double mid = 0.5 * (colliding + free);
    if (colliding_parts(object, gripper, c.tcp, mid, options.contact_allowance).empty())
      free = mid;
    else
      colliding = mid;
  }
  return free;
}

double surface_deviation(const Candidate& c, const std::vector<Surface>& surfaces) {
  double deviation = 0.0;
  for (int id : c.surfaces)
    if (id >= 0 && static_cast<size_t>(id) < surfaces.size())
      deviation = std::max(deviation, surfaces[static_cast<size_t>(id)].max_error);
  return deviation;
}

}  // namespace

Candidate screen_candidate(Candidate c, const CollisionModel& object, const Gripper& gripper,
                           const ScreeningOptions& options, double surface_deviation) {
  c.screened = true;
  c.closing_width = c.width;
  if (c.rejection != Rejection::kNone) return c;
  if (c.width < gripper.min_width) {
    c.rejection = Rejection::kTooNarrow;
    return c;
  }
  if (c.width + options.width_margin > gripper.max_width) {
    c.rejection = Rejection::kTooWide;
    return c;
  }
  const auto below_support = [&](double opening) {
    if (!options.support) return false;
    c.support_clearance = support_clearance(gripper, c.tcp, opening, *options.support);
    return c.support_clearance < options.support_clearance;
  };
  if (below_support(c.width)) {
    c.rejection = Rejection::kBelowSupport;
    return c;
  }
  c.colliding_parts = colliding_parts(object, gripper, c.tcp, c.width, options.contact_allowance);
  if (!c.colliding_parts.empty() && only_pads(c.colliding_parts)) {
    const double per_side = std::min(surface_deviation, gripper.pad_thickness);
    const double widest =
        std::min(c.width + 2.0 * per_side, gripper.max_width - options.width_margin);
    if (const std::optional<double> touch = touching_opening(object, gripper, c, widest, options)) {
      c.closing_width = *touch;
      c.colliding_parts.clear();
    }
  }
  if (!c.colliding_parts.empty())
    c.rejection = Rejection::kCollision;
  else if (c.closing_width != c.width && below_support(c.closing_width))
    c.rejection = Rejection::kBelowSupport;
  return c;
}

std::vector<Candidate> screen_candidates(std::vector<Candidate> candidates,
                                         const CollisionModel& object, const Gripper& gripper,
                                         const ScreeningOptions& options,
                                         const std::vector<Surface>& surfaces) {
  for (Candidate& c : candidates) {
    const double deviation = surface_deviation(c, surfaces);
    c = screen_candidate(std::move(c), object, gripper, options, deviation);
  }
  return candidates;
}

std::vector<Candidate> plan_candidates(const TriangleMesh& mesh,
                                       const std::vector<Surface>& surfaces, const Gripper& gripper,
                                       const CandidateOptions& candidate_options,
                                       const ScreeningOptions& screening_options) {
  const CollisionModel object = build_collision_model(mesh);
  return screen_candidates(generate_candidates(mesh, surfaces, candidate_options), object, gripper,
                           screening_options, surfaces);
}

}  // namespace quadgrasp
