#include "quadgrasp/segmentation/refine.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace quadgrasp::segmentation {

WeightedPoints vertex_samples(const TriangleMesh& mesh, const std::vector<int>& faces,
                              std::vector<int>& slot_of_vertex) {
  WeightedPoints samples;
  std::vector<int> vertices;  // in first-seen order
  for (int f : faces) {
    const double third = face_area(mesh, f) / 3.0;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces[static_cast<size_t>(f)][k];
      int& slot = slot_of_vertex[static_cast<size_t>(v)];
      if (slot < 0) {
        slot = static_cast<int>(vertices.size());
        vertices.push_back(v);
        samples.weights.push_back(0.0);
      }
      samples.weights[static_cast<size_t>(slot)] += third;
    }
  }
  // Zero-weight vertices (of zero-area faces only) carry no information.
  size_t kept = 0;
  for (size_t i = 0; i < vertices.size(); ++i) {
    slot_of_vertex[static_cast<size_t>(vertices[i])] = -1;
    if (!(samples.weights[i] > 0.0)) continue;
    samples.weights[kept++] = samples.weights[i];
    samples.points.push_back(mesh.vertices[static_cast<size_t>(vertices[i])]);
  }
  samples.weights.resize(kept);
  return samples;
}

WeightedPoints vertex_samples(const TriangleMesh& mesh, const std::vector<int>& faces) {
  std::vector<int> slot_of_vertex(static_cast<size_t>(mesh.vertex_count()), -1);
  return vertex_samples(mesh, faces, slot_of_vertex);
}

template <int N>
double ellipsoid_distance(const Eigen::Matrix<double, N, 1>& q,
                          const Eigen::Matrix<double, N, 1>& radii,
                          Eigen::Matrix<double, N, 1>& foot) {
  using Vector = Eigen::Matrix<double, N, 1>;
  // Newton steps on t: a relative step this small is at rounding level.
  constexpr int kMaxSteps = 40;
  constexpr double kRelativeStep = 1e-12;  // t ~ a d: distance error ~1e-12 a
  // A component with a_i |q_i| below this fraction of a_i^2 is on the coordinate plane: its
  // foot component is 0 and it drops out of the root equation (Eberly's reduced problem).
  constexpr double kOnPlane = 1e-12;
  const Vector a2 = radii.cwiseProduct(radii);
  Vector aq = radii.cwiseProduct(q.cwiseAbs());
  const double algebraic = (q.array() / radii.array()).square().sum() - 1.0;
  auto first_order = [&] {
    const Vector gradient = 2.0 * q.cwiseQuotient(a2);
    const double g = gradient.norm();
    const double d = g > 0.0 ? algebraic / g : 0.0;
    foot = g > 0.0 ? Vector(q - d * gradient / g) : q;
    return d;
  };
  int m = -1;  // the smallest active axis
  for (int i = 0; i < N; ++i) {
    if (!(aq[i] > kOnPlane * a2[i])) {
      aq[i] = 0.0;
    } else if (m < 0 || radii[i] < radii[m]) {
      m = i;
    }
  }
  if (m < 0) return first_order();  // the centre
  // G(t) = sum (a_i |q_i| / (t + a_i^2))^2 - 1 decreases and is convex on t > -a_m^2; its
  // root lies in [lo, hi] (Eberly).
  double lo = -a2[m] + aq[m];
  double hi = -a2[m] + aq.norm();
  // Start from the first-order foot point: q - y = t y / a^2, |q - y| ~ F(q) / |grad F(q)|,
  // so t ~ F(q) / (2 |q / a^2|^2), a few Newton steps from the root near the surface.
  const double t0 = algebraic / (2.0 * q.cwiseQuotient(a2).squaredNorm());
  double t = std::clamp(std::isfinite(t0) ? t0 : 0.0, lo, hi);
  for (int step = 0; step < kMaxSteps; ++step) {
    const Vector r = (aq.array() / (a2.array() + t)).matrix();
    const double G = r.squaredNorm() - 1.0;
    if (G == 0.0) break;
    (G > 0.0 ? lo : hi) = t;
    const double dG = -2.0 * (r.array().square() / (a2.array() + t)).sum();
    double next = t - G / dG;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - t) <= kRelativeStep * (std::abs(t) + a2[m]);
    t = next;
    if (converged) break;
  }
  // The reduced root is the foot only if it lies beyond every dropped axis's pole (always
  // near the surface; not for a point deep inside, near the centre).
  if (!((a2.array() + t) > 0.0).all()) return first_order();
  foot = (a2.cwiseProduct(q).array() / (a2.array() + t)).matrix();
  const double d = (q - foot).norm();
  return algebraic > 0.0 ? d : -d;
}

