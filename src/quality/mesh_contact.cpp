#include "quadgrasp/quality/mesh_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "contact_setup.hpp"
#include "quadgrasp/quality/curvature.hpp"

namespace quadgrasp {
namespace {

// A contact region narrower than this fraction of the sampled window (either side) is
// sampled again on a window around it, at most kMaxRefinements times, so that it keeps
// about kPadGapRays * kRefineFraction samples across.
constexpr double kRefineFraction = 0.5;
constexpr int kMaxRefinements = 2;
// The closed form stands for the mesh under the pad where the two gaps agree within this
// fraction of the indentation (the pressures then agree within it too; issue 13's 2%).
constexpr double kClosedFormAgreement = 0.02;
// Cells within this fraction of the rubber's thickness of the first touch are where a
// crushed pad presses rigidly.
constexpr double kRigidTouch = 0.01;
// Relative margin on the indentation's upper bound: far above the root finder's 2^-44 and the
// bound's rounding, so the bound is never below the delta solved for.
constexpr double kBoundMargin = 1e-6;
// Relative slack on "inside the closed form's contact region" (its gap below delta).
constexpr double kRegionSlack = 1e-9;
// A cell whose compression is below this fraction of the indentation carries no pressure:
// its gap equals delta up to rounding (a recessed lid exactly as deep as the rubber is thick,
// under a crushed pad), and it is not contact area.
constexpr double kContactRoundoff = 1e-9;

// The gap of a ray that meets no face.
constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Whether any ray of the field meets a face (hits() > 0, stopping at the first).
bool any_hit(const GapField& g) {
  return std::any_of(g.face.begin(), g.face.end(), [](int f) { return f >= 0; });
}

struct Region {
  int i_lo = 0, i_hi = -1, j_lo = 0, j_hi = -1;  // cells with p > 0 (inclusive)
};

size_t cell(const GapField& g, int i, int j) {
  return static_cast<size_t>(i) * static_cast<size_t>(g.nv) + static_cast<size_t>(j);
}

// delta with sum_i max(0, delta - h_i) = volume over the sorted gaps h (exact: the sum is
// piecewise linear in delta).
double solve_delta(const std::vector<double>& sorted_h, double volume) {
  double sum = 0.0;
  for (size_t m = 0; m < sorted_h.size(); ++m) {
    sum += sorted_h[m];
    const double delta = (volume + sum) / static_cast<double>(m + 1);
    if (m + 1 == sorted_h.size() || delta <= sorted_h[m + 1]) return delta;
  }
  return 0.0;
}

// Slope of the gap at a cell of gap c between neighbours lo and hi (step apart) along one grid
// axis: the one-sided differences' minmod (the smaller when they agree in sign, else 0), so a
// step (a rim's edge) reads as flat on its flat side; 0 where a neighbour has no hit.
double slope(double lo, double c, double hi, double step) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return 0.0;
  const double back = (c - lo) / step, ahead = (hi - c) / step;
  if (back * ahead <= 0.0) return 0.0;
  return std::abs(back) < std::abs(ahead) ? back : ahead;
}

// The area where the gap is below delta: each cell's share under the gap's linear model in
// the cell (exact for a gap linear across the cell along one axis), so the region's border
// is located within a cell rather than rounded to whole cells.
double contact_area(const GapField& g, double g_min, double delta) {
  double cells = 0.0;
  const size_t row = static_cast<size_t>(g.nv);  // the step of i in the cell index
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      const size_t k = cell(g, i, j);
      const double h = g.gap[k] - g_min;
      if (!std::isfinite(h)) continue;
      // A cell on the grid's border lacks a neighbour along that axis: no slope there.
      const double su =
          i > 0 && i + 1 < g.nu ? slope(g.gap[k - row], g.gap[k], g.gap[k + row], g.du) : 0.0;
      const double sv =
          j > 0 && j + 1 < g.nv ? slope(g.gap[k - 1], g.gap[k], g.gap[k + 1], g.dv) : 0.0;
      const double spread = std::abs(su) * g.du + std::abs(sv) * g.dv;
      if (spread > 0.0)
        cells += std::clamp(0.5 + (delta - h) / spread, 0.0, 1.0);
      else
        cells += h < delta * (1.0 - kContactRoundoff) ? 1.0 : 0.0;
    }
  return cells * g.cell_area();
}

