// A content hash of a loaded mesh: what binds a plan to the mesh it was made for.
//
// Input: a TriangleMesh (after unit and scale). Output: FNV-1a 64 (core/hash.hpp) over the
// vertex coordinates (IEEE doubles, little-endian bytes) and the face indices (int32), in
// order. Same mesh, same hash on every machine; a changed coordinate, unit or scale changes it.
#pragma once

#include <cstdint>

#include "quadgrasp/core/hash.hpp"
#include "quadgrasp/mesh/mesh.hpp"

namespace quadgrasp {

std::uint64_t mesh_hash(const TriangleMesh& mesh);

}  // namespace quadgrasp
