// Where a ray enters a convex polytope given by its half-spaces.
//
// Input: planes (n, d) with n unit outward, the polytope being n . x + d <= 0 for every plane;
// the ray o + t u, t >= 0. Output: the entry parameter t (0 when o is inside), or nullopt when
// the ray misses. Clipping the ray by each half-space in turn: Cyrus and Beck, "Generalized
// two- and three-dimensional clipping", Computers & Graphics 3 (1978).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace quadgrasp {

std::optional<double> ray_convex_entry(const std::vector<Eigen::Vector4d>& planes,
                                       const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& direction);

}  // namespace quadgrasp
