// Sanity checks of a PLY file before Assimp reads it. Assimp 5.2 reads a PLY whose header
// promises more elements than the body holds by padding with zeros, silently, and loops
// forever on a header line it does not know (found by fuzz_load_mesh: a line "pr0" among the
// properties): these checks turn both into errors. Internal to the mesh stage.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace quadgrasp::detail {

/// Returns a description of the problem if `bytes` start a PLY file ("ply") whose header has
/// a line that is not a PLY header keyword (ply, format, comment, obj_info, element,
/// property), or no end_header line; or whose header promises more data than the body holds.
/// nullopt if it is consistent (or not a PLY file).
std::optional<std::string> ply_problem(std::string_view bytes);

}  // namespace quadgrasp::detail
