// What a finished cluster is reported as (classify.hpp).
#include "quadgrasp/segmentation/classify.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

namespace quadgrasp::segmentation {
namespace {

// Occam among quadrics: a cylinder along the flattest axis wins a near tie.
void prefer_cylinder(const QuadricSystem& system, const QuadricFit& fit, const Quadric& qn,
                     const Eigen::Vector3d& centroid, const FitFrame& frame, double lambda,
                     const SegmentationOptions& options, Classification& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(qn.A);
  int flattest = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(eigen.eigenvalues()[i]) < std::abs(eigen.eigenvalues()[flattest])) flattest = i;
  const QuadricFit cylinder = fit_cylinder(system, eigen.eigenvectors().col(flattest), lambda);
  if (!cylinder.solved) return;
  // Semi-axes go as 1 / sqrt|eigenvalue|: the flattest axis against the next one.
  std::array<double, 3> magnitude{};
  for (int i = 0; i < 3; ++i) magnitude[static_cast<size_t>(i)] = std::abs(eigen.eigenvalues()[i]);
  std::sort(magnitude.begin(), magnitude.end());
  const SurfaceType type = c.form.type;
  const bool long_axis =
      (type == SurfaceType::kEllipsoid || type == SurfaceType::kHyperboloidOneSheet) &&
      magnitude[1] >=
          options.cylinder_min_axis_ratio * options.cylinder_min_axis_ratio * magnitude[0];
  const double cylinder_rms = cylinder.rms() * frame.scale;
  const bool near_tie = cylinder.rms() <= options.cylinder_error_ratio * fit.rms() ||
                        cylinder_rms <= options.cylinder_tolerance_fraction * options.tolerance ||
                        (long_axis && cylinder_rms <= options.tolerance);
  if (!near_tie) return;
  const Quadric qc = to_object_frame(to_quadric(cylinder.coefficients), frame);
  const CanonicalForm cylinder_form = canonical_form(qc, centroid, options.classification);
  if (cylinder_form.type != SurfaceType::kEllipticCylinder) return;
  c.quadric = qc;
  c.form = cylinder_form;
}

// A quadric patch that is nearly flat (SegmentationOptions::flat_*): its plane fits within a
// small multiple of the tolerance, its normal turns little across its extent and bends it by
// only a few tolerances (sagitta), and its faces' normals agree with the plane's.
bool nearly_flat(const TriangleMesh& mesh, const std::vector<int>& faces,
                 const QuadricMoments& moments, const FitFrame& frame,
                 const SegmentationOptions& options, const Quadric& quadric) {
  // A uniform segment of length L has variance L^2 / 12.
  constexpr double kExtentPerDeviation2 = 12.0;
  const double area = moments.area();
  if (!(area > 0.0)) return false;
  const double plane_rms = std::sqrt(plane_mean_squared_distance(moments)) * frame.scale;
  if (!(plane_rms <= options.flat_plane_error_ratio * options.tolerance)) return false;
  const PlaneFit plane = fit_plane(moments);
  if (!(plane.normal_misfit <= options.flat_max_normal_misfit)) return false;
  const Eigen::Vector3d mean = moments.first() / area;
  const Eigen::Matrix3d covariance = moments.second() / area - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance, Eigen::EigenvaluesOnly);
  const double extent =
      std::sqrt(kExtentPerDeviation2 * std::max(eigen.eigenvalues()[2], 0.0)) * frame.scale;
  double curvature = 0.0;
  for (int f : faces)
    for (const Eigen::Vector3d& x : mesh.corners(f))
      curvature = std::max(curvature, std::abs(principal_curvatures(quadric, x).curvature1));
  // Sagitta of a circular arc of chord L and curvature k: L^2 k / 8.
  constexpr double kSagittaPerChord2Curvature = 1.0 / 8.0;
  return extent * curvature <= options.flat_max_bending &&
         kSagittaPerChord2Curvature * extent * extent * curvature <=
             options.flat_max_sagitta_ratio * options.tolerance;
}

}  // namespace

Classification classify_surface(const TriangleMesh& mesh, const std::vector<int>& faces,
                                const QuadricMoments& moments, const FitFrame& frame,
                                bool merged_as_quadric, const SegmentationOptions& options) {
  Classification c;
  const bool plane_fits =
      std::sqrt(plane_mean_squared_distance(moments)) * frame.scale <= options.tolerance;
  if (!merged_as_quadric || plane_fits || !(moments.area() > 0.0)) return c;
  const double lambda = std::pow(options.normal_weight_length / frame.scale, 2);
  const QuadricSystem system = assemble_system(moments);
  const QuadricFit fit = fit_quadric(system, lambda);
  const Eigen::Vector3d centroid = frame.origin + frame.scale * moments.first() / moments.area();
  const Quadric qn = to_quadric(fit.coefficients);
  c.plane = false;
  c.quadric = to_object_frame(qn, frame);
  c.form = canonical_form(c.quadric, centroid, options.classification);
  if (c.form.type != SurfaceType::kEllipticCylinder)
    prefer_cylinder(system, fit, qn, centroid, frame, lambda, options, c);
  if (nearly_flat(mesh, faces, moments, frame, options, c.quadric)) {
    c.plane = true;
    c.nearly_flat = true;
  }
  return c;
}

}  // namespace quadgrasp::segmentation
