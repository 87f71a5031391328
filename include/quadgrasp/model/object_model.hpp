// The object, built once: everything about the object mesh that planning, screening, rating
// and validation read, computed by one function and then only read (the model/data split of
// Pinocchio: the stages are free functions over a const ObjectModel& and their options; any
// per-query scratch state is theirs).
//
// Input: the cleaned mesh (metres, object frame, outward-wound; mesh/load.hpp), optionally
// its topology and mass properties when the caller already has them, and ObjectModelOptions.
// Output: an ObjectModel value; copies share the built parts (cheap, immutable).
//
// Contents: the mesh (one copy, shared by the BVHs), its topology, its mass properties (at
// the density) and the mass used (the override or volume x density), the torque scale rho
// (the largest distance from the centre of mass to a vertex: the wrench space's torque unit),
// the ray-cast BVH (geometry/mesh_bvh.hpp), the collision model for boxes
// (geometry/collision_model.hpp), the convex hull of the vertices with its volume
// (geometry/convex_hull.hpp; empty, full_dimensional = false, for a flat mesh; absent when
// ObjectModelOptions::with_hull is false), and a slot for a convex decomposition (empty until
// one is built).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "quadgrasp/geometry/collision_model.hpp"
#include "quadgrasp/geometry/convex_hull.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/topology.hpp"

namespace quadgrasp {

struct ObjectModelOptions {
  double density = kDefaultDensity;  ///< kg/m^3, for the mass properties
  std::optional<double> mass;        ///< kg; unset: the mesh's volume x density
  /// Build the vertex hull (only validation reads it; a quarter of a 100k-face convex
  /// object's plan went into it). Without it, validation builds its own.
  bool with_hull = true;
};

struct ObjectModel {
  std::shared_ptr<const TriangleMesh> mesh_data;  ///< the mesh, shared with the BVHs
  Topology topology;
  MassProperties mass_properties;     ///< at the density (volume, centre of mass, inertia)
  double mass = 0.0;                  ///< kg, the mass every stage uses (override or computed)
  double torque_scale = 0.0;          ///< rho, m (see the top)
  MeshBvh surface;                    ///< ray casts, closest points, point-in-mesh
  CollisionModel collision;           ///< boxes against the solid (over the BVH, FCL narrow phase)
  std::optional<HalfspaceHull> hull;  ///< of the vertices, with its volume (m^3); see with_hull
  /// Convex parts (object frame), empty until a decomposition is built (not yet).
  std::vector<TriangleMesh> convex_parts;

  const TriangleMesh& mesh() const { return *mesh_data; }
  const Eigen::Vector3d& center_of_mass() const { return mass_properties.center_of_mass; }
};

/// The torque scale: the largest distance from the centre of mass to a vertex used by a face,
/// m (0 for an empty mesh).
double torque_scale(const TriangleMesh& mesh, const Eigen::Vector3d& center_of_mass);

/// The mass properties at the model's mass: those at the density scaled by mass / (volume x
/// density) (same centre of mass; inertia and density scale with the mass).
MassProperties scaled_mass_properties(const ObjectModel& object);

/// The object's extent along each principal axis of its inertia (of the bounding box's axes
/// when it has no volume), m, ascending: the smallest is an upper bound of the narrowest
/// width a gripper could close across (equal to it for boxes, cylinders, ellipsoids).
Eigen::Vector3d principal_extents(const ObjectModel& object);

/// Builds the model, computing the topology and mass properties. The mass may be 0 (an open
/// mesh without options.mass): the stages that need it refuse such a model.
ObjectModel build_object_model(TriangleMesh mesh, const ObjectModelOptions& options = {});

/// The same with the topology and mass properties the caller has already computed for this
/// mesh (options.density is then not used).
ObjectModel build_object_model(TriangleMesh mesh, Topology topology, MassProperties mass_properties,
                               const ObjectModelOptions& options = {});

}  // namespace quadgrasp
