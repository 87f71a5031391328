#include "quadgrasp/segmentation/fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace quadgrasp::segmentation {
namespace {

// Exponents of the 10 quadric monomials (1, x, y, z, x^2, y^2, z^2, xy, xz, yz).
constexpr std::array<std::array<int, 3>, 10> kQuadricExponents{{{0, 0, 0},
                                                                {1, 0, 0},
                                                                {0, 1, 0},
                                                                {0, 0, 1},
                                                                {2, 0, 0},
                                                                {0, 2, 0},
                                                                {0, 0, 2},
                                                                {1, 1, 0},
                                                                {1, 0, 1},
                                                                {0, 1, 1}}};

// Relative ridge added to the normal matrix: a one-face cluster leaves f = (n.x - d)^2 in the
// null space of M + lambda G; the ridge picks the minimum-norm solution instead.
constexpr double kRidge = 1e-12;

// Where each entry of the fitting system comes from, worked out at compile time (the system
// is assembled ~10^4 times per segmentation): M(p, q) is the moment of monomial p times q;
// G(p, q) = sum over axes of e_p[axis] e_q[axis] times a moment (at most three terms); g_p =
// sum over axes of e_p[axis] times a normal moment (moments.hpp). Only the terms that are
// there are listed, in axis order: the sums are those over all three axes with the zero terms
// left out (adding +0 or -0 to a sum that started at +0 leaves it unchanged).
struct SystemLayout {
  struct Term {
    double factor = 0.0;
    int index = 0;
  };
  struct Terms {
    std::array<Term, 3> term{};
    int count = 0;
  };
  std::array<std::array<int, 10>, 10> m_index{};
  std::array<std::array<Terms, 10>, 10> g_terms{};
  std::array<Terms, 10> rhs_terms{};
  constexpr SystemLayout() {
    for (int p = 0; p < 10; ++p) {
      const auto& ep = kQuadricExponents[p];
      for (int q = 0; q < 10; ++q) {
        const auto& eq = kQuadricExponents[q];
        m_index[p][q] = monomial_index(ep[0] + eq[0], ep[1] + eq[1], ep[2] + eq[2]);
        Terms& terms = g_terms[p][q];
        for (int axis = 0; axis < 3; ++axis) {
          if (ep[axis] == 0 || eq[axis] == 0) continue;
          std::array<int, 3> e{ep[0] + eq[0], ep[1] + eq[1], ep[2] + eq[2]};
          e[axis] -= 2;
          terms.term[terms.count++] = {static_cast<double>(ep[axis] * eq[axis]),
                                       monomial_index(e[0], e[1], e[2])};
        }
      }
      // d/dx_axis of monomial p is e_p[axis] x^(e_p - 1_axis), a monomial of degree 0 or 1,
      // integrated against n_axis: int n_axis dA at [axis], int n_axis x_j dA at [3 + 3 axis + j].
      Terms& terms = rhs_terms[p];
      for (int axis = 0; axis < 3; ++axis) {
        if (ep[axis] == 0) continue;
        std::array<int, 3> e = ep;
        e[axis] -= 1;
        const int degree = e[0] + e[1] + e[2];
        const int j = e[0] == 1 ? 0 : (e[1] == 1 ? 1 : 2);
        terms.term[terms.count++] = {static_cast<double>(ep[axis]),
                                     degree == 0 ? axis : 3 + 3 * axis + j};
      }
    }
  }
};
constexpr SystemLayout kLayout;

}  // namespace

namespace {

// sum over the terms of factor * moment[index], from +0 in term order (SystemLayout::Terms).
template <const SystemLayout::Terms& kTerms, std::size_t kSize>
double term_sum(const std::array<double, kSize>& moment) {
  double sum = 0.0;
  if constexpr (kTerms.count > 0) sum += kTerms.term[0].factor * moment[kTerms.term[0].index];
  if constexpr (kTerms.count > 1) sum += kTerms.term[1].factor * moment[kTerms.term[1].index];
  if constexpr (kTerms.count > 2) sum += kTerms.term[2].factor * moment[kTerms.term[2].index];
  return sum;
}

// Entry I = 10 p + q of the system (with g_p at q = 0), straight-line code from the layout.
template <int I>
void assemble_entry(const QuadricMoments& m, QuadricSystem& s) {
  constexpr int p = I / 10, q = I % 10;
  if constexpr (q >= p) {
    s.M(p, q) = s.M(q, p) = m.monomial[kLayout.m_index[p][q]];
    s.G(p, q) = s.G(q, p) = term_sum<kLayout.g_terms[p][q]>(m.monomial);
  }
  if constexpr (q == 0) s.g[p] = term_sum<kLayout.rhs_terms[p]>(m.normal);
}

template <int... I>
void assemble_entries(const QuadricMoments& m, QuadricSystem& s,
                      std::integer_sequence<int, I...> /*unused*/) {
  (assemble_entry<I>(m, s), ...);
}

}  // namespace

