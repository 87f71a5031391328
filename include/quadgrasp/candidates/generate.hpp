// Grasp posture candidates on surface pairs and single surfaces (method.md section 4).
//
// Input: the segmented mesh and its surfaces (surface.hpp; faces index the mesh). Output:
// every posture of every qualifying pair or single surface, with TCP pose, width, contacts
// and the pair tests' rejection (off_surface, no_overlap, missed_surface,
// degenerate_approach). Gripper tests are the screening stage's (screening/screen.hpp).
//
// Pairs (the paper's generators, exactly):
//  - ellipsoid-plane: p_e, the ellipsoid point whose object normal is -n_p (closed form);
//    passes if the perpendicular through p_e meets the ellipsoid's cluster within
//    on_surface_distance of p_e. Closing axis g_p - p_e (2 senses) x the plane's boundary
//    ellipse major/minor axes (4 approach directions): 8 postures.
//  - cylinder-plane: listed only if n_p is within parallel_tolerance of perpendicular to the
//    axis; p_e on the line of normal -n_p, at the point nearest g_p (clamped to the patch's
//    extent along the axis). Then as ellipsoid-plane: 8 postures.
//  - plane-plane: listed if the outward normals are opposite within parallel_tolerance;
//    passes if the perpendiculars from m_p = (g_p1 + g_p2)/2 land on both clusters. Closing
//    axis g_p1 - g_p2 (2 senses) x both planes' ellipse axes (8 directions): 16 postures.
//  Approach directions are orthogonalised against the closing axis; contacts are where the
//  closing line meets each patch's faces (the hit nearest the patch's reference point g_p or
//  p_e); the TCP is the midpoint of the contacts.
// Single surfaces (the authors' earlier baseline), convex patches only:
//  - ellipsoid: closing along each principal axis through the centre, approach along the
//    other two axes (both senses): 3 x 4 = 12 postures.
//  - elliptic cylinder: cross-sections at cylinder_positions evenly spaced positions along
//    the patch's extent (at (k + 0.5)/n of it), closing along either cross-section axis,
//    approach along the other cross-section axis or the cylinder axis (both senses):
//    n x 2 x 4 = 24 postures for n = 3.
//  - hyperboloid of one sheet: across the neck (the centre's cross-section), closing along
//    either cross-section axis, approach as for the cylinder: 2 x 4 = 8 postures.
//  Contacts are the outermost hits of the closing line on the patch, one each side.
#pragma once

#include <cstddef>
#include <vector>

#include "quadgrasp/candidates/antipodal.hpp"
#include "quadgrasp/candidates/candidate.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

inline constexpr int kEllipsoidPlanePostures = 8;
inline constexpr int kCylinderPlanePostures = 8;
inline constexpr int kPlanePlanePostures = 16;
inline constexpr int kEllipsoidPostures = 12;
inline constexpr int kCylinderPosturesPerPosition = 8;
inline constexpr int kHyperboloidPostures = 8;

/// Defaults of the work bounds: the YCB scans need at most 60 surfaces and 1,000 postures.
inline constexpr std::size_t kDefaultMaxSurfaces = 1000;
inline constexpr std::size_t kDefaultMaxPostures = 20000;

struct CandidateOptions {
  /// rad: planes are "parallel" (opposite normals) and a cylinder axis "perpendicular" to a
  /// plane normal within this angle.
  double parallel_tolerance = 10.0 * 3.14159265358979323846 / 180.0;
  /// m: the perpendicular through p_e must meet the quadric's cluster this close to p_e.
  double on_surface_distance = 0.003;
  /// Cross-sections per elliptic cylinder for the single-surface baseline.
  int cylinder_positions = 3;
  bool pairs = true;            ///< generate the paper's pair postures
  bool single_surfaces = true;  ///< generate the single-surface baseline
  bool walls = true;            ///< generate thin-wall (rim) postures (wall.hpp)
  /// Points around each rim of a wall pair.
  int wall_azimuths = 8;
  /// m, the pad's extent along the TCP's y (width) and z (height): where a rim grasp's pad goes.
  double pad_width = 0.02;
  double pad_height = 0.02;
  /// Coulomb friction of the pads on the object (the gripper's): a rim grasp's closing axis is
  /// tilted in the wall's section in steps of a quarter of the friction cone's half-angle
  /// atan(friction) (wall.hpp).
  double friction = 0.5;
  /// Antipodal pairs sampled on the mesh (antipodal.hpp) when no surface posture survives
  /// screening (screening/screen.hpp, plan_candidates); friction and widths from the gripper.
  bool antipodal = true;
  AntipodalOptions antipodal_sampling;
  /// Bounds on the work (0: none): more surfaces than max_surfaces, or more postures than
  /// max_postures, throw WorkLimitError before memory runs out (postures grow with the square
  /// of the surfaces; a posture costs about 3 KB of JSON).
  std::size_t max_surfaces = kDefaultMaxSurfaces;
  std::size_t max_postures = kDefaultMaxPostures;
};

/// The 8 postures of one ellipsoid-plane or cylinder-plane pair (empty when a cylinder's
/// axis is not perpendicular to the plane normal, or the types do not fit).
std::vector<Candidate> quadric_plane_candidates(const TriangleMesh& mesh, const Surface& plane,
                                                const Surface& quadric,
                                                const CandidateOptions& options = {});

/// The 16 postures of one plane-plane pair (empty when the normals are not opposite).
std::vector<Candidate> plane_plane_candidates(const TriangleMesh& mesh, const Surface& first,
                                              const Surface& second,
                                              const CandidateOptions& options = {});

/// The single-surface postures of one ellipsoid, cylinder or hyperboloid of one sheet
/// (empty for other types and concave patches).
std::vector<Candidate> single_surface_candidates(const TriangleMesh& mesh, const Surface& surface,
                                                 const CandidateOptions& options = {});

/// All of the above over every pair (in surface order: plane-plane, then quadric-plane,
/// each by ascending ids), every single surface, then every wall pair (wall.hpp; outer by
/// ascending id, then inner). The wall pairs' lines are cast over bvh, the mesh's (the
/// object model's).
std::vector<Candidate> generate_candidates(const MeshBvh& bvh, const std::vector<Surface>& surfaces,
                                           const CandidateOptions& options = {});
/// The same over the mesh's own BVH, built for the call (callers holding an object model pass
/// its BVH instead).
std::vector<Candidate> generate_candidates(const TriangleMesh& mesh,
                                           const std::vector<Surface>& surfaces,
                                           const CandidateOptions& options = {});

}  // namespace quadgrasp