// The pressure over a field before its extent (torsion radius, area) is measured: what a
// refinement reads to choose the next window, which is then solved instead.
struct Pressed {
  ContactPressure p;
  double g_min = 0.0;   // m, the field's least gap
  double weight = 0.0;  // m, the compressions' sum
};

// The pressure over the field, p_k = stiffness * weights[k] (weights: m, the compression),
// without torsion_radius and area (measure_extent).
Pressed press_gaps(const GapField& g, double stiffness, double force, double rubber, Region& region,
                   std::vector<double>& weights) {
  const double g_min = g.min_gap();
  if (!std::isfinite(g_min)) throw std::invalid_argument("no mesh under the pad");
  std::vector<double> h;
  h.reserve(g.gap.size());
  for (double x : g.gap)
    if (std::isfinite(x)) h.push_back(x - g_min);
  std::sort(h.begin(), h.end());
  const double volume = force / (stiffness * g.cell_area());
  double delta = solve_delta(h, volume);
  const bool crushed = delta > rubber;
  if (crushed) delta = rubber;
  weights.resize(g.gap.size());  // every entry is written below
  double carried = 0.0;
  int rigid = 0;
  for (size_t k = 0; k < g.gap.size(); ++k) {
    // A cell without a hit (gap +inf) would get max(0, -inf) = +0, add +0 to the (non-negative)
    // sum and not count as rigid: written directly.
    if (g.gap[k] == kNoHit) {
      weights[k] = 0.0;
      continue;
    }
    weights[k] = std::max(0.0, delta - (g.gap[k] - g_min));
    carried += weights[k];
    rigid += g.gap[k] - g_min <= kRigidTouch * rubber ? 1 : 0;
  }
  if (crushed) {
    // The rubber is compressed through where the pad first touches: the finger behind it
    // presses the object rigidly there and carries what the rubber does not.
    for (size_t k = 0; k < g.gap.size(); ++k)
      if (g.gap[k] - g_min <= kRigidTouch * rubber) weights[k] += (volume - carried) / rigid;
  }
  ContactPressure p;
  p.model = PressureModel::kMesh;
  p.closed_form = false;
  p.stiffness = stiffness;
  p.force = force;
  p.delta = delta;
  double weight = 0.0, peak = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  region = Region{g.nu, -1, g.nv, -1};
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      const double w = weights[cell(g, i, j)];
      if (!(w > 0.0)) continue;
      weight += w;
      peak = std::max(peak, w);
      first += w * g.cell_center(i, j);
      region.i_lo = std::min(region.i_lo, i);
      region.i_hi = std::max(region.i_hi, i);
      region.j_lo = std::min(region.j_lo, j);
      region.j_hi = std::max(region.j_hi, j);
    }
  p.peak_pressure = stiffness * peak;
  p.center = first / weight;
  p.semi_axes = Eigen::Vector2d(0.5 * (region.i_hi - region.i_lo + 1) * g.du,
                                0.5 * (region.j_hi - region.j_lo + 1) * g.dv);
  p.clipped = crushed || region.i_lo == 0 || region.j_lo == 0 || region.i_hi == g.nu - 1 ||
              region.j_hi == g.nv - 1;
  return Pressed{p, g_min, weight};
}

// press_gaps's pressure with its torsion radius and contact area.
ContactPressure measure_extent(const GapField& g, const Pressed& pressed, const Region& region,
                               const std::vector<double>& weights) {
  ContactPressure p = pressed.p;
  double distance = 0.0;
  for (int i = region.i_lo; i <= region.i_hi; ++i)
    for (int j = region.j_lo; j <= region.j_hi; ++j) {
      const double w = weights[cell(g, i, j)];
      if (w > 0.0) distance += w * (g.cell_center(i, j) - p.center).norm();
    }
  p.torsion_radius = distance / pressed.weight;
  p.area = contact_area(g, pressed.g_min, p.delta);
  return p;
}

ContactPressure solve_gaps(const GapField& g, double stiffness, double force, double rubber,
                           Region& region, std::vector<double>& weights) {
  const Pressed pressed = press_gaps(g, stiffness, force, rubber, region, weights);
  return measure_extent(g, pressed, region, weights);
}

struct Sampled {
  GapField full;               // the whole pad
  GapField field;              // the last window sampled
  double full_min_gap = 0.0;   // m, full.min_gap()
  double field_min_gap = 0.0;  // m, field.min_gap()
  Region region;               // the field's cells with weights > 0 (press_gaps)
  ContactPressure pressure;
  double rubber = 0.0;          // m, the rubber's thickness
  std::vector<double> weights;  // m, each cell's compression (pressure / stiffness)
};

