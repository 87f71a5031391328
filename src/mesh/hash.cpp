#include "quadgrasp/mesh/hash.hpp"

#include <array>
#include <bit>

namespace quadgrasp {

std::uint64_t mesh_hash(const TriangleMesh& mesh) {
  static_assert(std::endian::native == std::endian::little, "the hash reads little-endian bytes");
  std::uint64_t h = kFnvOffsetBasis;
  for (const Eigen::Vector3d& v : mesh.vertices) h = fnv1a(v.data(), 3 * sizeof(double), h);
  for (const Eigen::Vector3i& f : mesh.faces) {
    const std::array<std::int32_t, 3> index = {f[0], f[1], f[2]};
    h = fnv1a(index.data(), sizeof(index), h);
  }
  return h;
}

}  // namespace quadgrasp
