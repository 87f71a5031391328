// FNV-1a 64-bit hashing (Fowler, Noll, Vo), for content hashes that bind outputs to their
// inputs (mesh/hash.hpp, gripper/hash.hpp) and key caches. Not cryptographic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace quadgrasp {

inline constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ULL;

/// FNV-1a 64 of `size` bytes, continuing from `state`.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t state = kFnvOffsetBasis);

/// 16 lowercase hex digits.
std::string hex_hash(std::uint64_t hash);

}  // namespace quadgrasp