template double ellipsoid_distance<2>(const Eigen::Vector2d&, const Eigen::Vector2d&,
                                      Eigen::Vector2d&);
template double ellipsoid_distance<3>(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                      Eigen::Vector3d&);

namespace {

// Parameters of a step, in the shape's own frame: centre offset (3; a cylinder uses the two
// cross-section ones), rotation vector (3), semi-axes (3; a cylinder uses two).
constexpr int kMaxParameters = 9;
using Jacobian = Eigen::Matrix<double, kMaxParameters, 1>;
using Normal = Eigen::Matrix<double, kMaxParameters, kMaxParameters>;

struct Pass {
  double mean_square = 0.0;  // weighted
  double mean_abs = 0.0;
  Normal H = Normal::Zero();      // sum w J J^T / W
  Jacobian g = Jacobian::Zero();  // sum w J d / W
};

// Distance, its gradient wrt q (the outward unit normal at the foot point) and wrt the radii.
template <int N>
double distance_and_derivatives(const Eigen::Matrix<double, N, 1>& q,
                                const Eigen::Matrix<double, N, 1>& radii,
                                Eigen::Matrix<double, N, 1>& normal,
                                Eigen::Matrix<double, N, 1>& d_radii) {
  using Vector = Eigen::Matrix<double, N, 1>;
  Vector foot;
  const double d = ellipsoid_distance<N>(q, radii, foot);
  // F(y) = sum y_i^2 / a_i^2 - 1: grad_y F = 2 y / a^2, dF/da_k = -2 y_k^2 / a_k^3, and
  // dd/da_k = (dF/da_k) / |grad_y F| at the foot point.
  const Vector half_gradient = foot.cwiseQuotient(radii.cwiseProduct(radii));
  const double norm = half_gradient.norm();
  if (!(norm > 0.0)) {
    normal.setZero();
    d_radii.setZero();
    return d;
  }
  normal = half_gradient / norm;
  d_radii = -(foot.cwiseProduct(foot).array() / radii.array().cube()).matrix() / norm;
  return d;
}

Pass evaluate(const WeightedPoints& samples, const CanonicalShape& shape) {
  Pass pass;
  double total = 0.0;
  const Eigen::Matrix3d Rt = shape.rotation.transpose();
  for (size_t i = 0; i < samples.points.size(); ++i) {
    const double w = samples.weights[i];
    const Eigen::Vector3d q = Rt * (samples.points[i] - shape.center);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    Jacobian J = Jacobian::Zero();
    double d = 0.0;
    if (shape.cylinder) {
      Eigen::Vector2d n2, da;
      d = distance_and_derivatives<2>(q.head<2>(), shape.radii.head<2>(), n2, da);
      n.head<2>() = n2;
      J.segment<2>(6) = da;
    } else {
      Eigen::Vector3d da;
      d = distance_and_derivatives<3>(q, shape.radii, n, da);
      J.segment<3>(6) = da;
    }
    // q = R^T (x - c): c = c0 + R dc gives dq/d(dc) = -I; R = R0 exp([w]) gives
    // dq/dw = [q]_x, so dd/dw = n x q.
    J.head<3>() = -n;
    J.segment<3>(3) = n.cross(q);
    pass.mean_square += w * d * d;
    pass.mean_abs += w * std::abs(d);
    pass.H.selfadjointView<Eigen::Lower>().rankUpdate(J, w);
    pass.g += w * d * J;
    total += w;
  }
  pass.H = pass.H.selfadjointView<Eigen::Lower>();
  if (total > 0.0) {
    pass.mean_square /= total;
    pass.mean_abs /= total;
    pass.H /= total;
    pass.g /= total;
  }
  return pass;
}

CanonicalShape apply_step(const CanonicalShape& shape, const Jacobian& step) {
  CanonicalShape next = shape;
  next.center += shape.rotation * step.head<3>();
  const Eigen::Vector3d w = step.segment<3>(3);
  const double angle = w.norm();
  if (angle > 0.0) next.rotation = shape.rotation * Eigen::AngleAxisd(angle, w / angle).matrix();
  next.radii += step.segment<3>(6);
  return next;
}

// Radii decreasing (columns permuted with them), a proper rotation; a cylinder keeps its axis
// in column 2.
void order_radii(CanonicalShape& shape) {
  const int n = shape.cylinder ? 2 : 3;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (shape.radii[j] > shape.radii[i]) {
        std::swap(shape.radii[i], shape.radii[j]);
        shape.rotation.col(i).swap(shape.rotation.col(j));
      }
  if (shape.rotation.determinant() < 0.0) shape.rotation.col(0) = -shape.rotation.col(0);
}

}  // namespace

