// Soft-finger grasp wrench space and the Ferrari-Canny quality.
//
// Soft contact (Ciocarlie, Lackner, Allen, World Haptics 2007): a contact pressing with
// normal force N resists tangential force f_t and torque tau about its normal inside the
// elliptic limit surface
//   (|f_t| / (mu N))^2 + (tau / (mu e N))^2 <= 1,
// e the contact's torsion radius (pressure.hpp). With unit normal force, the boundary is the
// image of the unit sphere (x, y, z) -> f_t = mu (x t_u + y t_v), tau = mu e z; it is sampled
// at the fixed directions of LimitSurfaceSampling. Each sample gives the wrench (object frame)
//   w = [ f ; ((p - c) x f + tau n_in) / rho ],  f = n_in + f_t,
// p the contact's centre of pressure, n_in the inward normal (the pad pushes inward), c the
// centre of mass and rho the torque scale (metres; plan uses the largest distance from c to
// the mesh), which makes torques commensurate with forces.
//
// Grasp wrench space: the convex hull of the union of the contacts' wrenches (unit normal
// force each: the L1 space, unit total normal force; Ferrari & Canny, "Planning optimal
// grasps", ICRA 1992). Quality epsilon: the distance from the origin to the nearest facet,
// 0 when the origin is not strictly inside (no force closure).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "quadgrasp/geometry/convex_hull.hpp"

namespace quadgrasp {

/// The directions on the limit surface's unit sphere (x, y along the tangents, z the torsion):
/// the two poles (pure torsion), `azimuths` directions on the equator (pure friction) at
/// angles 2 pi k / azimuths from t_u, and the same azimuths on `rings` latitude circles in
/// each hemisphere at latitudes +-90 j / (rings + 1) degrees, j = 1..rings.
/// Default: the poles and 6 equator directions, 8 per contact (a bipyramid inscribed in the
/// limit surface). Measured against a fine sampling ({24, 3}) on box, sphere-plane and tilted
/// grasps, epsilon comes out 4-10 % low; {8, 0} is hardly better (it mainly adds facets), a
/// ring ({4, 1}: 1-4 % low) is better but the 6-D hull's facets, and its cost, grow about
/// with the square of the count (168 facets for {6, 0}, 448 for {4, 1}, 1100 for {6, 1}).
/// The azimuth count should be even, so the set is symmetric under t_u -> -t_u.
struct LimitSurfaceSampling {
  int azimuths = 6;
  int rings = 0;
  int count() const { return 2 + azimuths * (2 * rings + 1); }
};

/// The sampled directions (unit vectors), in the order documented above: poles (+z, -z),
/// equator, then ring j = 1..rings, north before south.
std::vector<Eigen::Vector3d> limit_surface_directions(const LimitSurfaceSampling& sampling);

/// One soft contact as the wrench space needs it (object frame, SI).
struct SoftContact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    ///< centre of pressure, m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     ///< outward unit normal of the object
  Eigen::Vector3d tangent_u = Eigen::Vector3d::UnitX();  ///< unit, tangent; t_v = n_in x t_u
  double friction = 0.5;                                 ///< mu
  double torsion_radius = 0.0;  ///< e, m; 0: a point contact with friction (no torsion)
  /// m, object frame: points of the contact region where the pressure may concentrate when a
  /// moment tilts the pad (support_wrenches); not part of the paper's wrench space.
  std::vector<Eigen::Vector3d> region_support;
};

/// The contact's wrenches at unit normal force, one column per sampled direction (with
/// e = 0 only the equator: the torsion-free friction cone's edges). 6 x count.
Eigen::Matrix<double, 6, Eigen::Dynamic> contact_wrenches(const SoftContact& contact,
                                                          const Eigen::Vector3d& center_of_mass,
                                                          double torque_scale,
                                                          const LimitSurfaceSampling& sampling);

/// The wrenches of the contact's unit normal force acting alone at each distinct point of its
/// region_support: [n_in ; (s - c) x n_in / rho]. A pad pressed on a region resists a moment
/// about its face's axes by moving its centre of pressure within the region, up to the
/// region's edge (the contact wrench cone of a surface contact: Caron, Pham, Nakamura,
/// "Stability of surface contacts for humanoid robots", ICRA 2015); with the pressure wholly
/// at an edge point no friction torsion is left, and tangential friction is not counted
/// there (conservative). Every convex combination with the soft contact's own wrenches is a
/// pressure distribution on the region. 6 x (distinct points).
Eigen::Matrix<double, 6, Eigen::Dynamic> support_wrenches(const SoftContact& contact,
                                                          const Eigen::Vector3d& center_of_mass,
                                                          double torque_scale);

struct WrenchSpace {
  Eigen::Matrix<double, 6, Eigen::Dynamic> wrenches;  ///< the hull's input, one per column
  HalfspaceHull hull;    ///< empty (full_dimensional false) when the wrenches are flat
  double epsilon = 0.0;  ///< Ferrari-Canny quality, unit total normal force
};

/// The grasp wrench space of the contacts and its quality. torque_scale > 0.
/// Throws std::invalid_argument on bad input, HullError if Qhull fails.
WrenchSpace grasp_wrench_space(const std::vector<SoftContact>& contacts,
                               const Eigen::Vector3d& center_of_mass, double torque_scale,
                               const LimitSurfaceSampling& sampling = {});

}  // namespace quadgrasp
