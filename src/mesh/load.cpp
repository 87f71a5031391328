#include "quadgrasp/mesh/load.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

#include "ply_check.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/mesh/weld.hpp"

namespace quadgrasp {
namespace {

// Reading is split in two: the importer's own pass with validation only, then, after
// check_faces() has looked at the raw faces, triangulation and node transforms. Assimp 5.2's
// triangulation aborts the process (an ai_assert, enabled in Debian's build) on a face
// without indices, which its validation lets through (found by fuzz_load_mesh on a PLY).
constexpr unsigned kReadFlags = aiProcess_ValidateDataStructure;
constexpr unsigned kPostProcessFlags = aiProcess_Triangulate | aiProcess_PreTransformVertices;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string format_size(double metres) {
  std::ostringstream out;
  out.precision(3);
  out << metres << " m";
  return out.str();
}

std::string over_limit(long faces, long limit) {
  return std::to_string(faces) + " faces, more than the limit of " + std::to_string(limit) +
         " (raise it with --max-faces, or simplify the mesh)";
}

// The scene's faces, triangulated (points and lines count too: a bound on the triangles).
void check_face_limit(const aiScene& scene, const std::string& name, long limit) {
  if (limit <= 0) return;
  long faces = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    if (scene.mMeshes[m] != nullptr) faces += scene.mMeshes[m]->mNumFaces;
  if (faces > limit) throw InputError(name, over_limit(faces, limit));
}

// A binary STL: an 80-byte header, the triangle count (uint32), then 50 bytes a triangle.
constexpr std::uintmax_t kStlHeaderBytes = 84, kStlTriangleBytes = 50;
constexpr std::size_t kStlCountOffset = 80;  // bytes

// The triangle count of the binary STL at path: nullopt unless the file is one, i.e. its size
// is exactly 84 + 50 n bytes for the count n at byte 80 (an ASCII STL starts with "solid";
// some binary ones do too, so only the size is believed). Assimp tests the same, modulo 2^32.
std::optional<std::uint32_t> binary_stl_triangles(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[kStlHeaderBytes];
  if (!in.read(header, sizeof header)) return std::nullopt;
  std::uint32_t count = 0;
  std::memcpy(&count, header + kStlCountOffset, sizeof count);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size != kStlHeaderBytes + kStlTriangleBytes * count) return std::nullopt;
  return count;
}

// A binary STL states its triangle count: refuse a huge one before reading it.
void check_binary_stl_header(const std::string& path, std::optional<std::uint32_t> count,
                             long limit) {
  if (limit > 0 && count && static_cast<long>(*count) > limit)
    throw InputError(path, over_limit(static_cast<long>(*count), limit));
}

// Collects every triangle of every mesh in the (pre-transformed) scene.
void collect_triangles(const aiScene& scene, std::vector<Eigen::Vector3d>& positions,
                       std::vector<Eigen::Vector3i>& faces, LoadReport& report) {
  std::size_t vertex_total = 0, face_total = 0;  // reserved: no copies as the arrays grow
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    if (scene.mMeshes[m] == nullptr) continue;
    vertex_total += scene.mMeshes[m]->mNumVertices;
    face_total += scene.mMeshes[m]->mNumFaces;
  }
  positions.reserve(positions.size() + vertex_total);
  faces.reserve(faces.size() + face_total);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (mesh == nullptr) continue;
    const int base = static_cast<int>(positions.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      positions.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) {
        ++report.skipped_primitives;
        continue;
      }
      // In range: check_faces() ran before triangulation.
      faces.emplace_back(base + static_cast<int>(face.mIndices[0]),
                         base + static_cast<int>(face.mIndices[1]),
                         base + static_cast<int>(face.mIndices[2]));
    }
  }
}

// Faces the post-processing steps cannot take: no indices, or indices past the vertices.
void check_faces(const aiScene& scene, const std::string& name) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (mesh == nullptr) continue;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr) {
        throw InputError(name, "face " + std::to_string(f) + " of mesh " + std::to_string(m) +
                                   " has no vertex indices");
      }
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          throw InputError(name, "face " + std::to_string(f) + " of mesh " + std::to_string(m) +
                                     " indexes vertex " + std::to_string(face.mIndices[k]) +
                                     ", which does not exist (index out of range)");
        }
      }
    }
  }
}

[[noreturn]] void throw_read_error(const Assimp::Importer& importer, const std::string& name) {
  std::string why = importer.GetErrorString();
  if (why.empty()) why = "unknown error";
  throw InputError(name, "cannot read mesh (" + why + ")");
}

// The unit (smaller than the metre) that brings a diagonal read as metres closest to a
// typical hand-held object's, on a logarithmic scale.
LengthUnit likely_unit(double diagonal_as_metres) {
  LengthUnit best = LengthUnit::kMillimetre;
  double best_distance = std::numeric_limits<double>::infinity();
  for (LengthUnit u : {LengthUnit::kMillimetre, LengthUnit::kCentimetre, LengthUnit::kInch}) {
    const double d =
        std::abs(std::log(diagonal_as_metres * metres_per(u) / kTypicalObjectDiagonal));
    if (d < best_distance) best_distance = d, best = u;
  }
  return best;
}