void assemble_system(const QuadricMoments& m, QuadricSystem& s) {
  s.area = m.area();
  // Unrolled at compile time (the system is assembled for every quadric test): the same
  // products and sums as loops over the layout, without its look-ups.
  assemble_entries(m, s, std::make_integer_sequence<int, 100>{});
}

QuadricSystem assemble_system(const QuadricMoments& m) {
  QuadricSystem s;
  assemble_system(m, s);
  return s;
}

double PlaneFit::rms() const { return std::sqrt(std::max(mean_squared_distance, 0.0)); }
double QuadricFit::rms() const { return std::sqrt(std::max(mean_squared_distance, 0.0)); }

PlaneFit fit_plane(const QuadricMoments& m) {
  PlaneFit fit;
  const double area = m.area();
  if (!(area > 0.0)) return fit;
  const Eigen::Vector3d mean = m.first() / area;
  const Eigen::Matrix3d covariance = m.second() / area - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(covariance);
  Eigen::Vector3d n = eigen.eigenvectors().col(0).normalized();
  const Eigen::Vector3d area_vector = m.normal_integral();
  if (n.dot(area_vector) < 0.0) n = -n;
  fit.normal = n;
  fit.offset = n.dot(mean);
  fit.mean_squared_distance = std::max(eigen.eigenvalues()[0], 0.0);
  const double alignment = n.dot(area_vector) / area;
  fit.normal_misfit = std::max(1.0 - alignment * alignment, 0.0);
  return fit;
}

namespace {

// Smallest eigenvalue of the area covariance from the degree <= 2 moments (index order of
// moments.hpp: 1, x, y, z, x^2, xy, xz, y^2, yz, z^2), for N clusters at once: lane l does
// exactly the scalar steps on m[l] (the same operations in the same order, so the same
// bits), and the lanes' Newton iterations, each a chain of dependent divisions, interleave.
template <std::size_t N>
std::array<double, N> smallest_covariance_eigenvalues(const std::array<PlaneMoments, N>& m) {
  constexpr int kMaxNewtonSteps = 32;
  constexpr double kRelativeStep = 1e-12;
  std::array<double, N> x{}, c2{}, c1{}, c0{};
  std::array<bool, N> active{};
  for (std::size_t l = 0; l < N; ++l) {
    const double area = m[l][0];
    if (!(area > 0.0)) continue;
    const double inv = 1.0 / area;
    const double mx = m[l][1] * inv, my = m[l][2] * inv, mz = m[l][3] * inv;
    Eigen::Matrix3d C;
    C(0, 0) = m[l][4] * inv - mx * mx;
    C(0, 1) = C(1, 0) = m[l][5] * inv - mx * my;
    C(0, 2) = C(2, 0) = m[l][6] * inv - mx * mz;
    C(1, 1) = m[l][7] * inv - my * my;
    C(1, 2) = C(2, 1) = m[l][8] * inv - my * mz;
    C(2, 2) = m[l][9] * inv - mz * mz;
    // det(C - x I) = -x^3 + c2 x^2 - c1 x + c0.
    c2[l] = C.trace();
    c1[l] = C(0, 0) * C(1, 1) + C(0, 0) * C(2, 2) + C(1, 1) * C(2, 2) - C(0, 1) * C(0, 1) -
            C(0, 2) * C(0, 2) - C(1, 2) * C(1, 2);
    c0[l] = C.determinant();
    active[l] = c0[l] > 0.0;  // else singular (exactly planar) up to rounding: 0
  }
  for (int step = 0; step < kMaxNewtonSteps; ++step) {
    bool any = false;
    for (std::size_t l = 0; l < N; ++l) {
      if (!active[l]) continue;
      const double p = ((-x[l] + c2[l]) * x[l] - c1[l]) * x[l] + c0[l];
      const double dp = (-3.0 * x[l] + 2.0 * c2[l]) * x[l] - c1[l];
      const double next = x[l] - p / dp;
      if (!(dp < 0.0) || !(next > x[l])) {
        active[l] = false;
        continue;
      }
      const bool converged = next - x[l] <= kRelativeStep * next;
      x[l] = next;
      active[l] = !converged;
      any = any || active[l];
    }
    if (!any) break;
  }
  return x;
}

PlaneMoments summed(const PlaneMoments& a, const PlaneMoments& b) {
  PlaneMoments sum;
  for (int k = 0; k < kPlaneMomentCount; ++k) sum[k] = a[k] + b[k];
  return sum;
}

}  // namespace

