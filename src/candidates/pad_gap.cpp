#include "quadgrasp/candidates/pad_gap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace quadgrasp {
namespace {

// A ray on a shared edge counts for both triangles (the nearer wins): barycentric slack.
constexpr double kEdgeSlack = 1e-12;

// m: how far the tree's bounds reach beyond a box or face, so that rounding never skips one
// that writes a ray. A written depth lies within the face's corner depths up to the barycentric
// slack (1e-12 of a face's depth span, under a metre) and the rounding of products of metre-scale
// coordinates (~1e-16 m); a nanometre is far above both and far below any gap that matters.
constexpr double kBoundSlack = 1e-9;
// A node is turned away from the pad when even its least unit normal . closing exceeds this:
// far above the rounding of a normalised area vector (1e-16), so no face the exact sign test
// (area vector . closing < 0) would see is skipped.
constexpr double kTurnedAwaySlack = 1e-9;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The grid of the window (gap and face left empty).
GapField empty_grid(const Eigen::Vector2d& window_lo, const Eigen::Vector2d& window_hi, int nu,
                    int nv) {
  if (nu <= 0 || nv <= 0 || !((window_hi - window_lo).array() > 0.0).all())
    throw std::invalid_argument("pad gap window or grid is empty");
  GapField g;
  g.nu = nu;
  g.nv = nv;
  g.u0 = window_lo.x();
  g.v0 = window_lo.y();
  g.du = (window_hi.x() - window_lo.x()) / nu;
  g.dv = (window_hi.y() - window_lo.y()) / nv;
  return g;
}

// The prism the rays sweep: the window times the depths [-behind, ahead] along the closing
// direction, with its axis-aligned box (object frame).
struct Prism {
  const PadPlane& pad;
  Eigen::Vector2d window_lo, window_hi;
  double behind, ahead;
  Eigen::Vector3d lo, hi;
  // The axes' absolute values, which every node's reach reads (the same doubles as taken
  // per node).
  Eigen::Vector3d abs_u, abs_v, abs_closing;

  Prism(const PadPlane& p, const Eigen::Vector2d& wlo, const Eigen::Vector2d& whi, double b,
        double a)
      : pad(p),
        window_lo(wlo),
        window_hi(whi),
        behind(b),
        ahead(a),
        abs_u(p.axis_u.cwiseAbs()),
        abs_v(p.axis_v.cwiseAbs()),
        abs_closing(p.closing.cwiseAbs()) {
    lo = Eigen::Vector3d::Constant(kInfinity);
    hi = -lo;
    for (double u : {window_lo.x(), window_hi.x()})
      for (double v : {window_lo.y(), window_hi.y()})
        for (double t : {-behind, ahead}) {
          const Eigen::Vector3d q = pad.center + u * pad.axis_u + v * pad.axis_v + t * pad.closing;
          lo = lo.cwiseMin(q);
          hi = hi.cwiseMax(q);
        }
  }

  bool box_meets_box(const Eigen::Vector3d& box_lo, const Eigen::Vector3d& box_hi) const {
    return (box_lo.array() <= hi.array()).all() && (box_hi.array() >= lo.array()).all();
  }