void check_soup(const std::vector<Eigen::Vector3d>& positions,
                const std::vector<Eigen::Vector3i>& faces) {
  const int n = static_cast<int>(positions.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = faces[f][k];
      if (v < 0 || v >= n) {
        throw InputError("", "face " + std::to_string(f) + " indexes vertex " + std::to_string(v) +
                                 ", which does not exist (" + std::to_string(n) + " vertices)");
      }
      if (!positions[static_cast<size_t>(v)].allFinite()) {
        throw InputError(
            "", "vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
      }
    }
  }
}

// clean_mesh() after the weld. `topology`, when given, receives the result's topology if
// orienting computed it and flipped no face (then it is the result's own).
TriangleMesh clean_welded(WeldResult welded, std::size_t input_faces, bool orient,
                          LoadReport& report, std::optional<Topology>* topology) {
  report.welded_vertices = welded.welded_vertices;
  report.unused_vertices = welded.unused_vertices;
  CleanFacesResult cleaned = drop_bad_faces(welded.mesh);
  welded = {};  // its mesh is copied: released before orienting
  report.degenerate_faces = cleaned.degenerate_faces;
  report.duplicate_faces = cleaned.duplicate_faces;
  report.zero_area_faces = cleaned.zero_area_faces;
  if (cleaned.mesh.empty()) {
    throw InputError("", "every face is degenerate (" + std::to_string(input_faces) +
                             " faces, none with three distinct vertices)");
  }
  if (report.degenerate_faces > 0) {
    report.warnings.push_back(std::to_string(report.degenerate_faces) +
                              " degenerate faces dropped");
  }
  if (report.duplicate_faces > 0) {
    report.warnings.push_back(std::to_string(report.duplicate_faces) + " duplicate faces dropped");
  }
  if (!orient) return std::move(cleaned.mesh);
  Orientation oriented = orient_outward(std::move(cleaned.mesh));
  report.flipped_faces = oriented.flipped_faces;
  report.inverted_components = oriented.inverted_components;
  if (oriented.inverted_components > 0) {
    report.warnings.push_back("mesh was inside-out (" +
                              std::to_string(oriented.inverted_components) +
                              " closed components): winding reversed");
  } else if (oriented.flipped_faces > 0) {
    report.warnings.push_back(std::to_string(oriented.flipped_faces) +
                              " faces had inconsistent winding: reversed");
  }
  // No face flipped: no face changed (a face flipped twice is as it was).
  if (topology != nullptr && oriented.flipped_faces == 0)
    *topology = std::move(oriented.input_topology);
  return std::move(oriented.mesh);
}

LoadReport start_report(const std::string& name, const std::string& format,
                        const LoadOptions& options) {
  LoadReport report;
  report.file = name;
  report.format = format;
  report.unit_assumed = !options.unit.has_value();
  report.unit = options.unit.value_or(LengthUnit::kMetre);
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    throw InputError(name, "scale must be a positive finite number");
  }
  report.scale_to_metres = metres_per(report.unit) * options.scale;
  return report;
}

LoadedMesh finish_soup(std::vector<Eigen::Vector3d> positions, std::vector<Eigen::Vector3i> faces,
                       LoadReport report, const std::string& name, const LoadOptions& options);

LoadedMesh finish(const aiScene* scene, Assimp::Importer& importer, const std::string& name,
                  const std::string& format, const LoadOptions& options) {
  if (scene == nullptr) throw_read_error(importer, name);
  check_faces(*scene, name);
  try {
    scene = importer.ApplyPostProcessing(kPostProcessFlags);
  } catch (const std::exception& e) {
    throw InputError(name, std::string("cannot read mesh (") + e.what() + ")");
  }
  if (scene == nullptr) throw_read_error(importer, name);
  LoadReport report = start_report(name, format, options);
  check_face_limit(*scene, name, options.max_faces);
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3i> faces;
  collect_triangles(*scene, positions, faces, report);
  importer.FreeScene();  // copied: released before cleaning
  return finish_soup(std::move(positions), std::move(faces), std::move(report), name, options);
}

