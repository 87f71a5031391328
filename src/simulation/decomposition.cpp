#include "quadgrasp/simulation/decomposition.hpp"
#include "quadgrasp/geometry/ray_convex.hpp"

#include <VHACD.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <string>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/core/hash.hpp"

namespace quadgrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kCoarseRecursionDepth = 6;    // V-HACD halvings: up to 64 leaves
constexpr int kCoarseResolution = 50000;    // voxels over the bounding box
constexpr double kDegenerateFacet = 1e-20;  // m^2 (twice the area): no plane from it

struct VhacdDeleter {
  void operator()(VHACD::IVHACD* v) const { v->Release(); }
};

ConvexPart part_from_hull(const VHACD::IVHACD::ConvexHull& hull) {
  ConvexPart part;
  for (const VHACD::Vertex& v : hull.m_points) part.vertices.emplace_back(v.mX, v.mY, v.mZ);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : part.vertices) centre += v;
  centre /= std::max<size_t>(1, part.vertices.size());
  for (const VHACD::Triangle& t : hull.m_triangles) {
    Eigen::Vector3i tri(static_cast<int>(t.mI0), static_cast<int>(t.mI1), static_cast<int>(t.mI2));
    const Eigen::Vector3d& a = part.vertices[static_cast<size_t>(tri[0])];
    Eigen::Vector3d n = (part.vertices[static_cast<size_t>(tri[1])] - a)
                            .cross(part.vertices[static_cast<size_t>(tri[2])] - a);
    if (n.squaredNorm() < kDegenerateFacet * kDegenerateFacet) continue;
    n.normalize();
    if (n.dot(centre - a) > 0.0) {  // inward: flip to outward
      n = -n;
      std::swap(tri[1], tri[2]);
    }
    part.triangles.push_back(tri);
    part.planes.emplace_back(n.x(), n.y(), n.z(), -n.dot(a));
  }
  part.volume = hull.m_volume;
  return part;
}

}  // namespace

DecompositionSettings coarse_decomposition() {
  DecompositionSettings s;
  // The base only keeps the object out of the fingers and palm away from the pads (the pads
  // get the mesh's own pieces, local_parts.hpp), so its time matters more than its detail:
  // 2^6 = 64 leaves, twice the parts kept (V-HACD's merge of up to 2^10 leaves down to 32
  // parts was most of its time), and 50k voxels (docs/validation.md: 3.4 s -> 1.2 s CPU on
  // the soup can, 6.9 s -> 2.1 s on the tennis ball, the mean distance to the mesh within
  // 0.1 mm).
  s.max_recursion_depth = kCoarseRecursionDepth;
  s.resolution = kCoarseResolution;
  return s;
}

DecompositionSettings refined_decomposition() {
  DecompositionSettings s;
  s.max_parts = 64;
  s.resolution = 400000;
  return s;
}

ConvexDecomposition decompose_convex(const TriangleMesh& mesh,
                                     const DecompositionSettings& settings) {
  if (mesh.empty()) throw InputError("", "cannot decompose an empty mesh");
  std::vector<double> points;
  points.reserve(3 * mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) points.insert(points.end(), {v.x(), v.y(), v.z()});
  std::vector<uint32_t> triangles;
  triangles.reserve(3 * mesh.faces.size());
  for (const Eigen::Vector3i& f : mesh.faces)
    for (int k = 0; k < 3; ++k) triangles.push_back(static_cast<uint32_t>(f[k]));

  VHACD::IVHACD::Parameters p;
  p.m_maxConvexHulls = static_cast<uint32_t>(std::max(1, settings.max_parts));
  p.m_resolution = static_cast<uint32_t>(std::max(1000, settings.resolution));
  p.m_maxNumVerticesPerCH = static_cast<uint32_t>(std::max(8, settings.max_vertices_per_part));
  p.m_minimumVolumePercentErrorAllowed = settings.volume_error_percent;
  p.m_maxRecursionDepth = static_cast<uint32_t>(std::max(1, settings.max_recursion_depth));
  p.m_asyncACD = false;
  std::unique_ptr<VHACD::IVHACD, VhacdDeleter> vhacd(VHACD::CreateVHACD());
  if (!vhacd->Compute(points.data(), static_cast<uint32_t>(mesh.vertices.size()), triangles.data(),
                      static_cast<uint32_t>(mesh.faces.size()), p))
    throw InputError("", "the convex decomposition (V-HACD) failed on this mesh");
  ConvexDecomposition out;
  out.settings = settings;
  for (uint32_t i = 0; i < vhacd->GetNConvexHulls(); ++i) {
    VHACD::IVHACD::ConvexHull hull;
    if (!vhacd->GetConvexHull(i, hull)) continue;
    ConvexPart part = part_from_hull(hull);
    if (part.vertices.size() < 4 || part.planes.size() < 4 || !(part.volume > 0.0)) continue;
    out.parts_volume += part.volume;
    out.parts.push_back(std::move(part));
  }
  if (out.parts.empty()) throw InputError("", "the convex decomposition produced no part");
  return out;
}

std::uint64_t settings_hash(const DecompositionSettings& s) {
  const std::int64_t values[] = {s.max_parts, s.resolution, s.max_vertices_per_part,
                                 std::llround(s.volume_error_percent * 1e6), s.max_recursion_depth};
  return fnv1a(values, sizeof(values));
}