std::optional<Sampled> sample(const MeshBvh& bvh, const PadPlane& pad, double stiffness,
                              double force, double behind, double ahead) {
  Sampled s;
  s.rubber = ahead;
  s.full = pad_gap_field(bvh, pad, behind, ahead);
  if (!any_hit(s.full)) return std::nullopt;
  s.field = s.full;
  Region region;
  // A field refined on a finer window is solved again there: its extent is measured only for
  // the field kept.
  Pressed pressed = press_gaps(s.field, stiffness, force, s.rubber, region, s.weights);
  s.full_min_gap = pressed.g_min;
  for (int step = 0; step < kMaxRefinements; ++step) {
    const GapField& g = s.field;
    const double width = (region.i_hi - region.i_lo + 3) * g.du;
    const double height = (region.j_hi - region.j_lo + 3) * g.dv;
    if (width >= kRefineFraction * g.nu * g.du && height >= kRefineFraction * g.nv * g.dv) break;
    // One cell beyond the region each side: the region's true border lies there.
    const Eigen::Vector2d lo(std::max(-pad.half_u, g.u0 + (region.i_lo - 1) * g.du),
                             std::max(-pad.half_v, g.v0 + (region.j_lo - 1) * g.dv));
    const Eigen::Vector2d hi(std::min(pad.half_u, g.u0 + (region.i_hi + 2) * g.du),
                             std::min(pad.half_v, g.v0 + (region.j_hi + 2) * g.dv));
    GapField finer = pad_gap_field(bvh, pad, lo, hi, kPadGapRays, kPadGapRays, behind, ahead);
    if (!any_hit(finer)) break;
    s.field = std::move(finer);
    pressed = press_gaps(s.field, stiffness, force, s.rubber, region, s.weights);
  }
  s.field_min_gap = pressed.g_min;
  s.region = region;
  s.pressure = measure_extent(s.field, pressed, region, s.weights);
  return s;
}

// Whether the grid's cell centres increase strictly along each axis (they do for any grid a
// pad samples: the steps are far above the coordinates' rounding).
bool strictly_increasing_centers(const GapField& g) {
  for (int i = 1; i < g.nu; ++i)
    if (!(g.cell_center(i, 0).x() > g.cell_center(i - 1, 0).x())) return false;
  for (int j = 1; j < g.nv; ++j)
    if (!(g.cell_center(0, j).y() > g.cell_center(0, j - 1).y())) return false;
  return true;
}

// The support of the cells that carry pressure, in the field's (u, v), ties broken about the
// centre of pressure `center` (same coordinates); each point's index is its cell. `r` bounds
// the cells with weights > 0 (press_gaps' region): the cells outside it offer nothing.
RegionSupportAccumulator touched_support(const GapField& g, const std::vector<double>& weights,
                                         const Eigen::Vector2d& center, const Region& r) {
  RegionSupportAccumulator support;
  support.origin = center;
  const auto offer = [&](int i, int j) {
    const size_t k = cell(g, i, j);
    if (weights[k] > 0.0) support.add(g.cell_center(i, j), static_cast<int>(k));
  };
  // The accumulator keeps, per direction (+-u, +-v), the first cell of those reaching farthest (the
  // nearest its line among them): with the centres increasing along each axis, those cells lie
  // on the pressed cells' first or last row or column, so only the cells there are offered, in
  // the same order (the others change no choice).
  const bool border_only = strictly_increasing_centers(g);
  for (int i = r.i_lo; i <= r.i_hi; ++i) {
    if (border_only && i != r.i_lo && i != r.i_hi) {
      offer(i, r.j_lo);
      if (r.j_hi != r.j_lo) offer(i, r.j_hi);
      continue;
    }
    for (int j = r.j_lo; j <= r.j_hi; ++j) offer(i, j);
  }
  return support;
}

