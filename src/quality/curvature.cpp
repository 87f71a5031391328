#include "quadgrasp/quality/curvature.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace quadgrasp {
namespace {

// Relative size below which a vector counts as zero (gradient, projected pad axis).
constexpr double kDegenerateRelative = 1e-12;

// Tangent basis from the pad axes: u = pad_u projected on the tangent plane, v = n x u.
void tangent_basis(const Eigen::Vector3d& normal, const Eigen::Vector3d& pad_u,
                   const Eigen::Vector3d& pad_v, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  u = pad_u - pad_u.dot(normal) * normal;
  if (u.norm() <= kDegenerateRelative * std::max(1.0, pad_u.norm())) {
    // pad_u along the normal: fall back on pad_v for the first axis.
    v = pad_v - pad_v.dot(normal) * normal;
    if (v.norm() <= kDegenerateRelative * std::max(1.0, pad_v.norm()))
      throw std::invalid_argument("pad axes are parallel to the contact normal");
    v.normalize();
    u = v.cross(normal);
    return;
  }
  u.normalize();
  v = normal.cross(u);
  // Keep v on the side of pad_v so the pad's coordinates keep their sense.
  if (v.dot(pad_v) < 0.0) {
    u = -u;
    v = -v;
  }
}

LocalShape shape_from_hessian(const Eigen::Matrix3d& hessian, const Eigen::Vector3d& gradient,
                              const Eigen::Vector3d& normal, const Eigen::Vector3d& pad_u,
                              const Eigen::Vector3d& pad_v) {
  LocalShape shape;
  const double n_norm = normal.norm();
  if (!(n_norm > 0.0)) throw std::invalid_argument("contact normal is zero");
  const Eigen::Vector3d n = normal / n_norm;
  tangent_basis(n, pad_u, pad_v, shape.tangent_u, shape.tangent_v);
  const double g_n = gradient.dot(n);
  const double scale = hessian.norm() + gradient.norm();
  if (scale == 0.0) {
    // A plane fit with b = 0 cannot happen; a zero quadric is flat by convention.
    return shape;
  }
  if (hessian.norm() == 0.0) return shape;  // a plane: II = 0 whatever the gradient
  if (std::abs(g_n) <= kDegenerateRelative * scale)
    throw std::invalid_argument("quadric gradient at the contact is zero or tangent to the normal");
  Eigen::Matrix<double, 3, 2> t;
  t.col(0) = shape.tangent_u;
  t.col(1) = shape.tangent_v;
  // Goldman (2005): II = T^T H T / (grad F . n).
  shape.hessian = t.transpose() * hessian * t / g_n;
  shape.hessian(0, 1) = shape.hessian(1, 0) = 0.5 * (shape.hessian(0, 1) + shape.hessian(1, 0));
  principal_decomposition(shape.hessian, shape.curvatures, shape.directions);
  return shape;
}

}  // namespace

void principal_decomposition(const Eigen::Matrix2d& form, Eigen::Vector2d& curvatures,
                             Eigen::Matrix2d& directions) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  eig.computeDirect(form);  // closed form for 2x2
  // Eigen sorts ascending; we want kappa_1 >= kappa_2.
  curvatures = Eigen::Vector2d(eig.eigenvalues()(1), eig.eigenvalues()(0));
  directions.col(0) = eig.eigenvectors().col(1);
  directions.col(1) = eig.eigenvectors().col(0);
  // A deterministic sign: first nonzero component positive.
  for (int c = 0; c < 2; ++c) {
    const Eigen::Vector2d d = directions.col(c);
    const double lead = std::abs(d(0)) > 1e-12 ? d(0) : d(1);
    if (lead < 0.0) directions.col(c) = -d;
  }
}

LocalShape quadric_local_shape(const Quadric& quadric, const Eigen::Vector3d& point,
                               const Eigen::Vector3d& normal, const Eigen::Vector3d& pad_u,
                               const Eigen::Vector3d& pad_v) {
  return shape_from_hessian(2.0 * quadric.A, quadric.gradient(point), normal, pad_u, pad_v);
}

LocalShape surface_local_shape(const Surface& surface, const Eigen::Vector3d& point,
                               const Eigen::Vector3d& normal, const Eigen::Vector3d& pad_u,
                               const Eigen::Vector3d& pad_v) {
  switch (surface.type) {
    case SurfaceType::kPlane:
      return shape_from_hessian(Eigen::Matrix3d::Zero(), normal, normal, pad_u, pad_v);
    case SurfaceType::kEllipticCylinder: {
      const Eigen::Vector3d a = surface.axis().normalized();
      const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - a * a.transpose();
      return shape_from_hessian(across * (2.0 * surface.quadric.A) * across,
                                surface.quadric.gradient(point), normal, pad_u, pad_v);
    }
    default:
      return quadric_local_shape(surface.quadric, point, normal, pad_u, pad_v);
  }
}

}  // namespace quadgrasp
