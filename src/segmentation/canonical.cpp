#include "quadgrasp/segmentation/canonical.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace quadgrasp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Column order for the contract of Surface::rotation: returns the eigen indices in order.
std::array<int, 3> column_order(SurfaceType type, const Eigen::Vector3d& c,
                                const std::array<bool, 3>& zero) {
  std::array<int, 3> order{0, 1, 2};
  auto by_coefficient = [&](int i, int j) { return c[i] < c[j]; };  // radii decreasing
  switch (type) {
    case SurfaceType::kEllipsoid:
      std::sort(order.begin(), order.end(), by_coefficient);
      break;
    case SurfaceType::kEllipticCylinder:
    case SurfaceType::kHyperbolicCylinder:
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid:
      // The vanishing direction (the axis) last, the others by decreasing radius.
      std::sort(order.begin(), order.end(), [&](int i, int j) {
        if (zero[i] != zero[j]) return !zero[i];
        return std::abs(c[i]) < std::abs(c[j]);
      });
      break;
    case SurfaceType::kHyperboloidOneSheet:
    case SurfaceType::kHyperboloidTwoSheets:
    case SurfaceType::kCone:
      // Majority sign first (by decreasing radius), the odd one out last.
      {
        const int positives = static_cast<int>(c[0] > 0) + (c[1] > 0) + (c[2] > 0);
        const bool majority_positive = positives >= 2;
        std::sort(order.begin(), order.end(), [&](int i, int j) {
          const bool mi = (c[i] > 0) == majority_positive, mj = (c[j] > 0) == majority_positive;
          if (mi != mj) return mi;
          return std::abs(c[i]) < std::abs(c[j]);
        });
      }
      break;
    default:
      std::sort(order.begin(), order.end(), [&](int i, int j) {
        if (zero[i] != zero[j]) return !zero[i];
        return std::abs(c[i]) < std::abs(c[j]);
      });
  }
  return order;
}

}  // namespace