MeshPressure to_mesh_pressure(const TriangleMesh& mesh, const PadPlane& pad, const Sampled& s) {
  const GapField& g = s.field;
  MeshPressure m;
  m.pressure = s.pressure;
  // The first cell of the least gap, whose gap is min_gap()'s value (the first of the least
  // too): the first cell whose gap equals it.
  size_t touch = 0;
  while (touch + 1 < g.gap.size() && !(g.gap[touch] == s.field_min_gap)) ++touch;
  m.touch_gap = g.gap[touch];
  const int ti = static_cast<int>(touch / static_cast<size_t>(g.nv));
  const int tj = static_cast<int>(touch % static_cast<size_t>(g.nv));
  m.first_touch_uv = g.cell_center(ti, tj);
  auto point = [&](const Eigen::Vector2d& uv, double gap) -> Eigen::Vector3d {
    return pad.center + uv.x() * pad.axis_u + uv.y() * pad.axis_v + gap * pad.closing;
  };
  m.first_touch = point(m.first_touch_uv, m.touch_gap);
  Eigen::Vector3d cop = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  double weight = 0.0;
  // Neighbouring cells mostly hit the same face: its normal is kept from the last cell.
  int normal_face = -1;
  Eigen::Vector3d face_n = Eigen::Vector3d::Zero();
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      const size_t k = cell(g, i, j);
      const double w = s.weights[k];
      if (!(w > 0.0)) continue;
      weight += w;
      cop += w * point(g.cell_center(i, j), g.gap[k]);
      if (g.face[k] != normal_face) {
        normal_face = g.face[k];
        face_n = face_normal(mesh, normal_face);
      }
      normal += w * face_n;
      // Sorted and made unique below: a repeat of the last face pushed changes nothing.
      if (m.faces.empty() || m.faces.back() != g.face[k]) m.faces.push_back(g.face[k]);
    }
  m.center_of_pressure = cop / weight;
  const RegionSupportAccumulator support =
      touched_support(g, s.weights, s.pressure.center, s.region);
  for (size_t d = 0; d < m.region_support.size(); ++d) {
    const size_t k = static_cast<size_t>(support.index[d]);
    m.region_support[d] = point(support.points[d], g.gap[k]);
  }
  m.normal =
      normal.norm() > 0.0 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d(-pad.closing);
  m.pressure.center -= m.first_touch_uv;
  std::sort(m.faces.begin(), m.faces.end());
  m.faces.erase(std::unique(m.faces.begin(), m.faces.end()), m.faces.end());
  return m;
}

// Tangent axes at a normal from the pad's axes (Gram-Schmidt, u first, u x v = n).
void tangents(const Eigen::Vector3d& n, const Eigen::Vector3d& pad_u, Eigen::Vector3d& u,
              Eigen::Vector3d& v) {
  u = pad_u - pad_u.dot(n) * n;
  u = u.norm() > 1e-9 ? Eigen::Vector3d(u.normalized()) : n.unitOrthogonal();
  v = n.cross(u);
}

// The pad rectangle in the (u, v) tangent coordinates about `origin`.
PadRectangle pad_rectangle(const PadFrame& pad, const Eigen::Vector3d& origin,
                           const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const Eigen::Vector3d offset = pad.center - origin;
  const double ou = offset.dot(u), ov = offset.dot(v);
  return PadRectangle{ou - pad.half_u, ou + pad.half_u, ov - pad.half_v, ov + pad.half_v};
}

// A point's coordinates in the contact's tangent plane, about the contact point.
Eigen::Vector2d tangent_coordinates(const RatedContact& r, const Eigen::Vector3d& x) {
  const Eigen::Vector3d offset = x - r.position;
  return {offset.dot(r.tangent_u), offset.dot(r.tangent_v)};
}

RatedContact from_mesh(const MeshPressure& m, const GraspContact& contact, const PadFrame& pad) {
  RatedContact r;
  if (contact.surface) {
    r.surface_id = contact.surface->id;
    r.surface_type = contact.surface->type;
  }
  r.position = m.first_touch;
  r.normal = m.normal;
  tangents(r.normal, pad.axis_u, r.tangent_u, r.tangent_v);
  r.pad = pad_rectangle(pad, r.position, r.tangent_u, r.tangent_v);
  r.pressure = m.pressure;
  r.center_of_pressure = m.center_of_pressure;
  r.pressure.center = tangent_coordinates(r, r.center_of_pressure);
  for (size_t d = 0; d < m.region_support.size(); ++d)
    r.pressure.support[d] = tangent_coordinates(r, m.region_support[d]);
  return r;
}

double fit_distance(const Surface& s, const Eigen::Vector3d& x) {
  const double gradient = s.quadric.gradient(x).norm();
  return gradient > 0.0 ? std::abs(s.quadric.value(x)) / gradient
                        : std::numeric_limits<double>::infinity();
}

