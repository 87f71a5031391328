#include "quadgrasp/segmentation/moments.hpp"

#include <algorithm>
#include <utility>

namespace quadgrasp::segmentation {
namespace {

// Each monomial of degree >= 1 as a lower one times a coordinate: monomial k at a point is
// value[parent[k]] * x[axis[k]], so all 35 cost 34 products.
struct MonomialRecurrence {
  std::array<int, kMonomialCount> parent{};
  std::array<int, kMonomialCount> axis{};
  constexpr MonomialRecurrence() {
    for (int degree = 1; degree <= 4; ++degree)
      for (int i = degree; i >= 0; --i)
        for (int j = degree - i; j >= 0; --j) {
          const int k = degree - i - j;
          const int n = monomial_index(i, j, k);
          if (i > 0) {
            parent[n] = monomial_index(i - 1, j, k);
            axis[n] = 0;
          } else if (j > 0) {
            parent[n] = monomial_index(i, j - 1, k);
            axis[n] = 1;
          } else {
            parent[n] = monomial_index(i, j, k - 1);
            axis[n] = 2;
          }
        }
  }
};
constexpr MonomialRecurrence kRecurrence;
static_assert(monomial_index(0, 0, 4) == kMonomialCount - 1);

// sum[k] += w x^(i,j,k) for every monomial, through the recurrence unrolled at compile time
// (K = k - 1 for k = 1 .. 34): the same products and sums, in the same order, as a loop over
// k, without its table look-ups (face moments are a sixth of the segmentation).
template <int... K>
void accumulate_monomials(const Eigen::Vector3d& x, double w,
                          std::array<double, kMonomialCount>& sum,
                          std::integer_sequence<int, K...> /*unused*/) {
  std::array<double, kMonomialCount> value;
  value[0] = 1.0;
  sum[0] += w;
  ((value[K + 1] = value[kRecurrence.parent[K + 1]] * x[kRecurrence.axis[K + 1]],
    sum[K + 1] += w * value[K + 1]),
   ...);
}

}  // namespace

const TriangleRule& dunavant_degree4() {
  // Dunavant 1985, rule 4 (degree 4, 6 points).
  static const TriangleRule rule = [] {
    constexpr double a1 = 0.445948490915965, b1 = 1.0 - 2.0 * a1, w1 = 0.223381589678011;
    constexpr double a2 = 0.091576213509771, b2 = 1.0 - 2.0 * a2, w2 = 0.109951743655322;
    TriangleRule r;
    r.barycentric = {Eigen::Vector3d(a1, a1, b1), Eigen::Vector3d(a1, b1, a1),
                     Eigen::Vector3d(b1, a1, a1), Eigen::Vector3d(a2, a2, b2),
                     Eigen::Vector3d(a2, b2, a2), Eigen::Vector3d(b2, a2, a2)};
    r.weight = {w1, w1, w1, w2, w2, w2};
    return r;
  }();
  return rule;
}

Eigen::Vector3d QuadricMoments::first() const {
  return {monomial[monomial_index(1, 0, 0)], monomial[monomial_index(0, 1, 0)],
          monomial[monomial_index(0, 0, 1)]};
}

Eigen::Matrix3d QuadricMoments::second() const {
  Eigen::Matrix3d s;
  s(0, 0) = monomial[monomial_index(2, 0, 0)];
  s(1, 1) = monomial[monomial_index(0, 2, 0)];
  s(2, 2) = monomial[monomial_index(0, 0, 2)];
  s(0, 1) = s(1, 0) = monomial[monomial_index(1, 1, 0)];
  s(0, 2) = s(2, 0) = monomial[monomial_index(1, 0, 1)];
  s(1, 2) = s(2, 1) = monomial[monomial_index(0, 1, 1)];
  return s;
}

PlaneMoments plane_part(const QuadricMoments& m) {
  PlaneMoments p;
  std::copy_n(m.monomial.begin(), kPlaneMomentCount, p.begin());
  return p;
}

HigherMoments higher_part(const QuadricMoments& m) {
  HigherMoments h;
  std::copy(m.monomial.begin() + kPlaneMomentCount, m.monomial.end(), h.monomial.begin());
  h.normal = m.normal;
  return h;
}

QuadricMoments join_moments(const PlaneMoments& plane, const HigherMoments& higher) {
  QuadricMoments m;
  std::copy(plane.begin(), plane.end(), m.monomial.begin());
  std::copy(higher.monomial.begin(), higher.monomial.end(), m.monomial.begin() + kPlaneMomentCount);
  m.normal = higher.normal;
  return m;
}

QuadricMoments triangle_moments(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, const Eigen::Vector3d& n) {
  QuadricMoments m;
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (!(area > 0.0)) return m;  // zero-area faces contribute nothing
  const TriangleRule& rule = dunavant_degree4();
  for (int p = 0; p < TriangleRule::kPoints; ++p) {
    const Eigen::Vector3d x =
        rule.barycentric[p][0] * a + rule.barycentric[p][1] * b + rule.barycentric[p][2] * c;
    accumulate_monomials(x, rule.weight[p] * area, m.monomial,
                         std::make_integer_sequence<int, kMonomialCount - 1>{});
  }
  const Eigen::Vector3d centroid_integral(m.monomial[1], m.monomial[2], m.monomial[3]);
  for (int i = 0; i < 3; ++i) {
    m.normal[i] = n[i] * area;
    for (int j = 0; j < 3; ++j) m.normal[3 + 3 * i + j] = n[i] * centroid_integral[j];
  }
  return m;
}

PlaneMoments triangle_plane_moments(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  std::array<double, kMonomialCount> sum{};
  PlaneMoments plane{};
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (!(area > 0.0)) return plane;
  const TriangleRule& rule = dunavant_degree4();
  for (int p = 0; p < TriangleRule::kPoints; ++p) {
    const Eigen::Vector3d x =
        rule.barycentric[p][0] * a + rule.barycentric[p][1] * b + rule.barycentric[p][2] * c;
    // The degree <= 2 monomials' parents are of degree <= 1: the recurrence's first terms.
    accumulate_monomials(x, rule.weight[p] * area, sum,
                         std::make_integer_sequence<int, kPlaneMomentCount - 1>{});
  }
  std::copy(sum.begin(), sum.begin() + kPlaneMomentCount, plane.begin());
  return plane;
}

}  // namespace quadgrasp::segmentation