CanonicalForm canonical_form(const Quadric& q, const Eigen::Vector3d& patch_centroid,
                             const ClassificationTolerances& tol) {
  CanonicalForm form;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(q.A);
  const Eigen::Vector3d lambda = eigen.eigenvalues();
  const Eigen::Matrix3d V = eigen.eigenvectors();
  const double largest = lambda.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) {
    // A plane: n . x = d with n = b / |b|.
    form.type = q.b.norm() > 0.0 ? SurfaceType::kPlane : SurfaceType::kDegenerate;
    const Eigen::Vector3d n =
        q.b.norm() > 0.0 ? Eigen::Vector3d(q.b.normalized()) : Eigen::Vector3d::UnitZ();
    form.center = patch_centroid - (n.dot(patch_centroid) + q.c / std::max(q.b.norm(), 1e-300)) * n;
    form.rotation.col(2) = n;
    form.rotation.col(0) = n.unitOrthogonal();
    form.rotation.col(1) = n.cross(form.rotation.col(0));
    return form;
  }
  std::array<bool, 3> zero{};
  int nonzero = 0;
  for (int i = 0; i < 3; ++i) {
    zero[static_cast<size_t>(i)] = std::abs(lambda[i]) <= tol.zero_eigenvalue_ratio * largest;
    nonzero += zero[static_cast<size_t>(i)] ? 0 : 1;
  }
  // Centre: stationary point within the non-vanishing directions, the patch centroid's
  // projection along the vanishing ones.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();  // grad f . v_i along vanishing axes
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = V.col(i);
    if (zero[static_cast<size_t>(i)]) {
      center += v.dot(patch_centroid) * v;
      linear[i] = v.dot(q.b + 2.0 * q.A * patch_centroid);
    } else {
      center += -0.5 * v.dot(q.b) / lambda[i] * v;
    }
  }
  const double k = q.value(center);
  bool has_linear = false;
  for (int i = 0; i < 3; ++i)
    has_linear |= zero[static_cast<size_t>(i)] && std::abs(linear[i]) > tol.linear_term;
  const bool k_zero = std::abs(k) * largest <= tol.zero_constant_ratio;

  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  if (!k_zero) {
    for (int i = 0; i < 3; ++i) c[i] = zero[static_cast<size_t>(i)] ? 0.0 : lambda[i] / -k;
  } else {
    for (int i = 0; i < 3; ++i) c[i] = zero[static_cast<size_t>(i)] ? 0.0 : lambda[i] / largest;
  }
  int positive = 0, negative = 0;
  for (int i = 0; i < 3; ++i) {
    if (zero[static_cast<size_t>(i)]) continue;
    (c[i] > 0 ? positive : negative) += 1;
  }
  SurfaceType type = SurfaceType::kDegenerate;
  if (nonzero == 3) {
    if (k_zero) {
      type = (positive > 0 && negative > 0) ? SurfaceType::kCone : SurfaceType::kDegenerate;
    } else if (positive == 3) {
      type = SurfaceType::kEllipsoid;
    } else if (positive == 2) {
      type = SurfaceType::kHyperboloidOneSheet;
    } else if (positive == 1) {
      type = SurfaceType::kHyperboloidTwoSheets;
    }
  } else if (nonzero == 2) {
    if (has_linear) {
      type = (positive == 2 || negative == 2) ? SurfaceType::kEllipticParaboloid
                                              : SurfaceType::kHyperbolicParaboloid;
    } else if (!k_zero && positive == 2) {
      type = SurfaceType::kEllipticCylinder;
    } else if (!k_zero && positive == 1) {
      type = SurfaceType::kHyperbolicCylinder;
    }
  } else if (nonzero == 1 && has_linear) {
    type = SurfaceType::kParabolicCylinder;
  }
  form.type = type;
  form.center = center;
  const std::array<int, 3> order = column_order(type, c, zero);
  for (int j = 0; j < 3; ++j) {
    const int i = order[static_cast<size_t>(j)];
    form.rotation.col(j) = V.col(i);
    form.coefficients[j] = c[i];
    form.radii[j] = c[i] == 0.0 ? kInfinity : 1.0 / std::sqrt(std::abs(c[i]));
  }
  if (form.rotation.determinant() < 0.0) form.rotation.col(0) = -form.rotation.col(0);
  if (has_linear) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += zero[static_cast<size_t>(i)] ? 0.0 : lambda[i];
    form.convex = sum > 0.0;
  } else {
    form.convex = k < 0.0;
  }
  return form;
}

double PrincipalCurvatures::radius1() const {
  return curvature1 == 0.0 ? kInfinity : 1.0 / std::abs(curvature1);
}
double PrincipalCurvatures::radius2() const {
  return curvature2 == 0.0 ? kInfinity : 1.0 / std::abs(curvature2);
}

PrincipalCurvatures principal_curvatures(const Quadric& q, const Eigen::Vector3d& x) {
  PrincipalCurvatures pc;
  const Eigen::Vector3d gradient = q.gradient(x);
  const double g = gradient.norm();
  if (!(g > 0.0)) return pc;
  pc.normal = gradient / g;
  const Eigen::Vector3d t1 = pc.normal.unitOrthogonal();
  const Eigen::Vector3d t2 = pc.normal.cross(t1);
  Eigen::Matrix<double, 3, 2> T;
  T << t1, t2;
  const Eigen::Matrix2d shape = T.transpose() * (2.0 * q.A) * T / g;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(shape);
  int first = std::abs(eigen.eigenvalues()[0]) >= std::abs(eigen.eigenvalues()[1]) ? 0 : 1;
  pc.curvature1 = eigen.eigenvalues()[first];
  pc.curvature2 = eigen.eigenvalues()[1 - first];
  pc.direction1 = T * eigen.eigenvectors().col(first);
  pc.direction2 = T * eigen.eigenvectors().col(1 - first);
  return pc;
}

PrincipalCurvatures principal_curvatures(const Surface& surface, const Eigen::Vector3d& x) {
  if (surface.type == SurfaceType::kPlane) {
    PrincipalCurvatures pc;
    pc.normal = surface.plane().normal;
    pc.direction1 = surface.rotation.col(0);
    pc.direction2 = surface.rotation.col(1);
    return pc;
  }
  return principal_curvatures(surface.quadric, x);
}

}  // namespace quadgrasp