// The gap of the closed form's local shape at tangent coordinates y (the parts the model uses).
double model_gap(const RatedContact& r, const LocalShape& shape, const Eigen::Vector2d& y) {
  switch (r.pressure.model) {
    case PressureModel::kUniform:
      return 0.0;
    case PressureModel::kParabolicCylinder: {
      const Eigen::Vector2d d1 = shape.directions.col(0);
      const double across = d1.dot(y);
      return 0.5 * shape.curvatures(0) * across * across;
    }
    default:
      return 0.5 * y.dot(shape.hessian * y);
  }
}

// The fit's gap under the pad's centre: where the fitted contact lies along the closing.
double fit_gap_under(const GraspContact& contact, const PadPlane& plane) {
  return (contact.position - plane.center).dot(plane.closing);
}

// How far the mesh's first touch lies from the fit's (m): lies_on_patch's first test.
double first_touch_mismatch(const GraspContact& contact, const Sampled& s, const PadPlane& plane) {
  return std::abs(s.full_min_gap - fit_gap_under(contact, plane));
}

// Whether the closed form's contact region lies wholly on the fitted patch: every sample in it
// hits the patch's faces within the fit tolerance, and the pad first touches the mesh where
// it touches the fit.
bool lies_on_patch(const GraspContact& contact, const RatedContact& fitted, const Sampled& s,
                   const PadPlane& plane, const PadFrame& pad, const MeshContactContext& ctx) {
  const Surface& surface = *contact.surface;
  // The paper's closed forms are for a pad pressed on a convex patch at the fitted point.
  if (!surface.convex() || !(fitted.pressure.delta > 0.0)) return false;
  const double fit_gap = fit_gap_under(contact, plane);
  const double agreement = kClosedFormAgreement * fitted.pressure.delta;
  if (first_touch_mismatch(contact, s, plane) > agreement) return false;
  const LocalShape shape =
      surface_local_shape(surface, fitted.position, fitted.normal, pad.axis_u, pad.axis_v);
  const GapField& g = s.full;
  const double delta = fitted.pressure.delta * (1.0 + kRegionSlack);
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      const Eigen::Vector2d uv = g.cell_center(i, j);
      const Eigen::Vector3d p = plane.center + uv.x() * plane.axis_u + uv.y() * plane.axis_v;
      const Eigen::Vector3d d = p - fitted.position;
      const Eigen::Vector2d y(d.dot(shape.tangent_u), d.dot(shape.tangent_v));
      if (!(model_gap(fitted, shape, y) < delta)) continue;  // outside the closed form's region
      const size_t k = cell(g, i, j);
      const int f = g.face[k];
      if (f < 0 || ctx.face_surface[static_cast<size_t>(f)] != surface.id) return false;
      if (fit_distance(surface, p + g.gap[k] * plane.closing) > ctx.fit_tolerance) return false;
      // The mesh's gap against the closed form's, relative to the indentation: the pressure
      // the closed form puts there is off by k times the difference.
      if (std::abs(g.gap[k] - fit_gap - model_gap(fitted, shape, y)) > agreement) return false;
    }
  return true;
}

// lies_on_patch's first two tests (delta > 0, first_touch_mismatch) with delta's upper bound
// (pressure.hpp) in place of delta:
// where they fail so, they fail with delta, and the closed form need not be solved (a
// numerical solve where the pad clips its region).
bool first_touch_disagrees(const GraspContact& contact, const detail::ContactSetup& setup,
                           const Sampled& s, const PadPlane& plane, double stiffness,
                           double force) {
  const double bound =
      indentation_upper_bound(setup.model, setup.hessian, setup.contact.pad, stiffness, force) *
      (1.0 + kBoundMargin);
  if (!(bound > 0.0)) return true;
  return first_touch_mismatch(contact, s, plane) > kClosedFormAgreement * bound;
}

