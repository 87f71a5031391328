#include "quadgrasp/simulation/concavity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>

#include "quadgrasp/core/error.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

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

// First hit of the ray with the mesh (Moller-Trumbore 1997), either side of each face.
double ray_mesh_hit(const TriangleMesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = kInf;
  for (int f = 0; f < mesh.face_count(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < kRayEpsilon * e1.norm() * e2.norm()) continue;
    const double inv = 1.0 / det;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(q) * inv;
    if (t >= 0.0 && t < best) best = t;
  }
  return best;
}

// Closest point on triangle abc to p (Ericson, "Real-Time Collision Detection", 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The reentrant Qhull state, freed on scope exit. (libqhullcpp's headers do not compile as
// C++20, so the C API is used directly.) Qhull's messages go to a memory stream, not stderr.
class QhullRun {
 public:
  QhullRun() {
    qh_zero(&qh_, nullptr);
    messages_ = open_memstream(&buffer_, &size_);
  }
  ~QhullRun() {
    int long_count = 0, long_bytes = 0;
    qh_freeqhull(&qh_, !qh_ALL);
    qh_memfreeshort(&qh_, &long_count, &long_bytes);
    if (messages_) std::fclose(messages_);
    std::free(buffer_);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;

  /// Runs qhull on 3-d points; returns false (see messages()) on failure.
  bool run(std::vector<double>& coords, const char* options) {
    char command[64];
    std::snprintf(command, sizeof command, "qhull %s", options);
    const int points = static_cast<int>(coords.size() / 3);
    return qh_new_qhull(&qh_, 3, points, coords.data(), False, command, messages_, messages_) == 0;
  }
  std::string messages() {
    if (messages_) std::fflush(messages_);
    return buffer_ ? std::string(buffer_, size_) : std::string();
  }
  qhT* qh() { return &qh_; }

 private:
  qhT qh_;
  FILE* messages_ = nullptr;
  char* buffer_ = nullptr;
  size_t size_ = 0;
};

}  // namespace

ConvexityAnalysis analyse_convexity(const TriangleMesh& mesh, double mesh_volume,
                                    double concave_ratio) {
  ConvexityAnalysis result;
  result.mesh_volume = mesh_volume;
  std::vector<double> coords;
  coords.reserve(3 * mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) coords.insert(coords.end(), {v.x(), v.y(), v.z()});
  QhullRun hull;
  if (!hull.run(coords, "Qt FA"))  // Qt: triangulated output; FA: compute the volume
    throw InputError("", "the object's convex hull cannot be built: " + hull.messages());
  qhT* qh = hull.qh();
  result.hull_volume = qh->totvol;
  for (facetT* facet = qh->facet_list; facet && facet->next; facet = facet->next)
    result.hull_planes.emplace_back(facet->normal[0], facet->normal[1], facet->normal[2],
                                    facet->offset);
  result.volume_ratio = mesh_volume > 0.0 ? result.hull_volume / mesh_volume : kInf;
  result.concave = result.volume_ratio > concave_ratio;
  return result;
}

namespace {

// The pads' check over any convex stand-in for the mesh, given as its ray entry function
// (t >= 0, 0 inside, +inf on a miss).
template <typename Entry>
HullAgreement pad_region_check(const TriangleMesh& mesh, Entry entry, const Gripper& gripper,
                               const Eigen::Isometry3d& tcp, double opening, double contact_depth,
                               double tolerance, const char* what) {
  HullAgreement result;
  const Eigen::Vector3d x_axis = tcp.linear().col(0);
  for (int side : {-1, 1}) {
    struct Ray {
      double t_model, t_mesh;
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
        if (std::isfinite(t)) rays.push_back({t, ray_mesh_hit(mesh, origin, direction)});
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
      const double gap = std::abs(r.t_mesh - r.t_model);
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

HullAgreement pad_region_on_hull(const TriangleMesh& mesh, const ConvexityAnalysis& hull,
                                 const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                 double opening, double contact_depth, double tolerance) {
  auto entry = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    return ray_hull_entry(hull.hull_planes, o, d).value_or(kInf);
  };
  return pad_region_check(mesh, entry, gripper, tcp, opening, contact_depth, tolerance,
                          "convex hull");
}

HullAgreement pad_region_on_parts(const TriangleMesh& mesh, const ConvexDecomposition& parts,
                                  const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                  double opening, double contact_depth, double tolerance) {
  auto entry = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    return ray_parts_entry(parts, o, d);
  };
  return pad_region_check(mesh, entry, gripper, tcp, opening, contact_depth, tolerance,
                          "decomposition");
}

double distance_to_mesh(const TriangleMesh& mesh, const Eigen::Vector3d& point) {
  double best = kInf;
  for (int f = 0; f < mesh.face_count(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    best = std::min(best, (closest_on_triangle(point, a, b, c) - point).squaredNorm());
  }
  return std::sqrt(best);
}

}  // namespace quadgrasp
