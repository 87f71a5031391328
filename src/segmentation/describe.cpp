// Turning clusters into Surfaces: the final fit of each cluster, its canonical form, errors
// in metres, boundary, neighbours.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "cluster.hpp"
#include "quadgrasp/segmentation/boundary.hpp"
#include "quadgrasp/segmentation/classify.hpp"
#include "quadgrasp/segmentation/refine.hpp"

namespace quadgrasp::segmentation {
namespace {

struct Cluster {
  int node = 0;
  bool quadric = false;
  std::vector<int> faces;  // ascending
  QuadricMoments moments;
};

// Adds face f's moments to a cluster's: all of them where the cluster merged as a quadric
// (its quadric is fitted again); else only what a plane's description reads (fit_plane and
// the plane test: the degree <= 2 moments and the area vector), a quarter of the work. The
// numbers are face_moment()'s (triangle_plane_moments() is its first ten, the area vector
// its n * area); the other sums stay 0, unread. A zero-area face adds nothing either way.
void add_face_moments(const TriangleMesh& mesh, const FitFrame& frame, int f, bool quadric,
                      QuadricMoments& sum) {
  if (quadric) {
    sum += face_moment(mesh, frame, f);
    return;
  }
  const auto [a, b, c] = mesh.corners(f);
  const Eigen::Vector3d na = frame.to_normalised(a), nb = frame.to_normalised(b),
                        nc = frame.to_normalised(c);
  const double area = 0.5 * (nb - na).cross(nc - na).norm();
  if (!(area > 0.0)) return;
  const PlaneMoments plane = triangle_plane_moments(na, nb, nc);
  for (int k = 0; k < kPlaneMomentCount; ++k) sum.monomial[k] += plane[k];
  const Eigen::Vector3d n = face_normal(mesh, f);
  for (int i = 0; i < 3; ++i) sum.normal[i] += n[i] * area;
}

// RMS (area-weighted, by the degree-4 rule) and max (rule points and corners) of the
// distance over the faces: Taubin's second-order bound for quadrics (fit.hpp; the
// first-order |f| / |grad f| blows up where |grad f| is small), exact for planes.
// Returns the area (m^2, by the same rule) where the distance exceeds misfit_limit. A vertex
// shared by several of the faces is measured once (the max is the same): slot_of_vertex is
// the all -1 scratch of vertex_samples(), marked here and restored.
double measure_errors(const TriangleMesh& mesh, const std::vector<int>& faces, const Quadric& q,
                      double misfit_limit, std::vector<int>& slot_of_vertex, Surface& s) {
  const TriangleRule& rule = dunavant_degree4();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(q.A, Eigen::EigenvaluesOnly);
  const double a_norm = eigen.eigenvalues().cwiseAbs().maxCoeff();
  auto distance = [&](const Eigen::Vector3d& x) {
    return quadric_distance(q.value(x), q.gradient(x).norm(), a_norm);
  };
  double sum = 0.0, area = 0.0, worst = 0.0, misfit_area = 0.0;
  std::vector<int> measured;  // the vertices marked
  for (int f : faces) {
    const auto corners = mesh.corners(f);
    const double a = face_area(mesh, f);
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces[static_cast<size_t>(f)][k];
      int& mark = slot_of_vertex[static_cast<size_t>(v)];
      if (mark >= 0) continue;
      mark = 0;
      measured.push_back(v);
      worst = std::max(worst, distance(corners[static_cast<size_t>(k)]));
    }
    for (int p = 0; p < TriangleRule::kPoints; ++p) {
      const Eigen::Vector3d x = rule.barycentric[p][0] * corners[0] +
                                rule.barycentric[p][1] * corners[1] +
                                rule.barycentric[p][2] * corners[2];
      const double d = distance(x);
      sum += rule.weight[p] * a * d * d;
      if (d > misfit_limit) misfit_area += rule.weight[p] * a;
      worst = std::max(worst, d);
    }
    area += a;
  }
  for (int v : measured) slot_of_vertex[static_cast<size_t>(v)] = -1;
  s.rms_error = area > 0.0 ? std::sqrt(sum / area) : 0.0;
  s.max_error = worst;
  return misfit_area;
}

void describe_plane(const Cluster& cluster, const FitFrame& frame, Surface& s) {
  const PlaneFit plane = fit_plane(cluster.moments);
  const double area = cluster.moments.area();
  s.type = area > 0.0 ? SurfaceType::kPlane : SurfaceType::kDegenerate;
  PlanePart part;
  part.normal = plane.normal;
  const Eigen::Vector3d mean =
      area > 0.0 ? Eigen::Vector3d(cluster.moments.first() / area) : Eigen::Vector3d::Zero();
  s.center = frame.origin + frame.scale * mean;
  part.offset = part.normal.dot(s.center) - frame.scale * (part.normal.dot(mean) - plane.offset);
  s.quadric = plane_quadric(part.normal, part.offset);
  // In-plane principal axes of the patch: major first, column 2 the normal.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  if (area > 0.0) covariance = cluster.moments.second() / area - mean * mean.transpose();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - part.normal * part.normal.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(P * covariance * P);
  Eigen::Vector3d major = eigen.eigenvectors().col(2);
  major = (major - major.dot(part.normal) * part.normal);
  if (!(major.norm() > 1e-9)) major = part.normal.unitOrthogonal();
  major.normalize();
  s.rotation.col(0) = major;
  s.rotation.col(1) = part.normal.cross(major);
  s.rotation.col(2) = part.normal;
  part.boundary_ellipse =
      region_ellipse(s.center, frame.scale * frame.scale * covariance, part.normal);
  s.part = part;
}

void apply_form(const CanonicalForm& form, const Quadric& q, Surface& s) {
  s.type = form.type;
  s.quadric = q;
  s.center = form.center;
  s.rotation = form.rotation;
  QuadricPart part;
  part.coefficients = form.coefficients;
  part.radii = form.radii;
  part.convex = form.convex;
  s.part = part;
}

// The orthogonal-distance refinement of an ellipsoid or elliptic cylinder (refine.hpp), kept
// when it fits the surface's vertices better; the type and the side (convex) stay.
void refine_surface(const TriangleMesh& mesh, const SegmentationOptions& options,
                    std::vector<int>& slot_of_vertex, Surface& s) {
  const bool cylinder = s.type == SurfaceType::kEllipticCylinder;
  if (options.refinement_iterations <= 0 || (!cylinder && s.type != SurfaceType::kEllipsoid))
    return;
  QuadricPart& part = std::get<QuadricPart>(s.part);
  const WeightedPoints samples = vertex_samples(mesh, s.faces, slot_of_vertex);
  CanonicalShape initial;
  initial.cylinder = cylinder;
  initial.center = s.center;
  initial.rotation = s.rotation;
  initial.radii = part.radii;
  if (cylinder) initial.radii[2] = 1.0;  // unused
  if (!initial.radii.allFinite()) return;
  RefinementOptions refinement;
  refinement.max_iterations = options.refinement_iterations;
  const Refinement r = refine_shape(samples, initial, refinement);
  if (!(r.rms_after < r.rms_before)) return;
  s.center = r.shape.center;
  s.rotation = r.shape.rotation;
  part.radii = r.shape.radii;
  part.coefficients = r.shape.radii.cwiseProduct(r.shape.radii).cwiseInverse();
  if (cylinder) {
    part.radii[2] = std::numeric_limits<double>::infinity();
    part.coefficients[2] = 0.0;
  }
  s.quadric = shape_quadric(r.shape, part.convex, samples);
}

// The surface of one cluster: classified, refined, measured. Returns whether it fits where the
// pads go (SegmentationOptions::misfit_*); a failing quadric falls back to its least-squares
// plane when that passes.
bool describe_cluster(const TriangleMesh& mesh, const FitFrame& frame, const Cluster& cluster,
                      const SegmentationOptions& options, std::vector<int>& slot_of_vertex,
                      Surface& s) {
  s.faces = cluster.faces;
  s.area = cluster.moments.area() * frame.scale * frame.scale;
  const double limit = options.misfit_error_factor * options.tolerance;
  const double allowed = options.misfit_area_fraction * s.area;
  const Classification kind =
      classify_surface(mesh, cluster.faces, cluster.moments, frame, cluster.quadric, options);
  if (!kind.plane) {
    apply_form(kind.form, kind.quadric, s);
    refine_surface(mesh, options, slot_of_vertex, s);
    if (measure_errors(mesh, s.faces, s.quadric, limit, slot_of_vertex, s) <= allowed) return true;
  }
  describe_plane(cluster, frame, s);
  return measure_errors(mesh, s.faces, s.quadric, limit, slot_of_vertex, s) <= allowed;
}

// The two clusters the merge that made `cluster` joined, from the tree.
std::array<Cluster, 2> split_cluster(const TriangleMesh& mesh, const FitFrame& frame,
                                     const Cluster& cluster, const MergeTree& tree,
                                     std::vector<int>& side_of_face) {
  const int leaves = tree.leaf_count;
  const Merge& merge = tree.merges[static_cast<size_t>(cluster.node - leaves)];
  std::array<Cluster, 2> parts;
  const std::array<int, 2> nodes{merge.left, merge.right};
  for (int side = 0; side < 2; ++side) {
    Cluster& part = parts[static_cast<size_t>(side)];
    part.node = nodes[static_cast<size_t>(side)];
    part.quadric =
        part.node >= leaves && tree.merges[static_cast<size_t>(part.node - leaves)].quadric;
    // Mark the leaves under the child (its subtree holds only this cluster's faces).
    std::vector<int> stack{part.node};
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      if (n < leaves) {
        side_of_face[static_cast<size_t>(n)] = side;
        continue;
      }
      const Merge& m = tree.merges[static_cast<size_t>(n - leaves)];
      stack.push_back(m.left);
      stack.push_back(m.right);
    }
  }
  for (int f : cluster.faces) {
    Cluster& part = parts[static_cast<size_t>(side_of_face[static_cast<size_t>(f)])];
    part.faces.push_back(f);
    add_face_moments(mesh, frame, f, part.quadric, part.moments);
  }
  return parts;
}

}  // namespace

