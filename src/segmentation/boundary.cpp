#include "quadgrasp/segmentation/boundary.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace quadgrasp {

BoundaryEllipse region_ellipse(const Eigen::Vector3d& center, const Eigen::Matrix3d& covariance,
                               const Eigen::Vector3d& normal) {
  BoundaryEllipse e;
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(P * covariance * P);
  e.center = center;
  Eigen::Vector3d major = P * eigen.eigenvectors().col(2);
  e.major_axis = major.norm() > 0.0 ? Eigen::Vector3d(major.normalized()) : n.unitOrthogonal();
  e.minor_axis = n.cross(e.major_axis).normalized();
  e.major_radius = 2.0 * std::sqrt(std::max(eigen.eigenvalues()[2], 0.0));
  e.minor_radius = 2.0 * std::sqrt(std::max(eigen.eigenvalues()[1], 0.0));
  return e;
}

}  // namespace quadgrasp
