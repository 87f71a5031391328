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

// The recurrence degree by degree: the monomials of degree d with i > 0 are x times those of
// degree d - 1 (in their order), those with i = 0 < j are y times the degree d - 1 ones with
// i = 0 (the last d of them), and z^d is z z^(d - 1): contiguous blocks, whose products go
// two at a time in vector registers. Checked against the recurrence's table here.
constexpr int degree_start(int d) { return d * (d + 1) * (d + 2) / 6; }
constexpr int degree_size(int d) { return (d + 1) * (d + 2) / 2; }
constexpr bool blocks_are_the_recurrence() {
  for (int d = 1; d <= 4; ++d) {
    const int prev = degree_start(d - 1), cur = degree_start(d), n = degree_size(d - 1);
    for (int t = 0; t < n; ++t)
      if (kRecurrence.parent[cur + t] != prev + t || kRecurrence.axis[cur + t] != 0) return false;
    for (int t = 0; t < d; ++t)
      if (kRecurrence.parent[cur + n + t] != prev + n - d + t || kRecurrence.axis[cur + n + t] != 1)
        return false;
    if (kRecurrence.parent[cur + n + d] != prev + n - 1 || kRecurrence.axis[cur + n + d] != 2)
      return false;
  }
  return true;
}
static_assert(blocks_are_the_recurrence());

// Monomial values and sums with a padding entry, so that whole packets cover them.
template <int kCount>
using MonomialArray = Eigen::Array<double, (kCount + 1) / 2 * 2, 1>;

template <int D, int kCount>
void degree_values(const Eigen::Vector3d& x, MonomialArray<kCount>& value) {
  constexpr int prev = degree_start(D - 1), cur = degree_start(D), n = degree_size(D - 1);
  value.template segment<n>(cur) = value.template segment<n>(prev) * x[0];
  value.template segment<D>(cur + n) = value.template segment<D>(prev + n - D) * x[1];
  value[cur + n + D] = value[prev + n - 1] * x[2];
}

// sum[k] = the rule's sum over the points p of w[p] x_p^(i,j,k) from +0, in point order, for
// the monomials of degree <= sizeof...(D) (value[parent[k]] * x[axis[k]]; w[p] * 1 is w[p]):
// the same products and sums, in the same order, as monomial by monomial, in whole packets
// (face moments are a sixth of the segmentation).
template <std::size_t kSize, int... D>
void integrate_monomials(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double area, std::array<double, kSize>& out,
                         std::integer_sequence<int, D...> /*degrees - 1*/) {
  constexpr int kCount = static_cast<int>(kSize);
  static_assert(kCount == degree_start(sizeof...(D) + 1));
  const TriangleRule& rule = dunavant_degree4();
  MonomialArray<kCount> sum = MonomialArray<kCount>::Zero();
  MonomialArray<kCount> value = MonomialArray<kCount>::Zero();
  value[0] = 1.0;
  for (int p = 0; p < TriangleRule::kPoints; ++p) {
    const Eigen::Vector3d x =
        rule.barycentric[p][0] * a + rule.barycentric[p][1] * b + rule.barycentric[p][2] * c;
    (degree_values<D + 1, kCount>(x, value), ...);
    sum += (rule.weight[p] * area) * value;
  }
  for (int k = 0; k < kCount; ++k) out[static_cast<size_t>(k)] = sum[k];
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
  integrate_monomials(a, b, c, area, m.monomial, std::make_integer_sequence<int, 4>{});
  const Eigen::Vector3d centroid_integral(m.monomial[1], m.monomial[2], m.monomial[3]);
  for (int i = 0; i < 3; ++i) {
    m.normal[i] = n[i] * area;
    for (int j = 0; j < 3; ++j) m.normal[3 + 3 * i + j] = n[i] * centroid_integral[j];
  }
  return m;
}

PlaneMoments triangle_plane_moments(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  PlaneMoments plane{};
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (!(area > 0.0)) return plane;
  integrate_monomials(a, b, c, area, plane, std::make_integer_sequence<int, 2>{});
  return plane;
}

}  // namespace quadgrasp::segmentation
