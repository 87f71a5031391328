// Convex hull in any dimension as half-spaces, by Qhull's reentrant library qhull_r
// (C. B. Barber, D. P. Dobkin, H. Huhdanpaa, "The Quickhull algorithm for convex hulls",
// ACM TOMS 22(4), 1996). The Qhull state (qhT) lives only inside the call, owned by a small
// RAII guard that frees it on every path; nothing is global, nothing is printed or written:
// Qhull's messages go to an in-memory stream and into the exception's text. (The C interface
// of qhull_r, not libqhullcpp: the Debian 2020.2 libqhullcpp headers do not compile as C++20.)
//
// The one Qhull wrapper of quadgrasp: wrench spaces (quality/) and the object's hull
// (model/, simulation/) both use it.
//
// Input: points as the columns of a dim x n matrix (dim >= 2). Output: the hull's facets as
// outward unit normals and offsets, n . x <= offset for every point of the hull, and on
// request its volume.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace quadgrasp {

struct HalfspaceHull {
  int dimension = 0;
  /// False when the points lie in a lower-dimensional affine subspace (then no facets).
  bool full_dimensional = false;
  Eigen::MatrixXd normals;  ///< dimension x facets, outward unit normals
  Eigen::VectorXd offsets;  ///< facets: n . x <= offset inside; the origin's distance when inside
  bool joggled = false;     ///< Qhull needed joggled input ("QJ") to resolve precision trouble
  double volume = 0.0;      ///< the hull's volume (units^dim), when asked for; else 0

  int facet_count() const { return static_cast<int>(offsets.size()); }
};

/// Thrown when Qhull fails (with its message).
class HullError : public std::runtime_error {
 public:
  explicit HullError(const std::string& message) : std::runtime_error(message) {}
};

/// Singular values of the centred points below this fraction of the largest count as zero:
/// the points are then flat (not full-dimensional).
inline constexpr double kHullFlatRelative = 1e-9;

/// The convex hull of the columns of `points`: Qhull without merging ("Q0"); if Qhull reports
/// a precision problem, merged facets (below 5-D triangulated, "Qt"; from 5-D whole, "Qx", so
/// a facet may then stand for several simplicial ones); then joggled input ("QJ"). Throws
/// HullError if all fail, std::invalid_argument for fewer than two dimensions or non-finite
/// points. Points that are flat (affine rank below the dimension, see kHullFlatRelative) or
/// too few give an empty hull with full_dimensional = false. with_volume: also compute the
/// volume (Qhull's qh_getarea; cheap in 3-D, costly in 6-D).
HalfspaceHull convex_hull(const Eigen::MatrixXd& points, bool with_volume = false);

/// The same hull by Qhull's merged facets only (convex_hull's second attempt): below 5-D
/// triangulated ("Qt"), from 5-D each merged facet once ("Qx"). Throws HullError where Qhull
/// fails; the other cases as convex_hull.
HalfspaceHull convex_hull_merged(const Eigen::MatrixXd& points, bool with_volume = false);

/// Distance from `point` to the hull's boundary when strictly inside, else 0: the smallest
/// offset - n . point over the facets (Ferrari & Canny's epsilon for the origin).
double inner_distance(const HalfspaceHull& hull, const Eigen::VectorXd& point);

}  // namespace quadgrasp
