// Fitting a plane or a quadric to a cluster of faces from its moments (moments.hpp), in O(1)
// of the cluster's size.
//
// All fits work in a normalised frame x_n = (x - origin) / scale (FitFrame: the mesh's
// bounding-box centre and half diagonal), where the monomials are of order one. A quadric is
// the 10-vector a of coefficients of the monomials m(x) = (1, x, y, z, x^2, y^2, z^2, xy, xz,
// yz). The normal-constrained fit minimises
//     int f^2 dA + lambda int |grad f - n|^2 dA,    f = a . m,
// i.e. solves (M + lambda G) a = lambda g (10x10 Cholesky): the normals fix the scale of f
// so that |grad f| ~ 1 and |f| is a distance, and make a fit of one or two faces meaningful.
// lambda = (normal_weight_length / scale)^2 is a squared length in normalised units.
//
// Inputs: QuadricMoments (normalised frame). Outputs: PlaneFit / QuadricFit values; errors are
// in normalised units (multiply by FitFrame::scale for metres).
#pragma once

#include <Eigen/Core>
#include <array>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/segmentation/moments.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp::segmentation {

using Vector10d = Eigen::Matrix<double, 10, 1>;
using Matrix10d = Eigen::Matrix<double, 10, 10>;

/// x_n = (x - origin) / scale.
struct FitFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double scale = 1.0;  ///< m
  Eigen::Vector3d to_normalised(const Eigen::Vector3d& x) const { return (x - origin) / scale; }
};
/// The normalised frame of a mesh: bounding-box centre, half diagonal.
FitFrame fit_frame(const TriangleMesh& mesh);

/// The quadratic forms of the fit: int f^2 = a^T M a, int |grad f|^2 = a^T G a,
/// int grad f . n = a^T g, int |n|^2 = area.
struct QuadricSystem {
  Matrix10d M;
  Matrix10d G;
  Vector10d g;
  double area = 0.0;
};
QuadricSystem assemble_system(const QuadricMoments& moments);
/// The same, written into system (a caller keeping a system saves the 1.7 KB copy).
void assemble_system(const QuadricMoments& moments, QuadricSystem& system);

struct PlaneFit {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, along the mean face normal
  double offset = 0.0;                                ///< normal . x = offset
  double mean_squared_distance = 0.0;
  double normal_misfit = 0.0;  ///< 1 - (mean normal . n_face)^2 (as for quadrics)
  double rms() const;
};
/// Least-squares plane through the area-weighted surface (Garland et al. 2001): the
/// smallest eigenvector of the area covariance. A zero-area cluster gets a zero error.
PlaneFit fit_plane(const QuadricMoments& moments);
/// Just PlaneFit::mean_squared_distance: the smallest eigenvalue of the area covariance, by
/// Newton's method on the characteristic polynomial from 0 (monotone for a polynomial with
/// real roots started below the smallest; a few steps for a near-planar cluster): the cost
/// test of every candidate merge, without the eigenvectors.
double plane_mean_squared_distance(const QuadricMoments& moments);
/// The same for the union of two clusters, from their degree <= 2 moments.
double plane_mean_squared_distance(const PlaneMoments& a, const PlaneMoments& b);
/// The same for a with each of b0 and b1 (the same bits as two calls), the two Newton
/// iterations interleaved: a merged cluster's neighbours are costed in pairs.
std::array<double, 2> plane_mean_squared_distances(const PlaneMoments& a, const PlaneMoments& b0,
                                                   const PlaneMoments& b1);

struct QuadricFit {
  Vector10d coefficients = Vector10d::Zero();
  /// int f^2 / int |grad f|^2: the mean squared first-order distance |f| / |grad f|.
  double mean_squared_distance = 0.0;
  /// Scale-free normal misfit: min over s of mean |s grad f - n|^2, i.e.
  /// 1 - (int grad f . n)^2 / (area int |grad f|^2): 0 when grad f is a constant multiple
  /// of the face normals, 1/4 for a plane pair meeting at a crease.
  double normal_misfit = 0.0;
  bool solved = false;  ///< false when the system could not be factored
  double rms() const;
};
/// Errors of the given coefficients over the faces whose system this is (e.g. a part of the
/// cluster the coefficients were fitted to).
QuadricFit evaluate_quadric(const QuadricSystem& system, const Vector10d& coefficients);
/// The normal-constrained quadric fit, (M + lambda G) a = lambda g.
QuadricFit fit_quadric(const QuadricSystem& system, double lambda);
/// The same fit restricted to elliptic/hyperbolic cylinders along the unit axis (f does not
/// depend on the coordinate along it): a 6x6 solve.
QuadricFit fit_cylinder(const QuadricSystem& system, const Eigen::Vector3d& axis, double lambda);

/// Coefficient vector <-> general form f = x^T A x + b^T x + c (same frame).
Quadric to_quadric(const Vector10d& coefficients);
Vector10d to_coefficients(const Quadric& quadric);

/// The quadric expressed in object coordinates (metres), scaled so that |grad f| keeps its
/// size in normalised units (~1 on the surface).
Quadric to_object_frame(const Quadric& normalised, const FitFrame& frame);
/// A plane fit as a quadric with A = 0, in object coordinates.
Quadric plane_quadric(const Eigen::Vector3d& normal, double offset);

/// Rank test of the 4x4 homogeneous matrix [[A, b/2], [b^T/2, c]]: a plane pair (two planes
/// meeting at a crease) has rank <= 2, as do lines and points. relative_tolerance compares
/// eigenvalue magnitudes with the largest.
bool homogeneous_rank_at_most_two(const Quadric& quadric, double relative_tolerance);

/// Taubin's second-order lower bound of the distance from x to {f = 0} (G. Taubin, "Distance
/// approximations for rasterizing implicit curves", ACM TOG 13(1), 1994): the smallest d >= 0
/// with |f| = |grad f| d + |A| d^2, where |A| >= the spectral norm of the quadratic part.
/// Unlike the first-order |f| / |grad f| it stays bounded where |grad f| is small (a thin
/// shaft's tip). Inputs: f(x), |grad f(x)|, |A|.
double quadric_distance(double value, double gradient_norm, double a_norm);

}  // namespace quadgrasp::segmentation
