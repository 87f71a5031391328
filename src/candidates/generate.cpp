#include "quadgrasp/candidates/generate.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "posture.hpp"
#include "quadgrasp/candidates/wall.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/geometry/line_hits.hpp"

namespace quadgrasp {
namespace detail {

// Below this norm an approach axis orthogonalised against the closing axis is degenerate
// (the two were parallel).
constexpr double kDegenerateApproachNorm = 1e-6;
// Quadrics: the gradient of the canonical form a x^2 + b y^2 + c z^2 - 1, flipped for concave
// patches (the object lies outside the quadric there).
Eigen::Vector3d object_normal(const Surface& s, const Eigen::Vector3d& x) {
  if (s.is_plane_fit()) return s.plane().normal;
  const QuadricPart& q = s.quadric_part();
  const Eigen::Vector3d local = s.rotation.transpose() * (x - s.center);
  Eigen::Vector3d n = s.rotation * q.coefficients.cwiseProduct(local);
  if (!q.convex) n = -n;
  const double norm = n.norm();
  return norm > 0.0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
}

Contact make_contact(const Surface& s, const Eigen::Vector3d& p) {
  return Contact{s.id, p, object_normal(s, p)};
}

Candidate make_posture(CandidateKind kind, std::vector<int> surfaces, const Eigen::Vector3d& x,
                       const Eigen::Vector3d& approach, const Eigen::Vector3d& minus_x_point,
                       const Eigen::Vector3d& plus_x_point, std::vector<Contact> contacts,
                       Rejection rejection) {
  Candidate c;
  c.kind = kind;
  c.surfaces = std::move(surfaces);
  c.width = (plus_x_point - minus_x_point).norm();
  c.contacts = std::move(contacts);
  c.rejection = rejection;
  Eigen::Vector3d z = approach - approach.dot(x) * x;  // orthogonal to the closing axis
  const double norm = z.norm();
  Eigen::Matrix3d r;
  if (norm < kDegenerateApproachNorm) {
    if (c.rejection == Rejection::kNone) c.rejection = Rejection::kDegenerateApproach;
    z = x.unitOrthogonal();  // any rigid frame, so the pose stays well defined
  } else {
    z /= norm;
  }
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  c.tcp.linear() = r;
  c.tcp.translation() = 0.5 * (minus_x_point + plus_x_point);
  return c;
}

}  // namespace detail

namespace {

using detail::make_contact;
using detail::make_posture;

// m: reference points closer than this give no closing direction.
constexpr double kCoincidentPoints = 1e-9;

Eigen::Vector3d reference_point(const Surface& plane) {
  return plane.boundary_points.empty() ? plane.center : plane.boundary_centroid;
}

// The hit nearest to parameter t_ref along the line, if any.
std::optional<LineHit> nearest_hit(const std::vector<LineHit>& hits, double t_ref) {
  std::optional<LineHit> best;
  for (const LineHit& h : hits) {
    if (!best || std::abs(h.t - t_ref) < std::abs(best->t - t_ref)) best = h;
  }
  return best;
}

// The postures of a pair: patch a touched near ref_a, patch b near ref_b, the closing line
// through ref_a and ref_b in both senses, each approach axis in both senses.
std::vector<Candidate> pair_postures(const TriangleMesh& mesh, CandidateKind kind, const Surface& a,
                                     const Eigen::Vector3d& ref_a, const Surface& b,
                                     const Eigen::Vector3d& ref_b,
                                     const std::vector<Eigen::Vector3d>& approach_axes,
                                     Rejection pair_rejection) {
  std::vector<Candidate> out;
  const Eigen::Vector3d span = ref_b - ref_a;
  const double length = span.norm();
  const Eigen::Vector3d dir =
      length > kCoincidentPoints ? Eigen::Vector3d(span / length) : -a.plane().normal;
  Rejection rejection = pair_rejection;
  Eigen::Vector3d pa = ref_a;
  Eigen::Vector3d pb = ref_b;
  std::optional<LineHit> hit_a = nearest_hit(intersect_line(mesh, a.faces, ref_a, dir), 0.0);
  std::optional<LineHit> hit_b = nearest_hit(intersect_line(mesh, b.faces, ref_a, dir), length);
  std::vector<Contact> contacts;
  if (hit_a && hit_b) {
    pa = hit_a->point;
    pb = hit_b->point;
    contacts = {make_contact(a, pa), make_contact(b, pb)};
  } else if (rejection == Rejection::kNone) {
    rejection = Rejection::kMissedSurface;
  }
  const std::vector<int> ids = {a.id, b.id};
  for (int sense : {1, -1}) {
    const Eigen::Vector3d x = sense * dir;
    std::vector<Contact> ordered = contacts;
    if (sense < 0) std::reverse(ordered.begin(), ordered.end());
    const Eigen::Vector3d& minus_x = sense > 0 ? pa : pb;
    const Eigen::Vector3d& plus_x = sense > 0 ? pb : pa;
    for (const Eigen::Vector3d& axis : approach_axes) {
      for (int approach_sense : {1, -1}) {
        out.push_back(
            make_posture(kind, ids, x, approach_sense * axis, minus_x, plus_x, ordered, rejection));
      }
    }
  }
  return out;
}

// Postures across one quadric patch through `through` along closing axis x: the outermost
// hits each side are the contacts.
void single_postures(const TriangleMesh& mesh, CandidateKind kind, const Surface& s,
                     const Eigen::Vector3d& through, const Eigen::Vector3d& x,
                     const std::vector<Eigen::Vector3d>& approach_axes,
                     std::vector<Candidate>& out) {
  const std::vector<LineHit> hits = intersect_line(mesh, s.faces, through, x);
  Eigen::Vector3d minus_x = through;
  Eigen::Vector3d plus_x = through;
  std::vector<Contact> contacts;
  Rejection rejection = Rejection::kNone;
  if (!hits.empty() && hits.front().t < 0.0 && hits.back().t > 0.0) {
    minus_x = hits.front().point;
    plus_x = hits.back().point;
    contacts = {make_contact(s, minus_x), make_contact(s, plus_x)};
  } else {
    rejection = Rejection::kMissedSurface;
  }
  for (const Eigen::Vector3d& axis : approach_axes) {
    for (int approach_sense : {1, -1}) {
      out.push_back(make_posture(kind, {s.id}, x, approach_sense * axis, minus_x, plus_x, contacts,
                                 rejection));
    }
  }
}

bool all_positive(const Eigen::Vector3d& v, int count) {
  for (int i = 0; i < count; ++i) {
    if (!(v[i] > 0.0)) return false;
  }
  return true;
}

}  // namespace

std::string to_string(CandidateKind kind) {
  switch (kind) {
    case CandidateKind::kEllipsoidPlane:
      return "ellipsoid-plane";
    case CandidateKind::kCylinderPlane:
      return "cylinder-plane";
    case CandidateKind::kPlanePlane:
      return "plane-plane";
    case CandidateKind::kEllipsoid:
      return "ellipsoid";
    case CandidateKind::kCylinder:
      return "cylinder";
    case CandidateKind::kHyperboloid:
      return "hyperboloid";
    case CandidateKind::kWall:
      return "wall";
    case CandidateKind::kAntipodal:
      return "antipodal";
  }
  return "unknown";
}

std::string to_string(Rejection rejection) {
  switch (rejection) {
    case Rejection::kNone:
      return "none";
    case Rejection::kOffSurface:
      return "off_surface";
    case Rejection::kNoOverlap:
      return "no_overlap";
    case Rejection::kMissedSurface:
      return "missed_surface";
    case Rejection::kDegenerateApproach:
      return "degenerate_approach";
    case Rejection::kTooNarrow:
      return "too_narrow";
    case Rejection::kTooWide:
      return "too_wide";
    case Rejection::kBelowSupport:
      return "below_support";
    case Rejection::kCollision:
      return "collision";
  }
  return "unknown";
}

std::string to_string(Placement placement) {
  return placement == Placement::kPaper ? "paper" : "searched";
}

std::vector<Candidate> quadric_plane_candidates(const TriangleMesh& mesh, const Surface& plane,
                                                const Surface& quadric,
                                                const CandidateOptions& options) {
  if (plane.type != SurfaceType::kPlane) return {};
  const bool ellipsoid = quadric.type == SurfaceType::kEllipsoid;
  const bool cylinder = quadric.type == SurfaceType::kEllipticCylinder;
  if (!ellipsoid && !cylinder) return {};
  const QuadricPart& shape = quadric.quadric_part();
  const PlanePart& flat = plane.plane();
  const Eigen::Vector3d& coeff = shape.coefficients;
  if (!all_positive(coeff, ellipsoid ? 3 : 2)) return {};

  // Wanted: the quadric point whose object normal is -n_p. In the canonical frame the
  // quadric's own outward normal at x is D x (D = diag(a, b, c)); concave patches flip it.
  Eigen::Vector3d m = quadric.rotation.transpose() * (-flat.normal);
  if (!shape.convex) m = -m;
  const Eigen::Vector3d g_p = reference_point(plane);
  Eigen::Vector3d local;
  if (ellipsoid) {
    // D x = m / t with x^T D x = 1  =>  x = t D^-1 m, t = 1 / sqrt(m^T D^-1 m).
    const Eigen::Vector3d dinv_m = m.cwiseQuotient(coeff);
    local = dinv_m / std::sqrt(m.dot(dinv_m));
  } else {
    // Normal -n_p exists only if it is (nearly) perpendicular to the axis (canonical z);
    // then along the line x_xy = t D^-1 m_xy, z free: take z nearest g_p, within the patch.
    if (std::abs(m.z()) > std::sin(options.parallel_tolerance)) return {};
    Eigen::Vector3d m_xy(m.x(), m.y(), 0.0);
    m_xy.normalize();
    const Eigen::Vector3d dinv_m(m_xy.x() / coeff.x(), m_xy.y() / coeff.y(), 0.0);
    local = dinv_m / std::sqrt(m_xy.dot(dinv_m));
    const double z = quadric.rotation.col(2).dot(g_p - quadric.center);
    local.z() = std::clamp(z, shape.axis_min, std::max(shape.axis_min, shape.axis_max));
  }
  const Eigen::Vector3d p_e = quadric.center + quadric.rotation * local;

  // The perpendicular from p_e toward the plane must meet the quadric's own cluster near p_e.
  Rejection rejection = Rejection::kNone;
  const std::optional<LineHit> foot =
      nearest_hit(intersect_line(mesh, quadric.faces, p_e, flat.normal), 0.0);
  if (!foot || std::abs(foot->t) > options.on_surface_distance) {
    rejection = Rejection::kOffSurface;
  }
  const BoundaryEllipse& e = flat.boundary_ellipse;
  return pair_postures(mesh,
                       ellipsoid ? CandidateKind::kEllipsoidPlane : CandidateKind::kCylinderPlane,
                       plane, g_p, quadric, p_e, {e.major_axis, e.minor_axis}, rejection);
}

std::vector<Candidate> plane_plane_candidates(const TriangleMesh& mesh, const Surface& first,
                                              const Surface& second,
                                              const CandidateOptions& options) {
  if (first.type != SurfaceType::kPlane || second.type != SurfaceType::kPlane) return {};
  const PlanePart& p1 = first.plane();
  const PlanePart& p2 = second.plane();
  if (p1.normal.dot(p2.normal) > -std::cos(options.parallel_tolerance)) return {};
  const Eigen::Vector3d g1 = reference_point(first);
  const Eigen::Vector3d g2 = reference_point(second);
  const Eigen::Vector3d m_p = 0.5 * (g1 + g2);
  // Overlap: the perpendiculars from m_p onto both planes land on both clusters.
  Rejection rejection = Rejection::kNone;
  if (intersect_line(mesh, first.faces, m_p, p1.normal).empty() ||
      intersect_line(mesh, second.faces, m_p, p2.normal).empty()) {
    rejection = Rejection::kNoOverlap;
  }
  const BoundaryEllipse& e1 = p1.boundary_ellipse;
  const BoundaryEllipse& e2 = p2.boundary_ellipse;
  return pair_postures(mesh, CandidateKind::kPlanePlane, first, g1, second, g2,
                       {e1.major_axis, e1.minor_axis, e2.major_axis, e2.minor_axis}, rejection);
}

std::vector<Candidate> single_surface_candidates(const TriangleMesh& mesh, const Surface& s,
                                                 const CandidateOptions& options) {
  std::vector<Candidate> out;
  if (s.is_plane_fit() || !s.convex()) return out;
  const QuadricPart& q = s.quadric_part();
  const Eigen::Matrix3d& r = s.rotation;
  if (s.type == SurfaceType::kEllipsoid && all_positive(q.coefficients, 3)) {
    for (int i = 0; i < 3; ++i) {
      single_postures(mesh, CandidateKind::kEllipsoid, s, s.center, r.col(i),
                      {r.col((i + 1) % 3), r.col((i + 2) % 3)}, out);
    }
  } else if (s.type == SurfaceType::kEllipticCylinder && all_positive(q.coefficients, 2)) {
    const int n = std::max(options.cylinder_positions, 0);
    for (int k = 0; k < n; ++k) {
      const double along = q.axis_min + (k + 0.5) / n * (q.axis_max - q.axis_min);
      const Eigen::Vector3d through = s.center + along * r.col(2);
      for (int i = 0; i < 2; ++i) {
        single_postures(mesh, CandidateKind::kCylinder, s, through, r.col(i),
                        {r.col(1 - i), r.col(2)}, out);
      }
    }
  } else if (s.type == SurfaceType::kHyperboloidOneSheet && all_positive(q.coefficients, 2)) {
    for (int i = 0; i < 2; ++i) {
      single_postures(mesh, CandidateKind::kHyperboloid, s, s.center, r.col(i),
                      {r.col(1 - i), r.col(2)}, out);
    }
  }
  return out;
}

std::vector<Candidate> generate_candidates(const MeshBvh& bvh, const std::vector<Surface>& surfaces,
                                           const CandidateOptions& options) {
  const TriangleMesh& mesh = bvh.mesh();
  if (options.max_surfaces > 0 && surfaces.size() > options.max_surfaces)
    throw WorkLimitError(std::to_string(surfaces.size()) + " surfaces, more than the bound of " +
                         std::to_string(options.max_surfaces) +
                         " (--max-surfaces; a coarser --tolerance gives fewer)");
  std::vector<Candidate> out;
  auto append = [&out, &options](std::vector<Candidate>&& more) {
    out.insert(out.end(), std::make_move_iterator(more.begin()),
               std::make_move_iterator(more.end()));
    if (options.max_postures > 0 && out.size() > options.max_postures)
      throw WorkLimitError("more than " + std::to_string(options.max_postures) +
                           " grasp postures (--max-postures; a coarser --tolerance gives fewer "
                           "surfaces and postures)");
  };
  if (options.pairs) {
    for (size_t i = 0; i < surfaces.size(); ++i) {
      for (size_t j = i + 1; j < surfaces.size(); ++j) {
        append(plane_plane_candidates(mesh, surfaces[i], surfaces[j], options));
      }
    }
    for (const Surface& plane : surfaces) {
      if (plane.type != SurfaceType::kPlane) continue;
      for (const Surface& quadric : surfaces) {
        append(quadric_plane_candidates(mesh, plane, quadric, options));
      }
    }
  }
  if (options.single_surfaces) {
    for (const Surface& s : surfaces) append(single_surface_candidates(mesh, s, options));
  }
  if (options.walls) {
    for (const Surface& outer : surfaces)
      for (const Surface& inner : surfaces) append(wall_candidates(bvh, outer, inner, options));
  }
  return out;
}

std::vector<Candidate> generate_candidates(const TriangleMesh& mesh,
                                           const std::vector<Surface>& surfaces,
                                           const CandidateOptions& options) {
  return generate_candidates(build_mesh_bvh(mesh), surfaces, options);
}

}  // namespace quadgrasp
