// The point of triangle abc closest to p (Ericson, "Real-Time Collision Detection", 2005,
// section 5.1.5: Voronoi regions of the vertices, edges and face). Any units; a degenerate
// triangle gives a point of its segment or vertex.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace quadgrasp {

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace quadgrasp
