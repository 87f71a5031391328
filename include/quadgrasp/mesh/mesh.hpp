// The indexed triangle mesh every stage works on.
//
// Coordinates are in metres, in the object frame (the frame of the input file, scaled to
// metres). Faces list vertex indices counter-clockwise seen from outside the object.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace quadgrasp {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< metres, object frame
  std::vector<Eigen::Vector3i> faces;     ///< indices into vertices, counter-clockwise

  int vertex_count() const { return static_cast<int>(vertices.size()); }
  int face_count() const { return static_cast<int>(faces.size()); }
  bool empty() const { return faces.empty(); }

  /// The three corners of face f.
  std::array<Eigen::Vector3d, 3> corners(int f) const {
    const Eigen::Vector3i& t = faces[static_cast<size_t>(f)];
    return {vertices[static_cast<size_t>(t[0])], vertices[static_cast<size_t>(t[1])],
            vertices[static_cast<size_t>(t[2])]};
  }
};

/// Twice the area vector of face f: (b - a) x (c - a), along the outward normal.
Eigen::Vector3d face_area_vector(const TriangleMesh& mesh, int f);

/// Area of face f, m^2.
double face_area(const TriangleMesh& mesh, int f);

/// Unit outward normal of face f (zero for a degenerate face).
Eigen::Vector3d face_normal(const TriangleMesh& mesh, int f);

/// Centroid of face f.
Eigen::Vector3d face_centroid(const TriangleMesh& mesh, int f);

/// The outward direction a flat pad pressed on the faces about `center` meets: the sum of the
/// area vectors of those of `faces` whose normals lie within max_angle (rad) of the unit
/// `normal` and whose centroids lie within `radius` (m) of `center`, normalised; `normal` where
/// none do. A patch's least-squares plane also leans toward the faces it absorbed off its
/// plane (a rim's top, a rounded edge) and averages a bulging face's tilt; this is the plane's
/// own faces', where the pad is.
Eigen::Vector3d facing_normal(const TriangleMesh& mesh, const std::vector<int>& faces,
                              const Eigen::Vector3d& normal, double max_angle,
                              const Eigen::Vector3d& center, double radius);

/// Axis-aligned bounding box of the vertices referenced by faces.
struct BoundingBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d size() const { return max - min; }
  double diagonal() const { return (max - min).norm(); }
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
};
BoundingBox bounding_box(const TriangleMesh& mesh);

/// Total surface area, m^2.
double surface_area(const TriangleMesh& mesh);

/// Returns a copy of the mesh with every vertex transformed by x -> scale * x.
TriangleMesh scaled(const TriangleMesh& mesh, double scale);

}  // namespace quadgrasp
