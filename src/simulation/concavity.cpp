#include "quadgrasp/simulation/concavity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "quadgrasp/core/error.hpp"

#include "quadgrasp/geometry/closest_point_mesh.hpp"
#include "quadgrasp/geometry/convex_hull.hpp"
#include "quadgrasp/geometry/ray_mesh.hpp"

namespace quadgrasp {
namespace {

constexpr int kPadRaysPerSide = 5;  // rays per pad side: a 5 x 5 grid over the pad
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRayEpsilon = 1e-12;

// Entry distance of the ray o + t d (t >= 0) into the convex hull, nullopt if it misses;
// 0 if o is inside. Clipping by half-spaces (Cyrus-Beck).
std::optional<double> ray_hull_entry(const std::vector<Eigen::Vector4d>& planes,
                                     const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t_enter = 0.0, t_exit = kInf;
  for (const Eigen::Vector4d& p : planes) {
    const Eigen::Vector3d n = p.head<3>();
    const double dist = n.dot(o) + p[3];  // > 0 outside this plane
    const double rate = n.dot(d);
    if (std::abs(rate) < kRayEpsilon) {
      if (dist > 0.0) return std::nullopt;
      continue;
    }
    const double t = -dist / rate;
    if (rate < 0.0) {
      t_enter = std::max(t_enter, t);
    } else {
      t_exit = std::min(t_exit, t);
    }
    if (t_enter > t_exit) return std::nullopt;
  }
  return t_enter;
}

}  // namespace

ConvexityAnalysis analyse_convexity(const TriangleMesh& mesh, double mesh_volume,
                                    double concave_ratio) {
  Eigen::MatrixXd points(3, mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i)
    points.col(i) = mesh.vertices[static_cast<size_t>(i)];
  try {
    return analyse_convexity(convex_hull(points, /*with_volume=*/true), mesh_volume, concave_ratio);
  } catch (const HullError& e) {
    throw InputError("", std::string("the object's convex hull cannot be built: ") + e.what());
  }
}

ConvexityAnalysis analyse_convexity(const HalfspaceHull& hull, double mesh_volume,
                                    double concave_ratio) {
  if (!hull.full_dimensional || hull.dimension != 3)
    throw InputError("", "the object's convex hull cannot be built: the mesh is flat");
  ConvexityAnalysis result;
  result.mesh_volume = mesh_volume;
  result.hull_volume = hull.volume;
  for (int f = 0; f < hull.facet_count(); ++f)
    result.hull_planes.emplace_back(hull.normals(0, f), hull.normals(1, f), hull.normals(2, f),
                                    -hull.offsets[f]);
  result.volume_ratio = mesh_volume > 0.0 ? result.hull_volume / mesh_volume : kInf;
  result.concave = result.volume_ratio > concave_ratio;
  return result;
}

HullAgreement pad_region_on_hull(const MeshBvh& mesh, const ConvexityAnalysis& hull,
                                 const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                 double opening, double contact_depth, double tolerance) {
  HullAgreement result;
  const Eigen::Vector3d x_axis = tcp.linear().col(0);
  for (int side : {-1, 1}) {
    struct Ray {
      double t_hull;
      Eigen::Vector3d origin;
    };
    std::vector<Ray> rays;
    const Eigen::Vector3d direction = -side * x_axis;  // from the pad toward the object
    for (int i = 0; i < kPadRaysPerSide; ++i) {
      for (int j = 0; j < kPadRaysPerSide; ++j) {
        const double y = gripper.pad_width * (i / (kPadRaysPerSide - 1.0) - 0.5);
        const double z = gripper.pad_height * (j / (kPadRaysPerSide - 1.0) - 0.5);
        const Eigen::Vector3d origin = tcp * Eigen::Vector3d(side * 0.5 * opening, y, z);
        const std::optional<double> t = ray_hull_entry(hull.hull_planes, origin, direction);
        if (!t) continue;
        if (*t <= 0.0) {
          result.agrees = false;
          result.reason = "concave: a pad starts inside the convex hull";
          return result;
        }
        rays.push_back({*t, origin});
      }
    }
    if (rays.empty()) continue;  // this pad meets nothing: the simulation will tell
    double t_min = kInf;
    for (const Ray& r : rays) t_min = std::min(t_min, r.t_hull);
    for (const Ray& r : rays) {
      if (r.t_hull > t_min + contact_depth) continue;  // hull not pressed by the pad here
      const std::optional<LineHit> hit = first_ray_hit(mesh, r.origin, direction);
      const double t_mesh = hit ? hit->t : kInf;
      const double gap = t_mesh - r.t_hull;
      result.worst_gap = std::max(result.worst_gap, gap);
      if (gap > tolerance) {
        result.agrees = false;
        result.reason = "concave: the pad presses the convex hull where the mesh is not";
      }
    }
  }
  return result;
}

double distance_to_mesh(const MeshBvh& mesh, const Eigen::Vector3d& point) {
  return closest_point_on_mesh(mesh, point).distance;
}

}  // namespace quadgrasp
