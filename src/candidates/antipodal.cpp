#include "quadgrasp/candidates/antipodal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "posture.hpp"
#include "quadgrasp/geometry/line_hits.hpp"

namespace quadgrasp {
namespace {

// m: a line does not leave through the face it starts on, nor one this close to its start.
constexpr double kSelfHit = 1e-6;
// The golden-ratio conjugate, for the second, well-spread coordinate inside a face.
constexpr double kGoldenFraction = 0.6180339887498949;

struct Sample {
  Eigen::Vector3d point;
  int face;
};

std::vector<Sample> sample_surface(const TriangleMesh& mesh, int count) {
  std::vector<double> cumulative(static_cast<size_t>(mesh.face_count()));
  double total = 0.0;
  for (int f = 0; f < mesh.face_count(); ++f) {
    total += face_area(mesh, f);
    cumulative[static_cast<size_t>(f)] = total;
  }
  std::vector<Sample> out;
  if (!(total > 0.0)) return out;
  for (int k = 0; k < count; ++k) {
    const double at = (k + 0.5) / count * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), at);
    const int f =
        static_cast<int>(std::min<std::ptrdiff_t>(it - cumulative.begin(), mesh.face_count() - 1));
    const double before = f > 0 ? cumulative[static_cast<size_t>(f - 1)] : 0.0;
    const double span = cumulative[static_cast<size_t>(f)] - before;
    const double s = span > 0.0 ? std::clamp((at - before) / span, 0.0, 1.0) : 0.5;
    const double t = std::fmod((k + 1) * kGoldenFraction, 1.0);
    const auto c = mesh.corners(f);
    const double r = std::sqrt(s);
    out.push_back({(1.0 - r) * c[0] + r * (1.0 - t) * c[1] + r * t * c[2], f});
  }
  return out;
}

}  // namespace

std::vector<Candidate> antipodal_candidates(const MeshBvh& bvh,
                                            const std::vector<int>& face_surface,
                                            const AntipodalOptions& options) {
  const TriangleMesh& mesh = bvh.mesh();
  std::vector<Candidate> out;
  const double cone = std::cos(std::atan(std::max(options.friction, 0.0)));
  auto surface_of = [&](int f) {
    return f >= 0 && static_cast<size_t>(f) < face_surface.size()
               ? face_surface[static_cast<size_t>(f)]
               : -1;
  };
  struct Pair {
    Sample near;
    Eigen::Vector3d closing;  // unit, from the near contact to the far one
    LineHit far;
    double com_distance = 0.0;  // m, from the centre of mass to the closing line
  };
  // Where the line from the sample along x leaves the object: the first face crossed outward.
  auto far_side = [&](const Sample& s, const Eigen::Vector3d& x) -> std::optional<LineHit> {
    for (const LineHit& h : intersect_line(bvh, s.point, x)) {
      if (h.t <= kSelfHit || h.face == s.face) continue;
      if (face_normal(mesh, h.face).dot(x) <= 0.0) continue;  // entering again: not the far side
      return h;
    }
    return std::nullopt;
  };
  auto within = [&](const std::optional<LineHit>& far, const Eigen::Vector3d& x) {
    return far && far->t <= options.max_width && far->t >= options.min_width &&
           face_normal(mesh, far->face).dot(x) >= cone;
  };
  std::vector<Pair> pairs;
  for (const Sample& s : sample_surface(mesh, std::max(options.points, 0))) {
    if (!options.center_of_mass && static_cast<int>(pairs.size()) >= options.max_pairs) break;
    const Eigen::Vector3d n = face_normal(mesh, s.face);
    if (n.isZero()) continue;
    Eigen::Vector3d x = -n;  // inward
    std::optional<LineHit> far = far_side(s, x);
    if (!far) continue;
    if (!within(far, x)) {
      // The balanced line: the bisector of the inward normal here and the outward one there
      // puts the line as far inside both friction cones as the two faces allow (for two
      // planes, along their common normal), so two faces each tilted less than the cone's
      // half-angle from the line between them (a cone's or a wedge's sides) still pair.
      const Eigen::Vector3d balanced = x + face_normal(mesh, far->face);
      if (!(balanced.norm() > 0.0)) continue;
      x = balanced.normalized();
      if (-n.dot(x) < cone) continue;  // the near side outside its cone
      far = far_side(s, x);
      if (!within(far, x)) continue;
    }
    double distance = 0.0;
    if (options.center_of_mass) {
      const Eigen::Vector3d d = *options.center_of_mass - s.point;
      distance = (d - d.dot(x) * x).norm();
    }
    pairs.push_back({s, x, *far, distance});
  }
  if (options.center_of_mass)
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const Pair& a, const Pair& b) { return a.com_distance < b.com_distance; });
  if (static_cast<int>(pairs.size()) > options.max_pairs)
    pairs.resize(static_cast<size_t>(std::max(options.max_pairs, 0)));
  for (const Pair& p : pairs) {
    const Sample& s = p.near;
    const LineHit& far = p.far;
    const Eigen::Vector3d n = face_normal(mesh, s.face);
    const Eigen::Vector3d& x = p.closing;
    const Eigen::Vector3d far_normal = face_normal(mesh, far.face);
    const int a = surface_of(s.face), b = surface_of(far.face);
    const std::vector<Contact> contacts = {Contact{a, s.point, n},
                                           Contact{b, far.point, far_normal}};
    const Eigen::Vector3d r0 = x.unitOrthogonal(), r1 = x.cross(r0);
    for (int k = 0; k < options.approaches; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / options.approaches;
      const Eigen::Vector3d approach = std::cos(phi) * r0 + std::sin(phi) * r1;
      out.push_back(detail::make_posture(CandidateKind::kAntipodal, {a, b}, x, approach, s.point,
                                         far.point, contacts, Rejection::kNone));
    }
  }
  return out;
}

}  // namespace quadgrasp