  // The least depth of the node's box along the closing direction when it may meet the prism
  // (its axis-aligned box and its own three axes, widened by kBoundSlack) and may hold a face
  // turned toward the pad, else +inf; +inf too when that depth exceeds `cutoff` (a search
  // skips such a node either way, and its cutoff never grows). The tests are pure, so their
  // order only decides the work: the depth's first, since a search's cutoff drops most nodes.
  double depth_bound(const FaceTree::Node& node, double cutoff = kInfinity) const {
    const Eigen::Vector3d& box_lo = node.lo;
    const Eigen::Vector3d& box_hi = node.hi;
    if (!box_meets_box(box_lo, box_hi)) return kInfinity;
    const Eigen::Vector3d c = 0.5 * (box_lo + box_hi) - pad.center;
    const Eigen::Vector3d h = 0.5 * (box_hi - box_lo);
    const double ct = c.dot(pad.closing), rt = abs_closing.dot(h) + kBoundSlack;
    if (ct + rt < -behind || ct - rt > ahead || ct - rt > cutoff) return kInfinity;
    double facing = 0.0;  // the least n . closing over the node's normal box
    for (int k = 0; k < 3; ++k)
      facing += pad.closing[k] * (pad.closing[k] >= 0.0 ? node.normal_lo[k] : node.normal_hi[k]);
    if (facing > kTurnedAwaySlack) return kInfinity;
    const double cu = c.dot(pad.axis_u), ru = abs_u.dot(h) + kBoundSlack;
    if (cu + ru < window_lo.x() || cu - ru > window_hi.x()) return kInfinity;
    const double cv = c.dot(pad.axis_v), rv = abs_v.dot(h) + kBoundSlack;
    if (cv + rv < window_lo.y() || cv - rv > window_hi.y()) return kInfinity;
    return ct - rt;
  }
};

// A face's corners about the pad's centre and their depths along the closing direction: the
// same doubles for every pad of one prism (they read only its centre and closing direction).
// Inlined: called for every face a search meets (about 720k times on the mug), where the call
// and the returned copy cost a sixth of the work.
struct FaceDepths {
  std::array<Eigen::Vector3d, 3> d;  // corners about the pad's centre
  std::array<double, 3> t{};         // their depths
  double t_min = 0.0, t_max = 0.0;
};

[[gnu::always_inline]] inline FaceDepths face_depths(const std::array<Eigen::Vector3d, 3>& corners,
                                                     const PadPlane& pad) {
  FaceDepths f;
  for (size_t k = 0; k < 3; ++k) {
    f.d[k] = corners[k] - pad.center;
    f.t[k] = f.d[k].dot(pad.closing);
  }
  f.t_min = std::min({f.t[0], f.t[1], f.t[2]});
  f.t_max = std::max({f.t[0], f.t[1], f.t[2]});
  return f;
}

// Whether the face lies wholly outside the depths [-behind, ahead] or deeper than cutoff
// (+ kBoundSlack): then it writes no ray the caller keeps.
bool out_of_depth(const FaceDepths& f, double behind, double ahead, double cutoff) {
  return f.t_max < -behind || f.t_min > ahead || f.t_min - kBoundSlack > cutoff;
}

// Turned toward the pad: face_area_vector of the face, from its corners, against the closing.
bool turned_toward(const std::array<Eigen::Vector3d, 3>& corners, const PadPlane& pad) {
  const Eigen::Vector3d area = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
  return area.dot(pad.closing) < 0.0;
}

// Projects a face (its depths) onto the grid g (see the header) and calls hit(k, t) for every ray
// (cell k = i nv + j) it meets at a depth t in [-behind, ahead].
template <class Hit>
void raster_cells(const FaceDepths& f, const PadPlane& pad, const GapField& g, double behind,
                  double ahead, Hit&& hit) {
  std::array<Eigen::Vector3d, 3> q;  // (u, v, t) in the pad's frame
  for (size_t k = 0; k < 3; ++k) {
    q[k].x() = f.d[k].dot(pad.axis_u);
    q[k].y() = f.d[k].dot(pad.axis_v);
    q[k].z() = f.t[k];
  }
  const Eigen::Vector2d e1 = (q[1] - q[0]).head<2>(), e2 = (q[2] - q[0]).head<2>();
  const double det = e1.x() * e2.y() - e1.y() * e2.x();
  if (det == 0.0) return;  // edge-on to the rays
  const double u_lo = std::min({q[0].x(), q[1].x(), q[2].x()});
  const double u_hi = std::max({q[0].x(), q[1].x(), q[2].x()});
  const double v_lo = std::min({q[0].y(), q[1].y(), q[2].y()});
  const double v_hi = std::max({q[0].y(), q[1].y(), q[2].y()});
  const int i0 = std::max(0, static_cast<int>(std::ceil((u_lo - g.u0) / g.du - 0.5)));
  const int i1 = std::min(g.nu - 1, static_cast<int>(std::floor((u_hi - g.u0) / g.du - 0.5)));
  if (i0 > i1) return;  // no cell centre within the face's u range
  const int j0 = std::max(0, static_cast<int>(std::ceil((v_lo - g.v0) / g.dv - 0.5)));
  const int j1 = std::min(g.nv - 1, static_cast<int>(std::floor((v_hi - g.v0) / g.dv - 0.5)));
  // The same products and sums per cell as written out in full (x = cell centre - q0,
  // b1 = (x_u e2_v - x_v e2_u) / det, b2 = (e1_u x_v - e1_v x_u) / det, t along the
  // edges), those that do not change along a row taken once per row.
  const double t1 = q[1].z() - q[0].z(), t2 = q[2].z() - q[0].z();
  for (int i = i0; i <= i1; ++i) {
    const double xu = g.cell_center(i, 0).x() - q[0].x();
    const double xu_e2v = xu * e2.y(), e1v_xu = e1.y() * xu;
    for (int j = j0; j <= j1; ++j) {
      const double xv = g.cell_center(i, j).y() - q[0].y();
      const double b1 = (xu_e2v - xv * e2.x()) / det;
      const double b2 = (e1.x() * xv - e1v_xu) / det;
      if (b1 < -kEdgeSlack || b2 < -kEdgeSlack || b1 + b2 > 1.0 + kEdgeSlack) continue;
      const double t = q[0].z() + b1 * t1 + b2 * t2;
      if (t < -behind || t > ahead) continue;
      hit(static_cast<size_t>(i) * static_cast<size_t>(g.nv) + static_cast<size_t>(j), t);
    }
  }
}

// Projects a face (its corners) onto the grid g and calls hit(k, t) for every ray it meets at a
// depth in [-behind, ahead] (raster_cells); nothing when the face is turned away from the pad,
// its corners all lie deeper than cutoff (+ kBoundSlack), or the caller's filter keep() (asked
// after the depth test) rejects it. The depths are tested first: most faces a search meets lie
// deeper than its cutoff.
template <class Keep, class Hit>
void raster_face(const std::array<Eigen::Vector3d, 3>& corners, const PadPlane& pad,
                 const GapField& g, double behind, double ahead, double cutoff, Keep&& keep,
                 Hit&& hit) {
  const FaceDepths f = face_depths(corners, pad);
  if (out_of_depth(f, behind, ahead, cutoff) || !keep() || !turned_toward(corners, pad)) return;
  raster_cells(f, pad, g, behind, ahead, hit);
}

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
  GapField g = empty_grid(window_lo, window_hi, nu, nv);
  g.gap.assign(static_cast<size_t>(nu) * static_cast<size_t>(nv), kInfinity);
  g.face.assign(g.gap.size(), -1);
  const TriangleMesh& mesh = bvh.mesh();
  // Every face that writes a ray has a point in the prism (the ray's cell centre at its gap):
  // the tree's boxes that may meet the prism, then the faces whose boxes meet the prism's box,
  // rastered as the search meets them. Each ray keeps the least (gap, face): the least gap
  // and, among equal gaps, the lowest face, as writing the faces in ascending order with the
  // first face winning a tie would.
  const Prism prism(pad, window_lo, window_hi, behind, ahead);
  bvh.tree().search(
      [&](const FaceTree::Node& node) {
        return std::isfinite(prism.depth_bound(node)) ? 0.0 : kInfinity;
      },
      [&](int f) {
        const std::array<Eigen::Vector3d, 3> corners = mesh.corners(f);
        const auto& [a, b, c] = corners;
        raster_face(
            corners, pad, g, behind, ahead, kInfinity,
            [&] {
              return prism.box_meets_box(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
            },
            [&](size_t k, double t) {
              if (t < g.gap[k] || (t == g.gap[k] && f < g.face[k])) {
                g.gap[k] = t;
                g.face[k] = f;
              }
            });
        return kInfinity;
      },
      kInfinity);
  return g;
}

GapField pad_gap_field(const MeshBvh& bvh, const PadPlane& pad, double behind, double ahead) {
  return pad_gap_field(bvh, pad, Eigen::Vector2d(-pad.half_u, -pad.half_v),
                       Eigen::Vector2d(pad.half_u, pad.half_v), kPadGapRays, kPadGapRays, behind,
                       ahead);
}

bool sweeps_the_same_prism(const PadPlane& a, const PadPlane& b) {
  const auto same_or_reversed = [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    return x == y || x == -y;
  };
  return a.center == b.center && a.closing == b.closing && a.half_u == b.half_u &&
         a.half_v == b.half_v && same_or_reversed(a.axis_u, b.axis_u) &&
         same_or_reversed(a.axis_v, b.axis_v);
}

std::vector<std::optional<PadTouch>> pad_first_touches(const MeshBvh& bvh,
                                                       const std::vector<PadPlane>& pads,
                                                       double behind, double ahead) {
  std::vector<std::optional<PadTouch>> out(pads.size());
  if (pads.empty()) return out;
  for (const PadPlane& pad : pads)
    if (!sweeps_the_same_prism(pad, pads.front()))
      throw std::invalid_argument("pad_first_touches: the pads sweep different prisms");
  const PadPlane& first = pads.front();
  const Eigen::Vector2d window_lo(-first.half_u, -first.half_v),
      window_hi(first.half_u, first.half_v);
  const GapField g = empty_grid(window_lo, window_hi, kPadGapRays, kPadGapRays);
  const TriangleMesh& mesh = bvh.mesh();
  // One prism for all: its box and its node bounds are the same doubles for every pad (an axis
  // reversed turns each of its dot products into its exact negation, and the window is
  // symmetric about the centre), so one search serves them all.
  const Prism prism(first, window_lo, window_hi, behind, ahead);
  // Per pad, the field's least gap, its first cell, that cell's first face: the least (t, k, f).
  struct Best {
    double t = kInfinity;
    size_t k = 0;
    int f = -1;
  };
  std::vector<Best> best(pads.size());
  // A node or face is skipped only when it is deeper than every pad's least gap so far.
  double cutoff = kInfinity;
  bvh.tree().search(
      [&](const FaceTree::Node& node) { return prism.depth_bound(node, cutoff); },
      [&](int f) {
        const std::array<Eigen::Vector3d, 3> corners = mesh.corners(f);
        const auto& [a, b, c] = corners;
        // pad_gap_field's filter (the face's box meets the prism's), asked after the cheaper
        // depth test, which drops most faces: a pure filter, so the order does not matter.
        // The depths, the prism filter and the turn are the same for every pad (one prism).
        const FaceDepths depths = face_depths(corners, first);
        std::optional<bool> passes;  // whether the face passes both filters, once asked
        cutoff = -kInfinity;
        for (size_t p = 0; p < pads.size(); ++p) {
          Best& m = best[p];
          if (!out_of_depth(depths, behind, ahead, m.t)) {
            if (!passes)
              passes = prism.box_meets_box(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)) &&
                       turned_toward(corners, first);
            if (*passes)
              raster_cells(depths, pads[p], g, behind, ahead, [&](size_t k, double t) {
                if (t < m.t || (t == m.t && (k < m.k || (k == m.k && f < m.f)))) {
                  m.t = t;
                  m.k = k;
                  m.f = f;
                }
              });
          }
          cutoff = std::max(cutoff, m.t);
        }
        return cutoff;
      },
      kInfinity);
  for (size_t p = 0; p < pads.size(); ++p) {
    const Best& m = best[p];
    if (m.f < 0) continue;
    PadTouch touch;
    touch.gap = m.t;
    touch.face = m.f;
    touch.uv = g.cell_center(static_cast<int>(m.k / static_cast<size_t>(g.nv)),
                             static_cast<int>(m.k % static_cast<size_t>(g.nv)));
    out[p] = touch;
  }
  return out;
}

std::optional<PadTouch> pad_first_touch(const MeshBvh& bvh, const PadPlane& pad, double behind,
                                        double ahead) {
  return pad_first_touches(bvh, {pad}, behind, ahead).front();
}

}  // namespace quadgrasp
