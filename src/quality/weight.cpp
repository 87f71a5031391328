#include "quadgrasp/quality/weight.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace quadgrasp {
namespace {

// The facets whose sampled offset limit is lowest (at most kRefineCount, and within
// kRefineFactor of the best) are refined, so a facet that the sampling ranked second cannot
// hide a smaller true minimum.
constexpr double kRefineFactor = 1.05;
constexpr int kRefineCount = 8;
constexpr int kGoldenIterations = 48;  // 0.618^48 of a 20-degree bracket: ~1e-10 rad

}  // namespace

WeightCheck check_weight(const HalfspaceHull& hull, double total_normal_force, double weight,
                         const Eigen::Vector3d& center_of_mass, const Eigen::Vector3d& line_a,
                         const Eigen::Vector3d& line_b, double torque_scale,
                         int offset_directions) {
  if (!(total_normal_force > 0.0) || !(weight > 0.0) || !(torque_scale > 0.0))
    throw std::invalid_argument("force, weight and torque scale must be positive");
  if (offset_directions < 8) throw std::invalid_argument("need at least 8 offset directions");
  const Eigen::Vector3d axis_raw = line_b - line_a;
  if (!(axis_raw.norm() > 0.0)) throw std::invalid_argument("grasp line points coincide");
  const Eigen::Vector3d axis = axis_raw.normalized();
  const Eigen::Vector3d foot = line_a + (center_of_mass - line_a).dot(axis) * axis;
  WeightCheck w;
  w.com_offset = (center_of_mass - foot).norm();
  if (hull.dimension != 6) throw std::invalid_argument("weight check needs a 6-D wrench hull");
  if (!hull.full_dimensional || hull.facet_count() == 0 || hull.offsets.minCoeff() <= 0.0)
    return w;  // no force closure: nothing is held

  const int facets = hull.facet_count();
  const Eigen::Vector3d r0 = foot - center_of_mass;
  const Eigen::Vector3d e1 = axis.unitOrthogonal();
  const Eigen::Vector3d e2 = axis.cross(e1);
  // max_weight: min over facets of F d / |n_f|.
  double max_weight = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> g(static_cast<size_t>(facets));
  std::vector<double> limit(static_cast<size_t>(facets));
  bool line_held = true;
  for (int j = 0; j < facets; ++j) {
    const Eigen::Vector3d nf = hull.normals.block<3, 1>(0, j);
    const Eigen::Vector3d nt = hull.normals.block<3, 1>(3, j);
    const double fd = total_normal_force * hull.offsets(j);
    if (nf.norm() > 0.0) max_weight = std::min(max_weight, fd / nf.norm());
    limit[static_cast<size_t>(j)] = fd / weight;
    g[static_cast<size_t>(j)] = nf + nt.cross(r0) / torque_scale;
    if (g[static_cast<size_t>(j)].norm() > limit[static_cast<size_t>(j)]) line_held = false;
  }
  w.max_weight = max_weight;
  w.holds_weight = weight <= max_weight;
  if (!line_held) return w;  // even a CoM on the grasp line is not held

  // s_j(theta): the offset limit of facet j with the CoM displaced along
  // v(theta) = cos theta e1 + sin theta e2. With b = B_j (cos, sin), B_j = [nt x e1, nt x e2]
  // / rho, it needs only p_j = B_j^T g_j, Q_j = B_j^T B_j and c_j = D_j^2 - |g_j|^2.
  struct Facet {
    Eigen::Vector2d p;
    Eigen::Matrix2d q;
    double c;
  };
  std::vector<Facet> f(static_cast<size_t>(facets));
  for (int j = 0; j < facets; ++j) {
    const Eigen::Vector3d nt = hull.normals.block<3, 1>(3, j);
    Eigen::Matrix<double, 3, 2> b;
    b.col(0) = nt.cross(e1) / torque_scale;
    b.col(1) = nt.cross(e2) / torque_scale;
    const Eigen::Vector3d& gj = g[static_cast<size_t>(j)];
    const double d = limit[static_cast<size_t>(j)];
    f[static_cast<size_t>(j)] = {b.transpose() * gj, b.transpose() * b,
                                 std::max(0.0, d * d - gj.squaredNorm())};
  }
  auto s_of = [&](int j, double cs, double sn) {
    const Facet& x = f[static_cast<size_t>(j)];
    const Eigen::Vector2d v(cs, sn);
    const double bb = v.dot(x.q * v);
    if (bb <= 0.0) return std::numeric_limits<double>::infinity();
    const double gb = x.p.dot(v);
    return (-gb + std::sqrt(gb * gb + bb * x.c)) / bb;
  };
  const double step = 2.0 * std::numbers::pi / offset_directions;
  std::vector<double> cs(static_cast<size_t>(offset_directions)), sn(cs.size());
  for (int k = 0; k < offset_directions; ++k) {
    cs[static_cast<size_t>(k)] = std::cos(k * step);
    sn[static_cast<size_t>(k)] = std::sin(k * step);
  }
  std::vector<std::pair<double, int>> sampled(static_cast<size_t>(facets));  // (min s, best k)
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < facets; ++j) {
    std::pair<double, int> m{std::numeric_limits<double>::infinity(), 0};
    for (int k = 0; k < offset_directions; ++k) {
      const double s = s_of(j, cs[static_cast<size_t>(k)], sn[static_cast<size_t>(k)]);
      if (s < m.first) m = {s, k};
    }
    sampled[static_cast<size_t>(j)] = m;
    best = std::min(best, m.first);
  }
  // Golden-section refinement around the best sample of the facets near the minimum (the
  // few lowest; symmetric grasps have many ties, which refine to the same value).
  std::vector<int> order(static_cast<size_t>(facets));
  for (int j = 0; j < facets; ++j) order[static_cast<size_t>(j)] = j;
  const int refine = std::min(facets, kRefineCount);
  std::partial_sort(order.begin(), order.begin() + refine, order.end(), [&](int a, int b) {
    return sampled[static_cast<size_t>(a)] < sampled[static_cast<size_t>(b)];
  });
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double refined = best;
  for (int i = 0; i < refine; ++i) {
    const int j = order[static_cast<size_t>(i)];
    if (!(sampled[static_cast<size_t>(j)].first <= kRefineFactor * best)) break;
    auto at = [&](double t) { return s_of(j, std::cos(t), std::sin(t)); };
    double lo = (sampled[static_cast<size_t>(j)].second - 1) * step;
    double hi = (sampled[static_cast<size_t>(j)].second + 1) * step;
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double f1 = at(x1), f2 = at(x2);
    for (int it = 0; it < kGoldenIterations; ++it) {
      if (f1 < f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - golden * (hi - lo);
        f1 = at(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + golden * (hi - lo);
        f2 = at(x2);
      }
    }
    refined = std::min({refined, f1, f2});
  }
  w.max_com_offset = refined;
  return w;
}

