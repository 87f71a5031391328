// Contacts from the mesh under the pad: the gap field between the pad's face and the mesh
// (candidates/pad_gap.hpp) and the Winkler foundation on it (pressure.hpp; Johnson, "Contact
// Mechanics", 1985, sec. 5.9): at sample x_i of the pad rectangle, gap h_i above the first
// touch (h_i = gap_i - min gap),
//   p_i = k max(0, delta - h_i),  k = K / h_rubber,  sum_i p_i dA = N,
// solved exactly for delta (the sum is piecewise linear in delta). The rubber compresses at
// most its thickness h_rubber, behind which the finger is rigid: when delta would exceed it (a
// pad meeting the mesh on a sliver, a rim's corner), delta = h_rubber and the force the rubber
// does not carry acts where the pad first touches (within 1% of h_rubber of it), the rigid
// finger pressing through the crushed rubber. From the pressures: the
// contact area (where p > 0), the centre of pressure (pressure-weighted mean of the touched
// mesh points), the normal (pressure-weighted mean of the touched faces' outward normals)
// and the torsion radius e = sum p_i |x_i - c| dA / N (Ciocarlie et al. 2007; pressure.hpp),
// and the region's support (the touched points farthest along +-u and +-v; pressure.hpp).
// A contact region much smaller than the pad is sampled again on a window around it, so a
// small contact keeps a fine grid.
//
// rate_contact_on_mesh chooses per contact: the paper's closed form (rate_contact) where the
// pad lies wholly on its fitted patch (a convex patch or a plane; every sample in the closed
// form's contact region hits the patch's faces within the fit tolerance of the fitted
// surface, the mesh's gap there and at the first touch agrees with the closed form's within
// 2% of its indentation, so their pressures agree within 2%), the mesh-sampled pressure
// wherever the pad overhangs the patch, meets a rim or an edge, or the fit is off under the
// pad.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "quadgrasp/candidates/pad_gap.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/quality/pressure.hpp"
#include "quadgrasp/quality/rating.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// What the mesh contact model needs of the object, built once per plan. Not owning: the BVH
/// (the object model's, geometry/mesh_bvh.hpp, with its mesh) outlives it.
struct MeshContactContext {
  const MeshBvh* bvh = nullptr;
  std::vector<int> face_surface;  ///< Surface::id of each face, -1 where none
  ContactModel model = ContactModel::kMesh;
  /// m: the fitted surface counts as the mesh under the pad when the touched mesh points lie
  /// this close to it (the segmentation tolerance).
  double fit_tolerance = 0.0015;
  /// m: how far out of the pad's face plane the mesh is looked for (the pad is open wider
  /// than the contact before it closes).
  double behind = 0.01;
};

/// The context for a mesh and its surfaces (face_surface from the surfaces' faces).
MeshContactContext make_mesh_contact_context(const MeshBvh& bvh,
                                             const std::vector<Surface>& surfaces,
                                             ContactModel model, double fit_tolerance,
                                             double behind);

/// The Winkler contact sampled from the mesh under one pad.
struct MeshPressure {
  ContactPressure pressure;  ///< model kMesh; center in the pad's (u, v) about first_touch_uv
  Eigen::Vector2d first_touch_uv = Eigen::Vector2d::Zero();  ///< m, pad coordinates
  double touch_gap = 0.0;  ///< m, the smallest gap (negative: the mesh stands out of the face)
  Eigen::Vector3d first_touch = Eigen::Vector3d::Zero();         ///< m, object frame
  Eigen::Vector3d center_of_pressure = Eigen::Vector3d::Zero();  ///< m, on the mesh
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();             ///< unit, outward
  /// m, object frame: the touched mesh points farthest along each of the pad's
  /// kRegionSupportDirections (pressure.hpp RegionSupport, in the pad's (u, v)).
  std::array<Eigen::Vector3d, kRegionSupportDirections> region_support{};
  std::vector<int> faces;  ///< faces under the pressure region, ascending, each once
};

/// The Winkler pressure of the pad on the mesh; none when no mesh face lies under the pad
/// within [-behind, ahead] of its face (ahead: the rubber thickness, which is also the most
/// it compresses). stiffness k > 0, force > 0.
std::optional<MeshPressure> mesh_pressure(const MeshBvh& bvh, const PadPlane& pad, double stiffness,
                                          double force, double behind, double ahead);

/// The pad's face as pad_gap sees it.
PadPlane pad_plane(const PadFrame& pad);

/// One contact by the context's model (see the top). kFitted: the closed forms, with a plane's
/// uniform pressure acting only where the plane's faces lie under the pad. kMesh: the closed
/// form where the pad lies wholly on its fitted patch, the mesh pressure elsewhere.
RatedContact rate_contact_on_mesh(const GraspContact& contact, const PadFrame& pad,
                                  const Gripper& gripper, const MeshContactContext& context);

}  // namespace quadgrasp
