// Geometric refinement of a fitted ellipsoid or elliptic cylinder: the orthogonal distance
// least-squares fit to the surface's own points, started from the algebraic (moment) fit.
//
// The normal-constrained algebraic fit (fit.hpp) minimises |f| over the faces, not the
// distance to the vertices (an analytic 60/45/30 mm ellipsoid comes out 59.84/44.89/30.03 mm).
// This minimises
//     sum_i w_i d_i^2,   d_i = signed orthogonal distance of point i to the surface,
// over the canonical parameters (centre, rotation, semi-axes) by Levenberg-Marquardt
// iterations (Ahn, Rauh and Warnecke, "Least-squares orthogonal distances fitting of circle,
// sphere, ellipse, hyperbola, and parabola", Pattern Recognition 34, 2001: the Jacobian of
// d from the foot point). Foot points: Eberly, "Distance from a point to an ellipse, an
// ellipsoid, or a hyperellipsoid" (Geometric Tools, 2013): the root t of
// sum_i (a_i q_i / (t + a_i^2))^2 = 1, by safeguarded Newton steps.
//
// Input: weighted points (metres, object frame), an initial canonical form. Output: the
// refined form and the distances before and after. Deterministic; O(points) per iteration.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp::segmentation {

/// Points with weights (here: vertex areas, m^2).
struct WeightedPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
};

/// The vertices of the faces, each weighted by a third of the area of its faces among them:
/// the mesh vertices are the scanner's samples; the weights make the fit area-weighted.
/// slot_of_vertex: scratch with an entry per mesh vertex, all -1 on entry and again on return,
/// so that the cost is O(faces), not O(mesh vertices), per call. Points in first-seen order.
WeightedPoints vertex_samples(const TriangleMesh& mesh, const std::vector<int>& faces,
                              std::vector<int>& slot_of_vertex);
/// The same with its own scratch (O(mesh vertices) more).
WeightedPoints vertex_samples(const TriangleMesh& mesh, const std::vector<int>& faces);

/// x_object = center + rotation * q; the surface is sum_i q_i^2 / radii_i^2 = 1 over the
/// first 3 (ellipsoid) or 2 (elliptic cylinder, column 2 of rotation the axis) coordinates.
struct CanonicalShape {
  bool cylinder = false;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();  ///< m; radii[2] unused for a cylinder
};

struct RefinementOptions {
  /// Levenberg-Marquardt trials, each one pass over the points. Well-determined shapes (a can,
  /// a ball, a bowl) converge in 1-3; shallow patches of long ellipsoids creep along a valley
  /// of nearly equal cost (20 trials: another ~0.3 % of RMS for twice the time).
  int max_iterations = 8;
  /// Stop when a step lowers the weighted mean squared distance by less than this fraction.
  /// (1e-6 of a 0.5 mm RMS moves the parameters by well under a micrometre.)
  double relative_decrease = 1e-6;
};

struct Refinement {
  CanonicalShape shape;      ///< the refined shape (the initial one when nothing improved)
  double rms_before = 0.0;   ///< m, weighted RMS orthogonal distance of the initial shape
  double rms_after = 0.0;    ///< m, the same for the refined shape
  double mean_before = 0.0;  ///< m, weighted mean |distance|, initial shape
  double mean_after = 0.0;   ///< m, refined shape
  int iterations = 0;        ///< accepted steps
};

/// Signed orthogonal distance (positive outside) from q to the ellipse (N = 2) or ellipsoid
/// (N = 3) with these semi-axes, centred at the origin along the coordinate axes, and the
/// foot point.
template <int N>
double ellipsoid_distance(const Eigen::Matrix<double, N, 1>& q,
                          const Eigen::Matrix<double, N, 1>& radii,
                          Eigen::Matrix<double, N, 1>& foot);

/// The shape as a general quadric f = k (q^T C q - 1), C = diag(1 / radii^2), with k > 0
/// (convex: the object inside) or k < 0 (concave) and |k| making the mean |grad f| over the
/// samples 1, as the algebraic fits are scaled (f ~ signed distance, negative inside).
Quadric shape_quadric(const CanonicalShape& shape, bool convex, const WeightedPoints& samples);

/// The orthogonal distance refinement of the shape over the points (see the top).
Refinement refine_shape(const WeightedPoints& points, const CanonicalShape& initial,
                        const RefinementOptions& options = {});

}  // namespace quadgrasp::segmentation
