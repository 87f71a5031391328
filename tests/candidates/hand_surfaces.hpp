// Surfaces built by hand from the analytic meshes (primitives.hpp), so the grasp stages can
// be tested without the segmentation stage: faces are labelled by their normals and
// positions, and each Surface gets the fields segment() would give (boundary points and
// their centroid, the boundary ellipse by PCA, the canonical quadric).
#pragma once

#include <Eigen/Eigenvalues>
#include <functional>
#include <set>
#include <vector>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp::testing {

/// Boundary points (vertices of these faces also used by other faces) and their centroid.
inline void set_boundary(const TriangleMesh& mesh, Surface& s) {
  std::set<int> inside(s.faces.begin(), s.faces.end());
  std::set<int> mine;
  std::set<int> others;
  for (int f = 0; f < mesh.face_count(); ++f) {
    for (int k = 0; k < 3; ++k) (inside.count(f) ? mine : others).insert(mesh.faces[f][k]);
  }
  s.boundary_points.clear();
  s.boundary_centroid.setZero();
  for (int v : mine) {
    if (others.count(v)) s.boundary_points.push_back(mesh.vertices[v]);
  }
  for (const Eigen::Vector3d& p : s.boundary_points) s.boundary_centroid += p;
  if (!s.boundary_points.empty()) s.boundary_centroid /= double(s.boundary_points.size());
}

inline std::vector<int> select_faces(const TriangleMesh& mesh,
                                     const std::function<bool(int)>& keep) {
  std::vector<int> faces;
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (keep(f)) faces.push_back(f);
  }
  return faces;
}

/// A plane Surface over the given faces (outward normal from the faces' area vectors).
inline Surface plane_surface(const TriangleMesh& mesh, std::vector<int> faces, int id) {
  Surface s;
  s.id = id;
  s.type = SurfaceType::kPlane;
  s.faces = std::move(faces);
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int f : s.faces) {
    area_vector += face_area_vector(mesh, f);
    centroid += face_area(mesh, f) * face_centroid(mesh, f);
    s.area += face_area(mesh, f);
  }
  PlanePart plane;
  plane.normal = area_vector.normalized();
  s.center = centroid / s.area;
  plane.offset = plane.normal.dot(s.center);
  s.quadric.b = plane.normal;
  s.quadric.c = -plane.offset;
  set_boundary(mesh, s);
  // Boundary ellipse by PCA of the boundary points in the plane.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : s.boundary_points) {
    const Eigen::Vector3d d = p - s.boundary_centroid;
    cov += d * d.transpose();
  }
  cov /= double(s.boundary_points.size());
  const Eigen::Matrix3d proj =
      Eigen::Matrix3d::Identity() - plane.normal * plane.normal.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(proj * cov * proj);
  const Eigen::Vector3d major = eig.eigenvectors().col(2).normalized();
  BoundaryEllipse& e = plane.boundary_ellipse;
  e.center = s.boundary_centroid;
  e.major_axis = major;
  e.minor_axis = plane.normal.cross(major);
  e.major_radius = std::sqrt(2.0 * eig.eigenvalues()(2));
  e.minor_radius = std::sqrt(2.0 * eig.eigenvalues()(1));
  s.rotation.col(0) = e.major_axis;
  s.rotation.col(1) = e.minor_axis;
  s.rotation.col(2) = plane.normal;
  s.part = plane;
  return s;
}

/// An axis-aligned quadric a x^2 + b y^2 + c z^2 = 1 centred at `center` (object inside).
inline Surface quadric_surface(const TriangleMesh& mesh, std::vector<int> faces, int id,
                               SurfaceType type, const Eigen::Vector3d& coefficients,
                               const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  Surface s;
  s.id = id;
  s.type = type;
  s.faces = std::move(faces);
  for (int f : s.faces) s.area += face_area(mesh, f);
  s.center = center;
  s.rotation.setIdentity();
  QuadricPart part;
  part.coefficients = coefficients;
  for (int i = 0; i < 3; ++i) {
    part.radii[i] = std::abs(coefficients[i]) > 0.0 ? 1.0 / std::sqrt(std::abs(coefficients[i]))
                                                    : std::numeric_limits<double>::infinity();
  }
  s.quadric.A = coefficients.asDiagonal();
  s.quadric.b = -2.0 * (s.quadric.A * center);
  s.quadric.c = center.dot(s.quadric.A * center) - 1.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int f : s.faces) {
    for (const Eigen::Vector3d& p : mesh.corners(f)) {
      lo = std::min(lo, p.z() - center.z());
      hi = std::max(hi, p.z() - center.z());
    }
  }
  part.axis_min = lo;
  part.axis_max = hi;
  part.convex = true;
  s.part = part;
  set_boundary(mesh, s);
  return s;
}

/// The six faces of make_box as planes, ids 0..5 in the order -x, +x, -y, +y, -z, +z.
inline std::vector<Surface> box_surfaces(const TriangleMesh& box) {
  std::vector<Surface> out;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      out.push_back(plane_surface(
          box, select_faces(box, [&](int f) { return sign * face_normal(box, f)[axis] > 0.99; }),
          static_cast<int>(out.size())));
    }
  }
  return out;
}

/// make_half_ellipsoid split into its base plane (id 0) and its dome (id 1).
inline std::vector<Surface> half_ellipsoid_surfaces(const TriangleMesh& mesh,
                                                    const Eigen::Vector3d& radii) {
  auto base = [&](int f) {
    return face_normal(mesh, f).z() < -0.999 && std::abs(face_centroid(mesh, f).z()) < 1e-12;
  };
  const Eigen::Vector3d coeff = radii.cwiseProduct(radii).cwiseInverse();
  return {plane_surface(mesh, select_faces(mesh, base), 0),
          quadric_surface(mesh, select_faces(mesh, [&](int f) { return !base(f); }), 1,
                          SurfaceType::kEllipsoid, coeff)};
}

/// make_half_cylinder split into its flat side (id 0), caps (ids 1: -z, 2: +z) and its
/// curved side (id 3, a cylinder along z).
inline std::vector<Surface> half_cylinder_surfaces(const TriangleMesh& mesh, double radius) {
  auto flat = [&](int f) { return face_normal(mesh, f).x() < -0.999; };
  auto cap = [&](int f, int sign) { return sign * face_normal(mesh, f).z() > 0.999; };
  const double k = 1.0 / (radius * radius);
  return {
      plane_surface(mesh, select_faces(mesh, flat), 0),
      plane_surface(mesh, select_faces(mesh, [&](int f) { return cap(f, -1); }), 1),
      plane_surface(mesh, select_faces(mesh, [&](int f) { return cap(f, 1); }), 2),
      quadric_surface(
          mesh, select_faces(mesh, [&](int f) { return !flat(f) && !cap(f, -1) && !cap(f, 1); }), 3,
          SurfaceType::kEllipticCylinder, Eigen::Vector3d(k, k, 0.0))};
}

}  // namespace quadgrasp::testing