double ray_parts_entry(const ConvexDecomposition& parts, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& direction) {
  double best = kInf;
  for (const ConvexPart& part : parts.parts)
    best = std::min(best, ray_convex_entry(part.planes, origin, direction).value_or(kInf));
  return best;
}

double parts_signed_distance(const ConvexDecomposition& parts, const Eigen::Vector3d& point) {
  double outside = kInf, inside = 0.0;
  bool in_any = false;
  for (const ConvexPart& part : parts.parts) {
    double worst = -kInf;
    for (const Eigen::Vector4d& p : part.planes)
      worst = std::max(worst, p.head<3>().dot(point) + p[3]);
    if (worst <= 0.0) {
      in_any = true;
      inside = std::max(inside, -worst);
    } else {
      outside = std::min(outside, worst);
    }
  }
  return in_any ? -inside : outside;
}

PartDistances mesh_part_distances(const TriangleMesh& mesh, const ConvexDecomposition& parts,
                                  const Eigen::Vector3d& centre, double radius) {
  PartDistances d;
  double sum = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (radius > 0.0 && (v - centre).norm() > radius) continue;
    const double e = std::abs(parts_signed_distance(parts, v));
    d.max = std::max(d.max, e);
    sum += e;
    ++d.samples;
  }
  d.mean = d.samples > 0 ? sum / d.samples : 0.0;
  return d;
}

namespace {

constexpr const char* kCacheFormat = "quadgrasp-decomposition 1";

std::string cache_file(const std::string& directory, std::uint64_t mesh, std::uint64_t settings) {
  return directory + "/" + hex_hash(mesh) + "-" + hex_hash(settings) + ".txt";
}

void write_decomposition(const std::string& path, const ConvexDecomposition& d) {
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary);
    out << std::setprecision(17) << kCacheFormat << "\n" << d.parts.size() << "\n";
    for (const ConvexPart& p : d.parts) {
      out << p.vertices.size() << " " << p.triangles.size() << " " << p.volume << "\n";
      for (const Eigen::Vector3d& v : p.vertices)
        out << v.x() << " " << v.y() << " " << v.z() << "\n";
      for (const Eigen::Vector3i& t : p.triangles)
        out << t[0] << " " << t[1] << " " << t[2] << "\n";
    }
    if (!out) return;  // a cache that cannot be written is only slower
  }
  std::error_code ignored;
  std::filesystem::rename(temporary, path, ignored);
}

std::optional<ConvexDecomposition> read_decomposition(const std::string& path,
                                                      const DecompositionSettings& settings) {
  std::ifstream in(path);
  std::string format;
  if (!in || !std::getline(in, format) || format != kCacheFormat) return std::nullopt;
  size_t parts = 0;
  in >> parts;
  ConvexDecomposition d;
  d.settings = settings;
  for (size_t i = 0; i < parts && in; ++i) {
    size_t vertices = 0, triangles = 0;
    ConvexPart p;
    in >> vertices >> triangles >> p.volume;
    p.vertices.resize(vertices);
    for (Eigen::Vector3d& v : p.vertices) in >> v.x() >> v.y() >> v.z();
    p.triangles.resize(triangles);
    for (Eigen::Vector3i& t : p.triangles) {
      in >> t[0] >> t[1] >> t[2];
      if (t.minCoeff() < 0 || t.maxCoeff() >= static_cast<int>(vertices)) return std::nullopt;
    }
    for (const Eigen::Vector3i& t : p.triangles) {  // planes as part_from_hull makes them
      const Eigen::Vector3d& a = p.vertices[static_cast<size_t>(t[0])];
      const Eigen::Vector3d n = (p.vertices[static_cast<size_t>(t[1])] - a)
                                    .cross(p.vertices[static_cast<size_t>(t[2])] - a)
                                    .normalized();
      p.planes.emplace_back(n.x(), n.y(), n.z(), -n.dot(a));
    }
    d.parts_volume += p.volume;
    d.parts.push_back(std::move(p));
  }
  if (!in || d.parts.size() != parts || parts == 0) return std::nullopt;
  return d;
}

}  // namespace

DecompositionCache::DecompositionCache(std::string directory) : directory_(std::move(directory)) {}

std::shared_ptr<const ConvexDecomposition> DecompositionCache::get(
    const TriangleMesh& mesh, std::uint64_t mesh_hash, const DecompositionSettings& settings) {
  std::shared_ptr<Entry> entry;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = entries_[{mesh_hash, settings_hash(settings)}];
    if (!slot) slot = std::make_shared<Entry>();
    entry = slot;
  }
  std::call_once(entry->once, [&] {
    const std::string file = directory_.empty()
                                 ? std::string()
                                 : cache_file(directory_, mesh_hash, settings_hash(settings));
    if (!file.empty()) {
      if (std::optional<ConvexDecomposition> stored = read_decomposition(file, settings)) {
        entry->value = std::make_shared<const ConvexDecomposition>(std::move(*stored));
        return;
      }
    }
    entry->value = std::make_shared<const ConvexDecomposition>(decompose_convex(mesh, settings));
    if (!file.empty()) {
      std::error_code ignored;
      std::filesystem::create_directories(directory_, ignored);
      write_decomposition(file, *entry->value);
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    ++computed_;
  });
  return entry->value;
}

int DecompositionCache::decompositions() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return computed_;
}

}  // namespace quadgrasp
