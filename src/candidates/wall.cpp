#include "quadgrasp/candidates/wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

#include <Eigen/Geometry>

#include "posture.hpp"
#include "quadgrasp/geometry/line_hits.hpp"

namespace quadgrasp {
namespace {

bool positive_section(const Surface& s) {
  return s.type == SurfaceType::kEllipticCylinder && s.canonical_coefficients.x() > 0.0 &&
         s.canonical_coefficients.y() > 0.0;
}

double mean_radius(const Surface& s) { return std::sqrt(s.radii.x() * s.radii.y()); }

// The patch's extent along the unit axis `a`, as distances along a from the origin.
std::pair<double, double> axial_extent(const Surface& s, const Eigen::Vector3d& a) {
  const double c = s.center.dot(a);
  const double sign = s.axis.dot(a) >= 0.0 ? 1.0 : -1.0;
  const double lo = c + sign * s.axis_min, hi = c + sign * s.axis_max;
  return {std::min(lo, hi), std::max(lo, hi)};
}

// The hit nearest to parameter t_ref among those with t in [t_lo, t_hi].
std::optional<LineHit> nearest_between(const std::vector<LineHit>& hits, double t_ref, double t_lo,
                                       double t_hi) {
  std::optional<LineHit> best;
  for (const LineHit& h : hits) {
    if (h.t < t_lo || h.t > t_hi) continue;
    if (!best || std::abs(h.t - t_ref) < std::abs(best->t - t_ref)) best = h;
  }
  return best;
}

// Where the wall ends under a pad closing along `normal` at `base` (on the outer wall): the
// mesh's extent along the unit axis a (largest a . v for end +1, smallest for end -1) over
// the vertices in the pad's slab (within half_width of the closing plane along `tangent`) and
// within `reach` of base along the closing line. A scanned rim often flares out beyond the
// fitted cylinder's end (the shared mug's lip stands ~5 mm out over its top 3-4 mm): a pad
// whose edge is level with the fitted patch's end then presses the lip's underside, whose
// normal tilts out of the friction cone; level with the mesh's rim it takes the lip's
// outermost band, where the normal is along the closing line. fallback when no vertex lies
// there.
double mesh_rim(const TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& base,
                const Eigen::Vector3d& normal, const Eigen::Vector3d& tangent, double half_width,
                double reach, int end, double fallback) {
  double rim = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d d = v - base;
    if (std::abs(d.dot(tangent)) > half_width || std::abs(d.dot(normal)) > reach) continue;
    rim = std::max(rim, end * v.dot(a));
  }
  return std::isfinite(rim) ? end * rim : fallback;
}

// Whether the wall's end at `end` (+1: the +a end) is open, a rim: the inner wall's axis
// meets no mesh from the overlap's middle to a pad beyond that end. A cup's base closes its
// bottom end; pads there would take the base, not a rim (tilted, a few of those postures pass
// screening and are no grasp of the wall).
bool open_end(const TriangleMesh& mesh, const Surface& inner, const Eigen::Vector3d& a, double lo,
              double hi, int end, double pad) {
  std::vector<int> faces(static_cast<size_t>(mesh.face_count()));
  std::iota(faces.begin(), faces.end(), 0);
  const Eigen::Vector3d middle = inner.center + (0.5 * (lo + hi) - inner.center.dot(a)) * a;
  const double reach = 0.5 * (hi - lo) + pad;
  for (const LineHit& h : intersect_line(mesh, faces, middle, a))
    if (end * h.t > 0.0 && end * h.t <= reach) return false;
  return true;
}

}  // namespace

bool is_wall_pair(const Surface& outer, const Surface& inner, const CandidateOptions& options) {
  if (!positive_section(outer) || !positive_section(inner)) return false;
  if (!outer.convex || inner.convex) return false;
  if (std::abs(outer.axis.dot(inner.axis)) < std::cos(options.parallel_tolerance)) return false;
  const double big = mean_radius(outer), small = mean_radius(inner);
  if (!(small < big)) return false;
  // The inner section lies inside the outer one when its axis is within R - r of the outer's.
  const Eigen::Vector3d d = inner.center - outer.center;
  const double offset = (d - d.dot(outer.axis) * outer.axis).norm();
  if (offset > big - small) return false;
  const auto [lo_o, hi_o] = axial_extent(outer, outer.axis);
  const auto [lo_i, hi_i] = axial_extent(inner, outer.axis);
  return std::min(hi_o, hi_i) > std::max(lo_o, lo_i);
}