// A plane's uniform pressure acts only where the plane's faces lie under the pad.
void uniform_on_patch(RatedContact& r, const Surface& plane_surface, const PadPlane& plane,
                      const MeshContactContext& ctx, double behind, double ahead) {
  GapField g = pad_gap_field(*ctx.bvh, plane, behind, ahead);
  int covered = 0;
  for (size_t k = 0; k < g.gap.size(); ++k) {
    const bool on =
        g.face[k] >= 0 && ctx.face_surface[static_cast<size_t>(g.face[k])] == plane_surface.id;
    g.gap[k] = on ? 0.0 : std::numeric_limits<double>::infinity();
    covered += on ? 1 : 0;
  }
  if (covered == static_cast<int>(g.gap.size()) || covered == 0) return;
  Region region;
  std::vector<double> weights;
  ContactPressure p = solve_gaps(g, r.pressure.stiffness, r.pressure.force,
                                 std::numeric_limits<double>::infinity(), region, weights);
  p.model = PressureModel::kUniform;
  p.clipped = true;
  // Points of the pad's face, onto the plane's tangent plane at the contact.
  auto on_plane = [&](const Eigen::Vector2d& uv) -> Eigen::Vector3d {
    const Eigen::Vector3d x = plane.center + uv.x() * plane.axis_u + uv.y() * plane.axis_v;
    return x - (x - r.position).dot(r.normal) * r.normal;
  };
  const RegionSupportAccumulator support = touched_support(g, weights, p.center, region);
  r.center_of_pressure = on_plane(p.center);
  p.center = tangent_coordinates(r, r.center_of_pressure);
  for (size_t d = 0; d < p.support.size(); ++d)
    p.support[d] = tangent_coordinates(r, on_plane(support.points[d]));
  r.pressure = p;
}

}  // namespace

MeshContactContext make_mesh_contact_context(const MeshBvh& bvh,
                                             const std::vector<Surface>& surfaces,
                                             ContactModel model, double fit_tolerance,
                                             double behind) {
  const TriangleMesh& mesh = bvh.mesh();
  MeshContactContext c;
  c.bvh = &bvh;
  c.model = model;
  c.fit_tolerance = fit_tolerance;
  c.behind = behind;
  c.face_surface.assign(static_cast<size_t>(mesh.face_count()), -1);
  for (const Surface& s : surfaces)
    for (int f : s.faces)
      if (f >= 0 && f < mesh.face_count()) c.face_surface[static_cast<size_t>(f)] = s.id;
  return c;
}

PadPlane pad_plane(const PadFrame& pad) {
  return PadPlane{pad.center, pad.axis_u, pad.axis_v, pad.closing, pad.half_u, pad.half_v};
}

std::optional<MeshPressure> mesh_pressure(const MeshBvh& bvh, const PadPlane& pad, double stiffness,
                                          double force, double behind, double ahead) {
  if (!(stiffness > 0.0) || !(force > 0.0))
    throw std::invalid_argument("pad stiffness and grip force must be positive");
  const std::optional<Sampled> s = sample(bvh, pad, stiffness, force, behind, ahead);
  if (!s) return std::nullopt;
  return to_mesh_pressure(bvh.mesh(), pad, *s);
}

RatedContact rate_contact_on_mesh(const GraspContact& contact, const PadFrame& pad,
                                  const Gripper& gripper, const MeshContactContext& ctx) {
  if (ctx.bvh == nullptr) throw std::invalid_argument("mesh contact context has no mesh");
  const PadPlane plane = pad_plane(pad);
  const double stiffness = gripper.pad_modulus / gripper.pad_thickness;
  const double ahead = gripper.pad_thickness;
  const Surface* s = contact.surface;
  if (ctx.model == ContactModel::kFitted && s != nullptr) {
    RatedContact r = rate_contact(contact, pad, gripper);
    if (s != nullptr && s->type == SurfaceType::kPlane)
      uniform_on_patch(r, *s, plane, ctx, ctx.behind, ahead);
    return r;
  }
  const std::optional<Sampled> sampled =
      sample(*ctx.bvh, plane, stiffness, gripper.grip_force, ctx.behind, ahead);
  if (!sampled) {
    if (s == nullptr) throw std::invalid_argument("no surface and no mesh under the pad");
    return rate_contact(contact, pad, gripper);  // nothing under the pad: the fit
  }
  // lies_on_patch keeps only a convex patch's closed form: for any other, the fit's own
  // (numerical) pressure solve would be thrown away; so too where its first test fails even
  // with the indentation's upper bound.
  if (s != nullptr && is_graspable(s->type) && s->convex()) {
    const detail::ContactSetup setup = detail::contact_setup(contact, pad, gripper);
    if (!first_touch_disagrees(contact, setup, *sampled, plane, stiffness, gripper.grip_force)) {
      RatedContact fitted = detail::with_pressure(setup, gripper);
      if (lies_on_patch(contact, fitted, *sampled, plane, pad, ctx)) return fitted;
    }
  }
  return from_mesh(to_mesh_pressure(ctx.bvh->mesh(), plane, *sampled), contact, pad);
}

}  // namespace quadgrasp
