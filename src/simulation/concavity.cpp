#include "quadgrasp/simulation/concavity.hpp"
#include "quadgrasp/geometry/ray_convex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "quadgrasp/core/error.hpp"

#include "quadgrasp/geometry/closest_point_mesh.hpp"
#include "quadgrasp/geometry/convex_hull.hpp"
#include "quadgrasp/geometry/ray_mesh.hpp"

namespace quadgrasp {
namespace {

constexpr int kPadRaysPerSide = 5;  // rays per pad side: a 5 x 5 grid over the pad
constexpr double kInf = std::numeric_limits<double>::infinity();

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

namespace {

// The pads' check over any convex stand-in for the mesh, given as its ray entry function
// (t >= 0, 0 inside, +inf on a miss).
template <typename Entry>
HullAgreement pad_region_check(const MeshBvh& mesh, Entry entry, const Gripper& gripper,
                               const Eigen::Isometry3d& tcp, double opening, double contact_depth,
                               double tolerance, const char* what) {
  HullAgreement result;
  const Eigen::Vector3d x_axis = tcp.linear().col(0);
  for (int side : {-1, 1}) {
    struct Ray {
      double t_model, t_mesh;
      Eigen::Vector3d origin;
    };
    std::vector<Ray> rays;
    const Eigen::Vector3d direction = -side * x_axis;  // from the pad toward the object
    for (int i = 0; i < kPadRaysPerSide; ++i) {
      for (int j = 0; j < kPadRaysPerSide; ++j) {
        const double y = gripper.pad_width * (i / (kPadRaysPerSide - 1.0) - 0.5);
        const double z = gripper.pad_height * (j / (kPadRaysPerSide - 1.0) - 0.5);
        const Eigen::Vector3d origin = tcp * Eigen::Vector3d(side * 0.5 * opening, y, z);
        const double t = entry(origin, direction);
        if (t <= 0.0) {
          result.agrees = false;
          result.reason = std::string("concave: a pad starts inside the ") + what;
          return result;
        }
        const std::optional<LineHit> hit = first_ray_hit(mesh, origin, direction);
        // A ray that meets neither cannot be pressed; one that meets only the mesh is a
        // place where the pad would press the object and the stand-in has nothing.
        if (!std::isfinite(t) && !hit) continue;
        rays.push_back({t, hit ? hit->t : kInf, origin});
      }
    }
    if (rays.empty()) continue;  // this pad meets nothing: the simulation will tell
    double model_min = kInf, mesh_min = kInf;
    for (const Ray& r : rays) {
      model_min = std::min(model_min, r.t_model);
      mesh_min = std::min(mesh_min, r.t_mesh);
    }
    for (const Ray& r : rays) {
      // Where the pad presses the stand-in, or would press the mesh.
      if (r.t_model > model_min + contact_depth && r.t_mesh > mesh_min + contact_depth) continue;
      // The stand-in met behind the mesh: how much farther the pad travels. Met first (the
      // entry is outside the object): how far that surface is from the mesh, which on a ray
      // grazing past the mesh (level with a rim's top: the mesh met far away or not at all)
      // is much less than the difference along the ray. Only the mesh met: the pad would
      // press where the stand-in has nothing.
      double gap = kInf;
      if (std::isfinite(r.t_model) && r.t_model >= r.t_mesh) {
        gap = r.t_model - r.t_mesh;
      } else if (std::isfinite(r.t_model)) {
        gap = std::min(r.t_mesh - r.t_model,
                       distance_to_mesh(mesh, r.origin + r.t_model * direction));
      }
      result.worst_gap = std::max(result.worst_gap, gap);
      if (gap > tolerance) {
        result.agrees = false;
        result.reason = std::string("concave: under a pad the ") + what + " is off the mesh";
      }
    }
  }
  return result;
}

}  // namespace

HullAgreement pad_region_on_hull(const MeshBvh& mesh, const ConvexityAnalysis& hull,
                                 const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                 double opening, double contact_depth, double tolerance) {
  auto entry = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    return ray_convex_entry(hull.hull_planes, o, d).value_or(kInf);
  };
  return pad_region_check(mesh, entry, gripper, tcp, opening, contact_depth, tolerance,
                          "convex hull");
}

HullAgreement pad_region_on_parts(const MeshBvh& mesh, const ConvexDecomposition& parts,
                                  const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                  double opening, double contact_depth, double tolerance) {
  auto entry = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    return ray_parts_entry(parts, o, d);
  };
  return pad_region_check(mesh, entry, gripper, tcp, opening, contact_depth, tolerance,
                          "decomposition");
}

double distance_to_mesh(const MeshBvh& mesh, const Eigen::Vector3d& point) {
  return closest_point_on_mesh(mesh, point).distance;
}

}  // namespace quadgrasp