HalfspaceHull per_finger_hull(const Eigen::Matrix<double, 6, Eigen::Dynamic>& first,
                              const Eigen::Matrix<double, 6, Eigen::Dynamic>& second) {
  const Eigen::Index n1 = first.cols(), n2 = second.cols();
  Eigen::MatrixXd points(6, 1 + n1 + n2 + n1 * n2);
  points.col(0).setZero();
  points.middleCols(1, n1) = first;
  points.middleCols(1 + n1, n2) = second;
  Eigen::Index at = 1 + n1 + n2;
  for (Eigen::Index i = 0; i < n1; ++i)
    for (Eigen::Index j = 0; j < n2; ++j) points.col(at++) = first.col(i) + second.col(j);
  return convex_hull(points);
}

double max_weight_along(const HalfspaceHull& hull, double force, const Eigen::Vector3d& down) {
  if (!hull.full_dimensional || hull.facet_count() == 0 || hull.offsets.minCoeff() <= 0.0)
    return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < hull.facet_count(); ++j) {
    const double along = -hull.normals.block<3, 1>(0, j).dot(down);
    if (along > 0.0) best = std::min(best, force * hull.offsets(j) / along);
  }
  return best;
}

WeightUpperBounds weight_upper_bounds(const HalfspaceHull& inner,
                                      const Eigen::Matrix<double, 6, Eigen::Dynamic>& points,
                                      double force, const Eigen::Vector3d& down) {
  constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  WeightUpperBounds b{kUnbounded, kUnbounded, kUnbounded};
  if (inner.dimension != 6 || !inner.full_dimensional || inner.facet_count() == 0 ||
      points.cols() == 0)
    return b;
  for (int j = 0; j < inner.facet_count(); ++j) {
    const double moved = (inner.normals.col(j).transpose() * points).maxCoeff();
    if (!(moved > 0.0)) return WeightUpperBounds{};  // the origin is outside the whole hull
    const Eigen::Vector3d nf = inner.normals.block<3, 1>(0, j);
    const double limit = force * moved;
    if (nf.norm() > 0.0) b.max_weight = std::min(b.max_weight, limit / nf.norm());
    const double along = -nf.dot(down);
    if (along > 0.0) b.along_down = std::min(b.along_down, limit / along);
    if (along < 0.0) b.along_up = std::min(b.along_up, limit / -along);
  }
  return b;
}

}  // namespace quadgrasp
