// Where a line meets a triangle: Moller & Trumbore, "Fast, minimum storage ray-triangle
// intersection", JGT 2(1), 1997, without the t >= 0 restriction (callers restrict t).
//
// Input: the line origin + t * direction (direction not zero; t is in its units) and the
// corners a, b, c. Output: t of the crossing, or none when the line misses the triangle or is
// parallel to it. Points within kBarycentricSlack (barycentric) of an edge count as inside, so
// a line through a shared edge or vertex hits both faces (line_hits.hpp merges those).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace quadgrasp {

/// Barycentric slack of the edge test (dimensionless).
inline constexpr double kBarycentricSlack = 1e-9;
/// |det| below this times |b - a|^2 (m^2 per unit direction): the line is parallel to the face.
inline constexpr double kParallelDeterminant = 1e-12;

std::optional<double> line_triangle_intersection(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& direction,
                                                 const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                 const Eigen::Vector3d& c);

}  // namespace quadgrasp