std::vector<Candidate> wall_candidates(const TriangleMesh& mesh, const Surface& outer,
                                       const Surface& inner, const CandidateOptions& options) {
  std::vector<Candidate> out;
  if (!is_wall_pair(outer, inner, options)) return out;
  const Eigen::Vector3d a = outer.axis.normalized();
  const auto [lo_o, hi_o] = axial_extent(outer, a);
  const auto [lo_i, hi_i] = axial_extent(inner, a);
  const double lo = std::max(lo_o, lo_i), hi = std::min(hi_o, hi_i);
  const double r0 = outer.radii.x(), r1 = outer.radii.y();
  const Eigen::Vector3d e0 = outer.rotation.col(0), e1 = outer.rotation.col(1);
  // The closing line runs from outside the outer wall to inside the inner one.
  const double reach =
      2.0 * (mean_radius(outer) - mean_radius(inner)) + options.on_surface_distance;
  const std::vector<int> ids = {outer.id, inner.id};
  const int n = std::max(options.wall_azimuths, 0);
  const double tilt_step = 0.25 * std::atan(options.friction);  // wall.hpp, kWallTiltQuarters
  for (int end : {1, -1}) {  // the rim at the top (+a end), then the bottom
    if (!open_end(mesh, inner, a, lo, hi, end, options.pad_height)) continue;
    const double rim = end > 0 ? hi : lo;
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / n;
      // Outer ellipse point and its normal (the gradient of x^2/r0^2 + y^2/r1^2).
      const Eigen::Vector2d q(r0 * std::cos(phi), r1 * std::sin(phi));
      const Eigen::Vector2d g(std::cos(phi) / r0, std::sin(phi) / r1);
      const Eigen::Vector3d normal = (g.x() * e0 + g.y() * e1).normalized();
      const Eigen::Vector3d tangent = a.cross(normal);
      const Eigen::Vector3d base = outer.center - outer.center.dot(a) * a + q.x() * e0 + q.y() * e1;
      // Approach into the wall's end along the axis (pad height along it), or along the
      // rim's tangent (pad width along the axis): the pad's edge level with the rim.
      const std::array<std::pair<Eigen::Vector3d, double>, kWallApproaches> approaches = {
          std::pair{Eigen::Vector3d(-end * a), 0.5 * options.pad_height},
          std::pair{tangent, 0.5 * options.pad_width},
          std::pair{Eigen::Vector3d(-tangent), 0.5 * options.pad_width}};
      for (const auto& [axial_approach, half] : approaches) {
        // The pad's extent across the closing plane: the other side of the pad.
        const double across =
            half == 0.5 * options.pad_height ? 0.5 * options.pad_width : 0.5 * options.pad_height;
        const double edge = mesh_rim(mesh, a, base, normal, tangent, across, reach, end, rim);
        // Tilted about the rim's tangent only approaching into the wall's end (wall.hpp).
        const int tilts = axial_approach.dot(a) != 0.0 ? kWallTiltQuarters : 0;
        for (int t = -tilts; t <= tilts; ++t) {
          const Eigen::AngleAxisd tilt(t * tilt_step, tangent);
          const Eigen::Vector3d closing = tilt * normal;
          const Eigen::Vector3d approach = tilt * axial_approach;
          for (int eighths : kWallLevelEighths) {
            // The pad's centre quarters of its extent in from the mesh's rim (wall.hpp). The
            // contacts are looked for on the patches at the nearest level they cover, and moved
            // along the axis to the pad's (screening closes the pads onto the mesh).
            const double level = edge - end * 0.25 * eighths * half;
            // Half a pad inside the patch's ends: a line at the very end may miss its faces.
            const double inset = std::min(half, 0.5 * (hi - lo));
            const double on_patch = std::clamp(level, lo + inset, hi - inset);
            const Eigen::Vector3d p = base + on_patch * a;
            const Eigen::Vector3d shift = (level - on_patch) * a;
            const std::vector<LineHit> outer_hits = intersect_line(mesh, outer.faces, p, closing);
            const std::vector<LineHit> inner_hits = intersect_line(mesh, inner.faces, p, closing);
            const std::optional<LineHit> ho = nearest_between(outer_hits, 0.0, -reach, reach);
            std::optional<LineHit> hi_hit;
            if (ho) hi_hit = nearest_between(inner_hits, ho->t, ho->t - reach, ho->t);
            Rejection rejection = Rejection::kNone;
            Eigen::Vector3d po = p, pi = p - (mean_radius(outer) - mean_radius(inner)) * closing;
            std::vector<Contact> contacts;
            if (ho && hi_hit) {
              po = ho->point + shift;
              pi = hi_hit->point + shift;
              contacts = {detail::make_contact(inner, pi), detail::make_contact(outer, po)};
            } else {
              rejection = Rejection::kMissedSurface;
            }
            for (int sense : {1, -1}) {
              // sense +1: x outward, the left (-x) pad inside on the inner wall.
              std::vector<Contact> ordered = contacts;
              if (sense < 0) std::reverse(ordered.begin(), ordered.end());
              const Eigen::Vector3d& minus_x = sense > 0 ? pi : po;
              const Eigen::Vector3d& plus_x = sense > 0 ? po : pi;
              out.push_back(detail::make_posture(CandidateKind::kWall, ids, sense * closing,
                                                 approach, minus_x, plus_x, ordered, rejection));
            }
          }
        }
      }
    }
  }
  return out;
}

}  // namespace quadgrasp