LoadedMesh finish_soup(std::vector<Eigen::Vector3d> positions, std::vector<Eigen::Vector3i> faces,
                       LoadReport report_in, const std::string& name, const LoadOptions& options) {
  LoadedMesh out;
  LoadReport& report = out.report;
  report = std::move(report_in);
  report.input_vertices = static_cast<int>(positions.size());
  report.input_faces = static_cast<int>(faces.size());
  if (faces.empty()) {
    throw InputError(name, report.skipped_primitives > 0
                               ? "the file holds no triangles (only " +
                                     std::to_string(report.skipped_primitives) + " points or lines)"
                               : "the file holds no triangles (empty mesh)");
  }
  // Check before scaling so a NaN is reported as such, and scale into metres.
  for (Eigen::Vector3d& p : positions) p *= report.scale_to_metres;
  try {
    check_soup(positions, faces);
    WeldResult welded = weld_vertices(positions, faces, kWeldRelativeTolerance);
    const std::size_t input_faces = faces.size();
    positions = {};  // the soup is not needed past the weld
    faces = {};
    out.mesh = clean_welded(std::move(welded), input_faces, options.orient, report, &out.topology);
  } catch (const InputError& e) {
    throw InputError(name, e.problem());
  }
  if (report.skipped_primitives > 0) {
    report.warnings.push_back(std::to_string(report.skipped_primitives) +
                              " point or line primitives ignored");
  }

  const double diagonal = bounding_box(out.mesh).diagonal();
  if (report.unit_assumed && diagonal > kPlausibleObjectDiagonalMax) {
    // Planning a scan in mm as metres runs away (thousands of surfaces): refuse, naming the
    // unit that makes the object the most hand-sized.
    const LengthUnit likely = likely_unit(diagonal);
    throw InputError(name, "object size (bounding-box diagonal " + format_size(diagonal) +
                               " read as metres: no --unit given) is implausible; the file is "
                               "probably in " +
                               to_string(likely) + ": give --unit " + to_string(likely) + " (" +
                               format_size(diagonal * metres_per(likely)) +
                               "), or --unit m to use it as it is");
  }
  if (diagonal < kPlausibleObjectDiagonalMin || diagonal > kPlausibleObjectDiagonalMax) {
    std::string hint = report.unit_assumed ? " (no --unit given, metres assumed"
                                           : " (as --unit " + to_string(report.unit);
    hint += diagonal > kPlausibleObjectDiagonalMax ? "; is the file in mm or cm?)"
                                                   : "; is the file in another unit?)";
    report.warnings.push_back("object size (bounding-box diagonal " + format_size(diagonal) +
                              ") is implausible for a graspable object" + hint);
  }
  return out;
}

}  // namespace

TriangleMesh clean_mesh(const std::vector<Eigen::Vector3d>& positions,
                        const std::vector<Eigen::Vector3i>& faces, bool orient,
                        LoadReport& report) {
  check_soup(positions, faces);
  return clean_welded(weld_vertices(positions, faces, kWeldRelativeTolerance), faces.size(), orient,
                      report, nullptr);
}

LoadedMesh load_mesh(const std::string& path, const LoadOptions& options) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(path, "no such file");
  if (std::filesystem::is_directory(status))
    throw InputError(path, "is a directory, not a mesh file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw InputError(path, "cannot open file for reading (permission denied?)");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(path, "file is empty");

  const std::string ext = lower_extension(path);
  Assimp::Importer importer;
  if (!ext.empty() && !importer.IsExtensionSupported("." + ext)) {
    throw InputError(path,
                     "unknown mesh format '." + ext + "' (supported: see `quadgrasp formats`)");
  }
  // Assimp recognises a PLY by its content whatever the extension, so any file starting
  // "ply" (in any case) gets the PLY checks.
  char magic[3] = {};
  probe.read(magic, sizeof magic);
  if (detail::looks_like_ply({magic, static_cast<std::size_t>(probe.gcount())})) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (const auto problem = detail::ply_problem(bytes)) throw InputError(path, *problem);
  }
  if (ext == "stl") check_binary_stl_header(path, binary_stl_triangles(path), options.max_faces);
  // Assimp gets the path with its ".." and "." resolved (the file the system opens): when an
  // OBJ's material library is missing, Assimp's file-system filter retries it under parts of
  // the path, and with a ".." inside those retries can open a directory and fail ("File read
  // error"). Messages keep the user's path.
  const std::filesystem::path resolved = std::filesystem::canonical(path, ec);
  const std::string read_path = ec ? path : resolved.string();
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(read_path, kReadFlags);
  } catch (const std::exception& e) {
    throw InputError(path, std::string("cannot read mesh (") + e.what() + ")");
  }
  // Without an extension Assimp can only guess the format from the content, which a binary
  // STL, for one, does not say.
  if (scene == nullptr && ext.empty())
    throw InputError(path,
                     "cannot read mesh: the file name has no extension to say its format; name "
                     "it after the format (.stl, .obj, .ply, ...: `quadgrasp formats`). Assimp: " +
                         std::string(importer.GetErrorString()));
  return finish(scene, importer, path, ext, options);
}

LoadedMesh load_mesh_from_memory(const void* data, std::size_t size, const std::string& format_hint,
                                 const LoadOptions& options, const std::string& name) {
  if (data == nullptr || size == 0) throw InputError(name, "file is empty");
  // Checked whatever the hint: Assimp recognises a PLY by its content.
  if (const auto problem = detail::ply_problem({static_cast<const char*>(data), size}))
    throw InputError(name, *problem);
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFileFromMemory(data, size, kReadFlags, format_hint.c_str());
  } catch (const std::exception& e) {
    throw InputError(name, std::string("cannot read mesh (") + e.what() + ")");
  }
  return finish(scene, importer, name, format_hint, options);
}

std::vector<std::string> supported_mesh_extensions() {
  Assimp::Importer importer;
  std::string list;
  importer.GetExtensionList(list);  // "*.3ds;*.obj;..."
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ';')) {
    if (item.rfind("*.", 0) == 0) item.erase(0, 2);
    if (!item.empty()) out.push_back(item);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace quadgrasp
