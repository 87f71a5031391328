// Sanity checks of a PLY file before Assimp reads it. Assimp 5.2 reads a PLY whose header
// promises more elements than the body holds by padding with zeros, silently, and loops
// forever on several malformed headers (found by fuzz_load_mesh: a line "pr0" among the
// properties, no end_header, a type "list<"): these checks turn both into errors. Internal to
// the mesh stage.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace quadgrasp::detail {

/// True if `bytes` start "ply" in any case: what Assimp reads as a PLY, whatever the name.
bool looks_like_ply(std::string_view bytes);

/// Returns a description of the problem if `bytes` look like a PLY file whose header breaks
/// the PLY grammar (first line "ply"; then format, element NAME COUNT, property TYPE NAME,
/// property list TYPE TYPE NAME, comment and obj_info lines; end_header), or whose header
/// promises more data than the body holds. nullopt if it is consistent (or not a PLY file).
std::optional<std::string> ply_problem(std::string_view bytes);

}  // namespace quadgrasp::detail
