// Reading object meshes: every format Assimp reads (OBJ, STL binary/ASCII, PLY binary/ASCII,
// OFF, glTF/GLB, 3MF, DAE, FBX, ...), into one welded, cleaned, outward-wound triangle mesh
// in metres.
//
// Input: a file path (or bytes with a format hint) and LoadOptions. Output: a LoadedMesh
// (the mesh and a LoadReport of what was done to it). Throws InputError, naming the file and
// the problem, for a missing/unreadable file, an unknown or corrupt format, an empty mesh,
// more faces than LoadOptions::max_faces, non-finite coordinates or faces that index missing
// vertices. Never prints: warnings are in
// the report for the caller to show.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "quadgrasp/core/units.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/topology.hpp"

namespace quadgrasp {

/// Vertices closer than this fraction of the bounding-box diagonal are welded into one.
inline constexpr double kWeldRelativeTolerance = 1e-7;

/// Default cap on the triangles of an input mesh. Peak memory of `quadgrasp plan` grows by
/// about 0.8 KB a face (docs/benchmarks.md: 31 MB at 16k faces, 100 MB at 100k, 790 MB at 1M),
/// so the cap keeps a run within about 4 GB; raise it for bigger machines.
inline constexpr long kDefaultMaxFaces = 5'000'000;

struct LoadOptions {
  /// The file's length unit; nullopt: metres, but an object larger than
  /// kPlausibleObjectDiagonalMax is refused (InputError naming the likely unit), and one
  /// smaller than kPlausibleObjectDiagonalMin gets a warning. Given: a warning either way.
  std::optional<LengthUnit> unit;
  /// An extra factor applied after the unit (e.g. 0.5 to halve the object).
  double scale = 1.0;
  /// Make winding consistent and closed components outward (see orient_outward()).
  bool orient = true;
  /// A file with more triangles than this is refused (InputError) before it is converted;
  /// a binary STL whose header claims more is refused before it is read. 0: no limit.
  long max_faces = kDefaultMaxFaces;
};

struct LoadReport {
  std::string file;
  std::string format;  ///< Assimp's format id of the file, e.g. "stl", "ply", "obj"
  LengthUnit unit = LengthUnit::kMetre;
  bool unit_assumed = true;      ///< no unit was given: metres assumed
  double scale_to_metres = 1.0;  ///< factor applied to the file's coordinates
  int input_vertices = 0;        ///< vertices in the file (all meshes)
  int input_faces = 0;           ///< triangles after triangulating polygons
  int welded_vertices = 0;       ///< vertices merged into a coincident one
  int unused_vertices = 0;       ///< vertices no face references (dropped)
  int degenerate_faces = 0;      ///< faces with a repeated vertex after welding (dropped)
  int duplicate_faces = 0;      ///< faces with the same three vertices as an earlier face (dropped)
  int zero_area_faces = 0;      ///< kept faces of zero area (collinear corners)
  int skipped_primitives = 0;   ///< points and lines in the file (ignored)
  int flipped_faces = 0;        ///< faces whose winding was reversed to be consistent/outward
  int inverted_components = 0;  ///< closed components that were inside-out
  std::vector<std::string> warnings;
};

struct LoadedMesh {
  TriangleMesh mesh;
  LoadReport report;
  /// The mesh's topology when the loader has it at hand (orienting computed it and flipped no
  /// face): the same as compute_topology(mesh), not computed twice. Else nullopt.
  std::optional<Topology> topology;
};

/// Loads the mesh file at path. See the top of this header.
LoadedMesh load_mesh(const std::string& path, const LoadOptions& options = {});

/// Loads a mesh from bytes; format_hint is a file extension such as "stl" or "obj".
/// `name` is used in messages in place of a file name.
LoadedMesh load_mesh_from_memory(const void* data, std::size_t size, const std::string& format_hint,
                                 const LoadOptions& options = {},
                                 const std::string& name = "<memory>");

/// Turns a triangle soup (raw corner positions in metres, faces indexing them) into the
/// cleaned mesh: welds coincident vertices, drops unused vertices, degenerate and duplicate
/// faces, orients. Updates the counts in report. Throws InputError on non-finite
/// coordinates, out-of-range indices or an empty result. Exposed for generated meshes.
TriangleMesh clean_mesh(const std::vector<Eigen::Vector3d>& positions,
                        const std::vector<Eigen::Vector3i>& faces, bool orient, LoadReport& report);

/// Extensions (lower case, no dot) that the loader accepts, as Assimp reports them.
std::vector<std::string> supported_mesh_extensions();

}  // namespace quadgrasp