Quadric shape_quadric(const CanonicalShape& shape, bool convex, const WeightedPoints& samples) {
  Eigen::Vector3d c = shape.radii.cwiseProduct(shape.radii).cwiseInverse();
  if (shape.cylinder) c[2] = 0.0;
  // |grad f| = 2 k |C q| on the surface: k makes its weighted mean 1 over the samples.
  double sum = 0.0, total = 0.0;
  for (size_t i = 0; i < samples.points.size(); ++i) {
    const Eigen::Vector3d q = shape.rotation.transpose() * (samples.points[i] - shape.center);
    sum += samples.weights[i] * 2.0 * c.cwiseProduct(q).norm();
    total += samples.weights[i];
  }
  const double k = (convex ? 1.0 : -1.0) * (sum > 0.0 ? total / sum : 1.0);
  Quadric quadric;
  quadric.A = k * shape.rotation * c.asDiagonal() * shape.rotation.transpose();
  quadric.b = -2.0 * quadric.A * shape.center;
  quadric.c = shape.center.dot(quadric.A * shape.center) - k;
  return quadric;
}

Refinement refine_shape(const WeightedPoints& samples, const CanonicalShape& initial,
                        const RefinementOptions& options) {
  // Marquardt's damping: starting value, factor per rejected/accepted step, give-up level.
  constexpr double kInitialDamping = 1e-3;
  constexpr double kDampingFactor = 10.0;
  constexpr double kMinDamping = 1e-9;
  constexpr double kMaxDamping = 1e8;
  // Ridge relative to the largest curvature of the cost: the directions that do not change
  // the surface (a sphere's rotation, a circular cylinder's spin, a cylinder's axial shift)
  // have zero curvature.
  constexpr double kRidge = 1e-12;
  Refinement result;
  result.shape = initial;
  Pass current = evaluate(samples, initial);
  result.rms_before = std::sqrt(current.mean_square);
  result.mean_before = current.mean_abs;
  // The parameters a cylinder uses: centre offsets 0, 1, rotations 3-5, radii 6, 7.
  std::vector<int> used;
  for (int k = 0; k < kMaxParameters; ++k)
    if (!initial.cylinder || (k != 2 && k != 8)) used.push_back(k);
  const int n = static_cast<int>(used.size());
  double damping = kInitialDamping;
  for (int trial = 0; trial < options.max_iterations && current.mean_square > 0.0; ++trial) {
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      b[i] = -current.g[used[static_cast<size_t>(i)]];
      for (int j = 0; j < n; ++j)
        A(i, j) = current.H(used[static_cast<size_t>(i)], used[static_cast<size_t>(j)]);
    }
    const double largest = A.diagonal().maxCoeff();
    A.diagonal() += damping * A.diagonal() + Eigen::VectorXd::Constant(n, kRidge * largest);
    const Eigen::VectorXd x = A.ldlt().solve(b);
    Jacobian step = Jacobian::Zero();
    for (int i = 0; i < n; ++i) step[used[static_cast<size_t>(i)]] = x[i];
    // The Gauss-Newton model mean (d + J step)^2 predicts the decrease of a nearly undamped
    // step; converged when it is negligible (saves the pass that would confirm it). A heavily
    // damped step after a rejection predicts little by construction: no stop then.
    const double predicted = -(2.0 * current.g.dot(step) + step.dot(current.H * step));
    if (damping <= kInitialDamping && predicted < options.relative_decrease * current.mean_square)
      break;
    const CanonicalShape next = apply_step(result.shape, step);
    const int radii_used = initial.cylinder ? 2 : 3;
    const bool valid = x.allFinite() && (next.radii.head(radii_used).array() > 0.0).all();
    if (valid) {
      const Pass trial_pass = evaluate(samples, next);
      if (trial_pass.mean_square < current.mean_square) {
        const double decrease =
            (current.mean_square - trial_pass.mean_square) / current.mean_square;
        result.shape = next;
        current = trial_pass;
        ++result.iterations;
        damping = std::max(damping / kDampingFactor, kMinDamping);
        if (decrease < options.relative_decrease) break;
        continue;
      }
    }
    damping *= kDampingFactor;
    if (damping > kMaxDamping) break;
  }
  order_radii(result.shape);
  result.rms_after = std::sqrt(current.mean_square);
  result.mean_after = current.mean_abs;
  return result;
}

}  // namespace quadgrasp::segmentation