double plane_mean_squared_distance(const QuadricMoments& m) {
  return smallest_covariance_eigenvalues<1>({plane_part(m)})[0];
}

double plane_mean_squared_distance(const PlaneMoments& a, const PlaneMoments& b) {
  return smallest_covariance_eigenvalues<1>({summed(a, b)})[0];
}

std::array<double, 2> plane_mean_squared_distances(const PlaneMoments& a, const PlaneMoments& b0,
                                                   const PlaneMoments& b1) {
  return smallest_covariance_eigenvalues<2>({summed(a, b0), summed(a, b1)});
}

QuadricFit evaluate_quadric(const QuadricSystem& s, const Vector10d& a) {
  QuadricFit fit;
  const double residual = a.dot(s.M * a);
  const double gradient = a.dot(s.G * a);
  fit.coefficients = a;
  fit.solved = gradient > 0.0 && std::isfinite(residual);
  fit.mean_squared_distance = fit.solved ? std::max(residual, 0.0) / gradient : 0.0;
  // min over s of mean |s grad f - n|^2 = 1 - (int grad f . n)^2 / (A int |grad f|^2).
  fit.normal_misfit = s.area > 0.0 && gradient > 0.0
                          ? std::max(1.0 - a.dot(s.g) * a.dot(s.g) / (s.area * gradient), 0.0)
                          : 0.0;
  return fit;
}

namespace {

template <int N>
Eigen::Matrix<double, N, 1> solve_normal_equations(const Eigen::Matrix<double, N, N>& M,
                                                   const Eigen::Matrix<double, N, N>& G,
                                                   const Eigen::Matrix<double, N, 1>& g,
                                                   double lambda, bool& ok) {
  Eigen::Matrix<double, N, N> lhs = M + lambda * G;
  lhs.diagonal().array() += kRidge * lhs.trace() / N;
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(lhs);
  ok = llt.info() == Eigen::Success;
  return ok ? Eigen::Matrix<double, N, 1>(llt.solve(lambda * g))
            : Eigen::Matrix<double, N, 1>::Zero();
}

}  // namespace

QuadricFit fit_quadric(const QuadricSystem& s, double lambda) {
  bool ok = false;
  const Vector10d a = solve_normal_equations<10>(s.M, s.G, s.g, lambda, ok);
  if (!ok) return {};
  return evaluate_quadric(s, a);
}

QuadricFit fit_cylinder(const QuadricSystem& s, const Eigen::Vector3d& axis, double lambda) {
  // Basis (e1, e2) of the cross-section; the cylinder monomials 1, s, t, s^2, st, t^2 with
  // s = e1 . x, t = e2 . x written in the 10 quadric monomials form the columns of T.
  const Eigen::Vector3d u = axis.normalized();
  const Eigen::Vector3d helper =
      std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = u.cross(helper).normalized();
  const Eigen::Vector3d e2 = u.cross(e1);
  Eigen::Matrix<double, 10, 6> T = Eigen::Matrix<double, 10, 6>::Zero();
  auto column = [](const Eigen::Matrix3d& A, const Eigen::Vector3d& b, double c) {
    Quadric q;
    q.A = A;
    q.b = b;
    q.c = c;
    return to_coefficients(q);
  };
  T.col(0) = column(Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero(), 1.0);
  T.col(1) = column(Eigen::Matrix3d::Zero(), e1, 0.0);
  T.col(2) = column(Eigen::Matrix3d::Zero(), e2, 0.0);
  T.col(3) = column(e1 * e1.transpose(), Eigen::Vector3d::Zero(), 0.0);
  T.col(4) =
      column(0.5 * (e1 * e2.transpose() + e2 * e1.transpose()), Eigen::Vector3d::Zero(), 0.0);
  T.col(5) = column(e2 * e2.transpose(), Eigen::Vector3d::Zero(), 0.0);
  const Eigen::Matrix<double, 6, 6> M = T.transpose() * s.M * T;
  const Eigen::Matrix<double, 6, 6> G = T.transpose() * s.G * T;
  const Eigen::Matrix<double, 6, 1> g = T.transpose() * s.g;
  bool ok = false;
  const Eigen::Matrix<double, 6, 1> a = solve_normal_equations<6>(M, G, g, lambda, ok);
  if (!ok) return {};
  return evaluate_quadric(s, T * a);
}