Segmentation describe_clusters(const TriangleMesh& mesh, const Topology& topology,
                               const FitFrame& frame, MergeTree tree, int merge_count,
                               const SegmentationOptions& options) {
  const int face_count = mesh.face_count();
  const std::vector<int> node_of_face = cut_merge_tree(tree, merge_count);

  // Clusters in order of their first face.
  std::vector<int> cluster_of_node(static_cast<size_t>(face_count + merge_count), -1);
  std::vector<Cluster> pending;
  for (int f = 0; f < face_count; ++f) {
    const int node = node_of_face[static_cast<size_t>(f)];
    int& c = cluster_of_node[static_cast<size_t>(node)];
    if (c < 0) {
      c = static_cast<int>(pending.size());
      pending.push_back(
          {node,
           node >= face_count && tree.merges[static_cast<size_t>(node - face_count)].quadric,
           {},
           {}});
    }
    Cluster& cluster = pending[static_cast<size_t>(c)];
    cluster.faces.push_back(f);
    add_face_moments(mesh, frame, f, cluster.quadric, cluster.moments);
  }

  // Each cluster described; one that does not fit where the pads go is replaced by the two
  // clusters its last merge joined (a face alone always fits: it is its own plane).
  std::vector<Cluster> clusters;
  std::vector<Surface> surfaces;
  std::vector<int> slot_of_vertex(static_cast<size_t>(mesh.vertex_count()), -1);  // scratch
  std::vector<int> side_of_face(static_cast<size_t>(face_count), 0);              // scratch
  std::reverse(pending.begin(), pending.end());  // a stack, first face on top
  while (!pending.empty()) {
    Cluster cluster = std::move(pending.back());
    pending.pop_back();
    Surface s;
    if (describe_cluster(mesh, frame, cluster, options, slot_of_vertex, s) ||
        cluster.node < face_count) {
      clusters.push_back(std::move(cluster));
      surfaces.push_back(std::move(s));
      continue;
    }
    std::array<Cluster, 2> parts = split_cluster(mesh, frame, cluster, tree, side_of_face);
    pending.push_back(std::move(parts[1]));
    pending.push_back(std::move(parts[0]));
  }

  // Surfaces by decreasing area, then first face.
  std::vector<int> order(clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    const Cluster& cx = clusters[static_cast<size_t>(x)];
    const Cluster& cy = clusters[static_cast<size_t>(y)];
    if (cx.moments.area() != cy.moments.area()) return cx.moments.area() > cy.moments.area();
    return cx.faces.front() < cy.faces.front();
  });

  Segmentation result;
  result.tolerance = options.tolerance;
  result.tree = std::move(tree);
  result.face_surface.resize(static_cast<size_t>(face_count));
  result.surfaces.resize(clusters.size());
  for (size_t i = 0; i < order.size(); ++i) {
    Surface& s = result.surfaces[i];
    s = std::move(surfaces[static_cast<size_t>(order[i])]);
    s.id = static_cast<int>(i);
    for (int f : s.faces) result.face_surface[static_cast<size_t>(f)] = s.id;
  }

  // Boundary (edges to other surfaces or to no face) and neighbours.
  std::vector<std::vector<int>> boundary_vertices(result.surfaces.size());
  for (int f = 0; f < face_count; ++f) {
    const int id = result.face_surface[static_cast<size_t>(f)];
    const Eigen::Vector3i& t = mesh.faces[static_cast<size_t>(f)];
    for (int k = 0; k < 3; ++k) {
      const int g = topology.face_neighbors[static_cast<size_t>(f)][static_cast<size_t>(k)];
      const int other = g == kNoNeighbor ? -1 : result.face_surface[static_cast<size_t>(g)];
      if (other == id) continue;
      if (other >= 0) result.surfaces[static_cast<size_t>(id)].neighbors.push_back(other);
      const int u = t[k], v = t[(k + 1) % 3];
      boundary_vertices[static_cast<size_t>(id)].push_back(u);
      boundary_vertices[static_cast<size_t>(id)].push_back(v);
    }
  }
  for (size_t i = 0; i < result.surfaces.size(); ++i) {
    Surface& s = result.surfaces[i];
    std::sort(s.neighbors.begin(), s.neighbors.end());
    s.neighbors.erase(std::unique(s.neighbors.begin(), s.neighbors.end()), s.neighbors.end());
    std::vector<int>& vs = boundary_vertices[i];
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int v : vs) {
      s.boundary_points.push_back(mesh.vertices[static_cast<size_t>(v)]);
      sum += mesh.vertices[static_cast<size_t>(v)];
    }
    const Eigen::Vector3d area_centroid =
        s.area > 0.0 ? Eigen::Vector3d(frame.origin +
                                       frame.scale *
                                           clusters[static_cast<size_t>(order[i])].moments.first() /
                                           clusters[static_cast<size_t>(order[i])].moments.area())
                     : s.center;
    s.boundary_centroid =
        vs.empty() ? area_centroid : Eigen::Vector3d(sum / static_cast<double>(vs.size()));
    // Extent along the axis for the types that have one; a cylinder's centre moves to the
    // middle of its extent.
    if (s.type == SurfaceType::kEllipticCylinder || s.type == SurfaceType::kHyperboloidOneSheet) {
      const Eigen::Vector3d axis = s.axis();
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int f : s.faces)
        for (int k = 0; k < 3; ++k) {
          const double t = axis.dot(
              mesh.vertices[static_cast<size_t>(mesh.faces[static_cast<size_t>(f)][k])] - s.center);
          lo = std::min(lo, t);
          hi = std::max(hi, t);
        }
      if (s.type == SurfaceType::kEllipticCylinder) {
        const double mid = 0.5 * (lo + hi);
        s.center += mid * axis;
        lo -= mid;
        hi -= mid;
      }
      QuadricPart& part = std::get<QuadricPart>(s.part);
      part.axis_min = lo;
      part.axis_max = hi;
    }
  }
  return result;
}

}  // namespace quadgrasp::segmentation
