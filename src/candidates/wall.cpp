#include "quadgrasp/candidates/wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <Eigen/Geometry>

#include "posture.hpp"
#include "quadgrasp/geometry/line_hits.hpp"

namespace quadgrasp {
namespace {

// A wall's surfaces: an elliptic cylinder with a real section, or a surface of revolution
// about its canonical z axis that tapers (a cup's conical wall fits as a cone or, numerically,
// a hyperboloid of one or two sheets).
bool wall_surface(const Surface& s) {
  switch (s.type) {
    case SurfaceType::kEllipticCylinder:
      return s.quadric_part().coefficients.x() > 0.0 && s.quadric_part().coefficients.y() > 0.0;
    case SurfaceType::kEllipsoid:  // a bowl's spherical cap
    case SurfaceType::kCone:
    case SurfaceType::kHyperboloidOneSheet:
    case SurfaceType::kHyperboloidTwoSheets:
      return true;
    default:
      return false;
  }
}

// The wall's axis: the fitted axis of a cylinder, cone or hyperboloid; for an ellipsoid (a
// bowl's cap, whose fit may be a sphere with no axis of its own) the line from the patch's
// vertex centroid through the ellipsoid's centre, about which a cap is symmetric.
Eigen::Vector3d wall_axis(const TriangleMesh& mesh, const Surface& s) {
  if (s.type != SurfaceType::kEllipsoid) return s.axis().normalized();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int count = 0;
  for (int f : s.faces)
    for (const Eigen::Vector3d& v : mesh.corners(f)) {
      centroid += v;
      ++count;
    }
  const Eigen::Vector3d d = s.center - centroid / std::max(count, 1);
  return d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : s.axis().normalized();
}

// The patch's mean distance from the line through `origin` along the unit axis a, and its
// extent along a (distances from the frame's origin), over its faces' vertices.
struct Section {
  double radius = 0.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
};

Section section(const TriangleMesh& mesh, const Surface& s, const Eigen::Vector3d& origin,
                const Eigen::Vector3d& a) {
  Section out;
  double sum = 0.0;
  int count = 0;
  for (int f : s.faces)
    for (const Eigen::Vector3d& v : mesh.corners(f)) {
      const Eigen::Vector3d d = v - origin;
      sum += (d - d.dot(a) * a).norm();
      ++count;
      out.lo = std::min(out.lo, v.dot(a));
      out.hi = std::max(out.hi, v.dot(a));
    }
  out.radius = count > 0 ? sum / count : 0.0;
  return out;
}

// Whether the fitted surface's outward normal (the quadric's gradient: f < 0 inside the object)
// points away from the axis over most of the patch (an outer wall) rather than toward it (an
// inner wall), at its faces' centroids. From the fit itself: a tapered wall fitted as a
// hyperboloid of two sheets has the object on either side of its sheet, which `convex` does
// not tell apart.
bool faces_away_from_axis(const TriangleMesh& mesh, const Surface& s, const Eigen::Vector3d& origin,
                          const Eigen::Vector3d& a) {
  int away = 0;
  for (int f : s.faces) {
    const Eigen::Vector3d c = face_centroid(mesh, f);
    const Eigen::Vector3d d = c - origin;
    away += s.quadric.gradient(c).dot(d - d.dot(a) * a) > 0.0 ? 1 : -1;
  }
  return away > 0;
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
bool open_end(const MeshBvh& bvh, const Surface& inner, const Eigen::Vector3d& a, double lo,
              double hi, int end, double pad) {
  const Eigen::Vector3d middle = inner.center + (0.5 * (lo + hi) - inner.center.dot(a)) * a;
  const double reach = 0.5 * (hi - lo) + pad;
  for (const LineHit& h : intersect_line(bvh, middle, a))
    if (end * h.t > 0.0 && end * h.t <= reach) return false;
  return true;
}

}  // namespace

bool is_wall_pair(const TriangleMesh& mesh, const Surface& outer, const Surface& inner,
                  const CandidateOptions& options) {
  if (!wall_surface(outer) || !wall_surface(inner)) return false;
  const Eigen::Vector3d a = wall_axis(mesh, outer);
  const Eigen::Vector3d b = wall_axis(mesh, inner);
  if (std::abs(a.dot(b)) < std::cos(options.parallel_tolerance)) return false;
  const Section so = section(mesh, outer, outer.center, a);
  const Section si = section(mesh, inner, outer.center, a);
  if (!(si.radius < so.radius)) return false;
  if (!faces_away_from_axis(mesh, outer, outer.center, a) ||
      faces_away_from_axis(mesh, inner, outer.center, a))
    return false;
  // The inner section lies inside the outer one when its axis is within R - r of the outer's.
  const Eigen::Vector3d d = inner.center - outer.center;
  // The inner axis's point level with the outer's centre (the axes are near parallel).
  const Eigen::Vector3d level = d - (d.dot(a) / a.dot(b)) * b;
  if ((level - level.dot(a) * a).norm() > so.radius - si.radius) return false;
  return std::min(so.hi, si.hi) > std::max(so.lo, si.lo);
}

std::vector<Candidate> wall_candidates(const MeshBvh& bvh, const Surface& outer,
                                       const Surface& inner, const CandidateOptions& options) {
  std::vector<Candidate> out;
  const TriangleMesh& mesh = bvh.mesh();
  if (!is_wall_pair(mesh, outer, inner, options)) return out;
  // Each line is cast over the object's BVH and keeps the hits on the patch's faces: the same
  // hits as testing each of the patch's faces, without visiting the faces far from the line.
  const std::vector<bool> outer_faces = face_selection(mesh.face_count(), outer.faces);
  const std::vector<bool> inner_faces = face_selection(mesh.face_count(), inner.faces);
  const Eigen::Vector3d a = wall_axis(mesh, outer);
  const Section so = section(mesh, outer, outer.center, a);
  const Section si = section(mesh, inner, outer.center, a);
  const double lo = std::max(so.lo, si.lo), hi = std::min(so.hi, si.hi);
  // Azimuths from the fit's first principal axis, made normal to the wall's axis (a
  // cylinder's is already; an ellipsoid's wall axis is the cap's).
  Eigen::Vector3d e0 = outer.rotation.col(0) - outer.rotation.col(0).dot(a) * a;
  e0 = e0.norm() > 1e-6 ? Eigen::Vector3d(e0.normalized()) : a.unitOrthogonal();
  const Eigen::Vector3d e1 = a.cross(e0);
  const std::vector<int> ids = {outer.id, inner.id};
  const int n = std::max(options.wall_azimuths, 0);
  const double tilt_step = 0.25 * std::atan(options.friction);  // wall.hpp, kWallTiltQuarters
  // Half a pad inside the patch's ends: a line at the very end may miss its faces.
  const auto on_patch = [&](double level, double half) {
    const double inset = std::min(half, 0.5 * (hi - lo));
    return std::clamp(level, lo + inset, hi - inset);
  };
  for (int end : {1, -1}) {  // the rim at the top (+a end), then the bottom
    if (!open_end(bvh, inner, a, lo, hi, end, options.pad_height)) continue;
    const double rim = end > 0 ? hi : lo;
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / n;
      const Eigen::Vector3d radial = std::cos(phi) * e0 + std::sin(phi) * e1;
      const Eigen::Vector3d tangent = a.cross(radial).normalized();
      // The outer wall at a level: where the line from the axis out along `radial` leaves its
      // patch, and the fitted surface's outward normal there (along the radial for a
      // cylinder, tilted by the taper for a cone), in the plane of the axis and the radial.
      struct OuterPoint {
        Eigen::Vector3d point, normal;
      };
      const auto outer_point = [&](double level) -> std::optional<OuterPoint> {
        const Eigen::Vector3d axis_point = outer.center + (level - outer.center.dot(a)) * a;
        std::optional<LineHit> far;
        for (const LineHit& h : intersect_line(bvh, outer_faces, axis_point, radial))
          if (h.t > 0.0 && (!far || h.t > far->t)) far = h;
        if (!far) return std::nullopt;
        Eigen::Vector3d normal = outer.quadric.gradient(far->point);
        normal -= normal.dot(tangent) * tangent;
        if (!(normal.norm() > 0.0) || normal.dot(radial) <= 0.0) return std::nullopt;
        return OuterPoint{far->point, normal.normalized()};
      };
      // The wall at the rim (a quarter of the smaller pad side inside the patches' end): the
      // outer point, and the wall's thickness there along the radial (a cap's or cone's mean
      // radius is not the rim's); no outer or inner wall there, no postures.
      const double rim_level =
          on_patch(rim, 0.25 * std::min(options.pad_width, options.pad_height));
      const std::optional<OuterPoint> at_rim = outer_point(rim_level);
      if (!at_rim) continue;
      const Eigen::Vector3d base = at_rim->point;
      std::optional<LineHit> inner_rim;
      for (const LineHit& h : intersect_line(
               bvh, inner_faces, outer.center + (rim_level - outer.center.dot(a)) * a, radial))
        if (h.t > 0.0 && (!inner_rim || h.t > inner_rim->t)) inner_rim = h;
      if (!inner_rim) continue;
      const double thickness = (base - inner_rim->point).dot(radial);
      if (!(thickness > 0.0)) continue;
      // The closing line runs from outside the outer wall to inside the inner one.
      const double reach = 2.0 * thickness + options.on_surface_distance;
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
        const double edge = mesh_rim(mesh, a, base, radial, tangent, across, reach, end, rim);
        std::array<std::optional<OuterPoint>, kWallLevels> outer_at;
        for (size_t l = 0; l < kWallLevels; ++l)
          outer_at[l] =
              outer_point(on_patch(edge - end * 0.25 * kWallLevelEighths[l] * half, half));
        // Tilted about the rim's tangent only approaching into the wall's end (wall.hpp).
        const int tilts = axial_approach.dot(a) != 0.0 ? kWallTiltQuarters : 0;
        for (int t = -tilts; t <= tilts; ++t) {
          const Eigen::AngleAxisd tilt(t * tilt_step, tangent);
          const Eigen::Vector3d approach = tilt * axial_approach;
          for (size_t l = 0; l < kWallLevels; ++l) {
            // The pad's centre eighths of its extent in from the mesh's rim (wall.hpp). The
            // contacts are looked for on the patches at the nearest level they cover, and
            // moved along the axis to the pad's (screening closes the pads onto the mesh).
            const double level = edge - end * 0.25 * kWallLevelEighths[l] * half;
            const double patch_level = on_patch(level, half);
            const Eigen::Vector3d shift = (level - patch_level) * a;
            const Eigen::Vector3d p =
                outer_at[l] ? outer_at[l]->point : Eigen::Vector3d(base + (patch_level - rim) * a);
            const Eigen::Vector3d closing =
                tilt * (outer_at[l] ? outer_at[l]->normal : Eigen::Vector3d(radial));
            std::optional<LineHit> ho, hi_hit;
            if (outer_at[l]) {
              ho =
                  nearest_between(intersect_line(bvh, outer_faces, p, closing), 0.0, -reach, reach);
              if (ho)
                hi_hit = nearest_between(intersect_line(bvh, inner_faces, p, closing), ho->t,
                                         ho->t - reach, ho->t);
            }
            Rejection rejection = Rejection::kNone;
            Eigen::Vector3d po = p, pi = p - thickness * closing;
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
