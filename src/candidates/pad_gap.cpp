#include "quadgrasp/candidates/pad_gap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "quadgrasp/geometry/faces_in_box.hpp"

namespace quadgrasp {
namespace {

// A ray on a shared edge counts for both triangles (the nearer wins): barycentric slack.
constexpr double kEdgeSlack = 1e-12;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

const char* to_string(ContactModel model) {
  return model == ContactModel::kFitted ? "fitted" : "mesh";
}

int GapField::hits() const {
  return static_cast<int>(std::count_if(face.begin(), face.end(), [](int f) { return f >= 0; }));
}

double GapField::min_gap() const {
  double g = kInfinity;
  for (double x : gap) g = std::min(g, x);
  return g;
}

GapField pad_gap_field(const MeshBvh& bvh, const PadPlane& pad, const Eigen::Vector2d& window_lo,
                       const Eigen::Vector2d& window_hi, int nu, int nv, double behind,
                       double ahead) {
  if (nu <= 0 || nv <= 0 || !((window_hi - window_lo).array() > 0.0).all())
    throw std::invalid_argument("pad gap window or grid is empty");
  GapField g;
  g.nu = nu;
  g.nv = nv;
  g.u0 = window_lo.x();
  g.v0 = window_lo.y();
  g.du = (window_hi.x() - window_lo.x()) / nu;
  g.dv = (window_hi.y() - window_lo.y()) / nv;
  g.gap.assign(static_cast<size_t>(nu) * static_cast<size_t>(nv), kInfinity);
  g.face.assign(g.gap.size(), -1);
  const TriangleMesh& mesh = bvh.mesh();
  // The prism the rays sweep, as an axis-aligned box and the ball about its centre through its
  // corners. Every face that writes a ray has a point in the prism (the ray's cell centre at its
  // gap), so in both; for a turned pad the ball is much smaller than the box's own ball, and the
  // same faces write, in the same (ascending) order.
  const Eigen::Vector2d mid = 0.5 * (window_lo + window_hi);
  const Eigen::Vector3d prism_center = pad.center + mid.x() * pad.axis_u + mid.y() * pad.axis_v +
                                       0.5 * (ahead - behind) * pad.closing;
  double prism_radius = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
  for (double u : {window_lo.x(), window_hi.x()})
    for (double v : {window_lo.y(), window_hi.y()})
      for (double t : {-behind, ahead}) {
        const Eigen::Vector3d p = pad.center + u * pad.axis_u + v * pad.axis_v + t * pad.closing;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        prism_radius = std::max(prism_radius, (p - prism_center).norm());
      }
  for (int f : faces_in_box_near(bvh, lo, hi, prism_center, prism_radius)) {
    if (face_area_vector(mesh, f).dot(pad.closing) >= 0.0) continue;  // turned away
    const std::array<Eigen::Vector3d, 3> corners = mesh.corners(f);
    std::array<Eigen::Vector3d, 3> q;  // (u, v, t) in the pad's frame
    for (size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = corners[k] - pad.center;
      q[k] = Eigen::Vector3d(d.dot(pad.axis_u), d.dot(pad.axis_v), d.dot(pad.closing));
    }
    const double t_min = std::min({q[0].z(), q[1].z(), q[2].z()});
    const double t_max = std::max({q[0].z(), q[1].z(), q[2].z()});
    if (t_max < -behind || t_min > ahead) continue;
    const Eigen::Vector2d e1 = (q[1] - q[0]).head<2>(), e2 = (q[2] - q[0]).head<2>();
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (det == 0.0) continue;  // edge-on to the rays
    const double u_lo = std::min({q[0].x(), q[1].x(), q[2].x()});
    const double u_hi = std::max({q[0].x(), q[1].x(), q[2].x()});
    const double v_lo = std::min({q[0].y(), q[1].y(), q[2].y()});
    const double v_hi = std::max({q[0].y(), q[1].y(), q[2].y()});
    const int i0 = std::max(0, static_cast<int>(std::ceil((u_lo - g.u0) / g.du - 0.5)));
    const int i1 = std::min(nu - 1, static_cast<int>(std::floor((u_hi - g.u0) / g.du - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((v_lo - g.v0) / g.dv - 0.5)));
    const int j1 = std::min(nv - 1, static_cast<int>(std::floor((v_hi - g.v0) / g.dv - 0.5)));
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        const Eigen::Vector2d x = g.cell_center(i, j) - q[0].head<2>();
        const double b1 = (x.x() * e2.y() - x.y() * e2.x()) / det;
        const double b2 = (e1.x() * x.y() - e1.y() * x.x()) / det;
        if (b1 < -kEdgeSlack || b2 < -kEdgeSlack || b1 + b2 > 1.0 + kEdgeSlack) continue;
        const double t = q[0].z() + b1 * (q[1].z() - q[0].z()) + b2 * (q[2].z() - q[0].z());
        if (t < -behind || t > ahead) continue;
        const size_t k = static_cast<size_t>(i) * static_cast<size_t>(nv) + static_cast<size_t>(j);
        if (t < g.gap[k]) {
          g.gap[k] = t;
          g.face[k] = f;
        }
      }
    }
  }
  return g;
}

GapField pad_gap_field(const MeshBvh& bvh, const PadPlane& pad, double behind, double ahead) {
  return pad_gap_field(bvh, pad, Eigen::Vector2d(-pad.half_u, -pad.half_v),
                       Eigen::Vector2d(pad.half_u, pad.half_v), kPadGapRays, kPadGapRays, behind,
                       ahead);
}

}  // namespace quadgrasp
