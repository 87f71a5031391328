// The additive moment accumulator of face clustering: per face, the exact integrals over the
// triangle of every monomial x^i y^j z^k of degree <= 4 (35 numbers) and of the face normal
// against the monomials of degree <= 1 (12 numbers). A cluster's moments are the sum of its
// faces' moments (merge is `a += b`), and they determine the quadric fitting systems
// M = int m m^T dA, G = int grad m . grad m^T dA and g = int grad m . n dA exactly, where m
// is the vector of the 10 quadric monomials (see fit.hpp). Garland, Willmott, Heckbert,
// "Hierarchical face clustering on polygonal surfaces", I3D 2001, do the same for planes.
//
// Input: triangle corners (in the normalised frame of the fit, see fit.hpp) and the unit face
// normal. Output: QuadricMoments values. No allocation, no loops over clusters.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace quadgrasp::segmentation {

/// Number of monomials of degree <= 4 in three variables.
inline constexpr int kMonomialCount = 35;
/// Normal moments: int n_i dA (3) and int n_i x_j dA (9).
inline constexpr int kNormalMomentCount = 12;
/// Monomials of degree <= 2: the leading entries, all a plane fit reads.
inline constexpr int kPlaneMomentCount = 10;

/// Index of monomial x^i y^j z^k (i + j + k <= 4) in QuadricMoments::monomial: degree by
/// degree (the C(d + 2, 3) monomials of lower degree d come first), then by decreasing i,
/// then by decreasing j.
constexpr int monomial_index(int i, int j, int k) {
  const int d = i + j + k;
  return d * (d + 1) * (d + 2) / 6 + (d - i) * (d - i + 1) / 2 + (d - i - j);
}

struct alignas(64) QuadricMoments {  // cache-line aligned: the plane test reads the first line
  /// int x^i y^j z^k dA, at monomial_index(i, j, k), by increasing degree: entry 0 is the
  /// area, 1-3 the first moments, 4-9 the second (all a plane fit needs).
  std::array<double, kMonomialCount> monomial{};
  /// int n_i dA at [i], int n_i x_j dA at [3 + 3 i + j].
  std::array<double, kNormalMomentCount> normal{};

  QuadricMoments& operator+=(const QuadricMoments& other) {
    for (int k = 0; k < kMonomialCount; ++k) monomial[k] += other.monomial[k];
    for (int k = 0; k < kNormalMomentCount; ++k) normal[k] += other.normal[k];
    return *this;
  }
  friend QuadricMoments operator+(QuadricMoments a, const QuadricMoments& b) { return a += b; }

  double area() const { return monomial[0]; }
  /// int x dA.
  Eigen::Vector3d first() const;
  /// int x x^T dA.
  Eigen::Matrix3d second() const;
  /// int n dA (the area vector).
  Eigen::Vector3d normal_integral() const { return {normal[0], normal[1], normal[2]}; }
};

/// The degree <= 2 moments (the first kPlaneMomentCount entries of QuadricMoments::monomial):
/// all a plane fit reads.
using PlaneMoments = std::array<double, kPlaneMomentCount>;

/// The rest of a QuadricMoments: the degree 3 and 4 monomial moments and the normal moments.
/// Stored apart from PlaneMoments where the plane part is read far more often.
struct HigherMoments {
  std::array<double, kMonomialCount - kPlaneMomentCount> monomial{};
  std::array<double, kNormalMomentCount> normal{};
};

PlaneMoments plane_part(const QuadricMoments& m);
HigherMoments higher_part(const QuadricMoments& m);
QuadricMoments join_moments(const PlaneMoments& plane, const HigherMoments& higher);

/// Exact moments of the triangle (a, b, c) with unit normal n (zero for a degenerate face),
/// by the degree-4 symmetric Gauss rule of Dunavant ("High degree efficient symmetrical
/// Gaussian quadrature rules for the triangle", IJNME 21, 1985), exact for degree <= 4.
QuadricMoments triangle_moments(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, const Eigen::Vector3d& n);

/// plane_part(triangle_moments(a, b, c, n)): the same numbers (the same products and sums),
/// without the degree 3-4 and normal moments (a quarter of the work).
PlaneMoments triangle_plane_moments(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c);

/// The Dunavant degree-4 rule: barycentric points and weights (summing to 1; multiply by
/// the triangle's area). Shared with the error evaluation of fitted surfaces.
struct TriangleRule {
  static constexpr int kPoints = 6;
  std::array<Eigen::Vector3d, kPoints> barycentric;
  std::array<double, kPoints> weight;
};
const TriangleRule& dunavant_degree4();

}  // namespace quadgrasp::segmentation
