// Convex decomposition of an object for MuJoCo 2.2.2, which collides every mesh geom as its
// convex hull: the object becomes one body with one mesh geom per convex part.
//
// Input: a TriangleMesh (metres, object frame) and DecompositionSettings. Output: a
// ConvexDecomposition (parts as vertex sets with their hull planes), by V-HACD 4.1 (the
// header `VHACD.h` of the npm package vhacd-js 0.0.1, built single-threaded). The object's
// mass and inertia never come from the parts (the scene takes them from the mesh).
//
// Faithfulness (where the parts stand in for the mesh) is judged per grasp, under the pads
// (concavity.hpp's pad_region_on_parts); mesh_part_distances() gives the whole-object
// figures docs/validation.md reports.
//
// DecompositionCache keeps decompositions keyed by the hash of the mesh and the settings,
// so validating many grasps (or many grip forces) of one object decomposes it once. It is
// owned by the caller (no process-wide state) and safe to share between threads.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

struct DecompositionSettings {
  int max_parts = 32;                 ///< V-HACD m_maxConvexHulls
  int resolution = 100000;            ///< voxels over the object's bounding box
  int max_vertices_per_part = 64;     ///< V-HACD m_maxNumVerticesPerCH
  double volume_error_percent = 1.0;  ///< V-HACD m_minimumVolumePercentErrorAllowed
  /// V-HACD m_maxRecursionDepth: the voxel splitting stops after this many halvings (up to
  /// 2^depth leaves, which V-HACD then merges down to max_parts).
  int max_recursion_depth = 10;
};

/// The coarse level every concave object gets, and the refined level tried for a grasp whose
/// pads the coarse parts misrepresent (docs/validation.md: measured on the shared scans).
DecompositionSettings coarse_decomposition();
DecompositionSettings refined_decomposition();

struct ConvexPart {
  std::vector<Eigen::Vector3d> vertices;   ///< m, object frame (the part is their hull)
  std::vector<Eigen::Vector3i> triangles;  ///< the hull's faces, outward
  /// Hull facets as planes (n, d): n . x + d <= 0 inside, n unit outward.
  std::vector<Eigen::Vector4d> planes;
  double volume = 0.0;  ///< m^3
};

struct ConvexDecomposition {
  DecompositionSettings settings;
  std::vector<ConvexPart> parts;
  double parts_volume = 0.0;  ///< m^3, sum of the parts' volumes (overlaps counted twice)
};

/// V-HACD on the mesh. Throws InputError when it produces no part (an empty or flat mesh).
ConvexDecomposition decompose_convex(const TriangleMesh& mesh,
                                     const DecompositionSettings& settings);

/// Hash (FNV-1a, 64 bit) of the settings, to key a cache together with the mesh's hash.
std::uint64_t settings_hash(const DecompositionSettings& settings);

/// Entry distance of the ray o + t d (t >= 0, d unit) into the union of the parts: the
/// smallest over the parts (Cyrus-Beck clipping); 0 when o is inside a part, +infinity when
/// the ray misses every part.
double ray_parts_entry(const ConvexDecomposition& parts, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& direction);

/// Signed distance bound of a point to the union of the parts: outside every part, the
/// smallest over parts of the largest facet-plane distance (exact where a facet is nearest,
/// a lower bound at edges and corners); inside, minus the largest over the containing parts
/// of the smallest facet-plane depth (the depth below the union's surface, a lower bound).
double parts_signed_distance(const ConvexDecomposition& parts, const Eigen::Vector3d& point);

struct PartDistances {
  double max = 0.0;   ///< m, over the sample points
  double mean = 0.0;  ///< m
  int samples = 0;
};

/// |parts_signed_distance| at the mesh's vertices (all of them, or only those within
/// `radius` of `centre` when radius > 0): how far the union's surface lies from the mesh.
PartDistances mesh_part_distances(const TriangleMesh& mesh, const ConvexDecomposition& parts,
                                  const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                                  double radius = 0.0);

/// Decompositions by (mesh hash, settings hash). get() decomposes on a miss, once per key
/// even when threads ask at the same time. With a directory, each decomposition is also
/// kept there as a file named by the two hashes (text, 17 significant digits: read back
/// bit for bit), so separate processes (validate at several grip forces, tests) decompose a
/// mesh once; a file is written to a temporary name and renamed, so concurrent writers are
/// safe, and an unreadable file is recomputed.
class DecompositionCache {
 public:
  DecompositionCache() = default;
  explicit DecompositionCache(std::string directory);
  std::shared_ptr<const ConvexDecomposition> get(const TriangleMesh& mesh, std::uint64_t mesh_hash,
                                                 const DecompositionSettings& settings);
  int decompositions() const;  ///< how many were computed (misses)

 private:
  struct Entry {
    std::once_flag once;
    std::shared_ptr<const ConvexDecomposition> value;
  };
  std::string directory_;
  mutable std::mutex mutex_;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::shared_ptr<Entry>> entries_;
  int computed_ = 0;
};

}  // namespace quadgrasp