Quadric to_quadric(const Vector10d& a) {
  Quadric q;
  q.c = a[0];
  q.b = Eigen::Vector3d(a[1], a[2], a[3]);
  q.A(0, 0) = a[4];
  q.A(1, 1) = a[5];
  q.A(2, 2) = a[6];
  q.A(0, 1) = q.A(1, 0) = 0.5 * a[7];
  q.A(0, 2) = q.A(2, 0) = 0.5 * a[8];
  q.A(1, 2) = q.A(2, 1) = 0.5 * a[9];
  return q;
}

Vector10d to_coefficients(const Quadric& q) {
  Vector10d a;
  a << q.c, q.b.x(), q.b.y(), q.b.z(), q.A(0, 0), q.A(1, 1), q.A(2, 2), 2.0 * q.A(0, 1),
      2.0 * q.A(0, 2), 2.0 * q.A(1, 2);
  return a;
}

Quadric to_object_frame(const Quadric& qn, const FitFrame& frame) {
  // f_m(x) = R f_n((x - o) / R) = (x - o)^T A (x - o) / R + b^T (x - o) + R c.
  const double R = frame.scale;
  const Eigen::Vector3d& o = frame.origin;
  Quadric q;
  q.A = qn.A / R;
  q.b = qn.b - 2.0 * qn.A * o / R;
  q.c = o.dot(qn.A * o) / R - qn.b.dot(o) + R * qn.c;
  return q;
}

Quadric plane_quadric(const Eigen::Vector3d& normal, double offset) {
  Quadric q;
  q.b = normal;
  q.c = -offset;
  return q;
}

bool homogeneous_rank_at_most_two(const Quadric& q, double relative_tolerance) {
  Eigen::Matrix4d H;
  H.topLeftCorner<3, 3>() = q.A;
  H.topRightCorner<3, 1>() = 0.5 * q.b;
  H.bottomLeftCorner<1, 3>() = 0.5 * q.b.transpose();
  H(3, 3) = q.c;
  // Exact shortcut, no eigenvalues: with two eigenvalues of magnitude <= t M (M the largest),
  // each of the four triple products in e3 = sum of the principal 3x3 minors has a factor
  // <= t M, so |e3| <= 4 t M^3 <= 4 t |H|_F^3. A larger |e3| proves rank >= 3 (the usual case:
  // this test runs on every accepted quadric merge).
  constexpr std::array<std::array<int, 3>, 4> kPrincipalMinors{
      {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
  double e3 = 0.0;
  for (const std::array<int, 3>& keep : kPrincipalMinors)
    e3 += Eigen::Matrix3d(H(keep, keep)).determinant();
  const double frobenius = H.norm();
  if (std::abs(e3) > 4.0 * relative_tolerance * frobenius * frobenius * frobenius) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(H, Eigen::EigenvaluesOnly);
  std::array<double, 4> magnitude{};
  for (int i = 0; i < 4; ++i) magnitude[static_cast<size_t>(i)] = std::abs(eigen.eigenvalues()[i]);
  std::sort(magnitude.begin(), magnitude.end());
  return magnitude[1] <= relative_tolerance * magnitude[3];
}

}  // namespace quadgrasp::segmentation

namespace quadgrasp::segmentation {

double quadric_distance(double value, double gradient_norm, double a_norm) {
  const double f = std::abs(value);
  if (!(f > 0.0)) return 0.0;
  const double root = gradient_norm + std::sqrt(gradient_norm * gradient_norm + 4.0 * a_norm * f);
  return root > 0.0 ? 2.0 * f / root : 0.0;
}

}  // namespace quadgrasp::segmentation
