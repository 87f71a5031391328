// JSON and coloured-mesh forms of a segmentation.
//
// JSON (quadgrasp segment): top level {"mesh": the info report, "tolerance": m,
// "surface_count": n, "surfaces": [...]}; each surface has id, type, faces (count), area (m^2),
// rms_error and max_error (m), center, rotation (rows of the 3x3 matrix whose columns are the
// principal axes), canonical_coefficients (1/m^2), convex, boundary_centroid,
// boundary_point_count, neighbors; radii (m) for ellipsoids and hyperboloids (3) and elliptic
// cylinders (2, the cross-section); axis, axis_min, axis_max (m) for cylinders and
// hyperboloids of one sheet; normal, offset (m) and boundary_ellipse for planes; quadric
// {A, b, c} in the object frame for the others.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/segmentation/segment.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

nlohmann::json to_json(const Surface& surface);
nlohmann::json to_json(const MeshReport& mesh, const Segmentation& segmentation);

using Rgb = std::array<std::uint8_t, 3>;

/// A colour per surface: the hue by type (planes blue, ellipsoids red, elliptic cylinders
/// green, hyperboloids of one sheet yellow, the rest grey), lightness and saturation varied by
/// id so neighbours differ.
std::vector<Rgb> surface_colors(const Segmentation& segmentation);

/// ASCII PLY of the mesh with each face coloured (vertices repeated per face, so every viewer
/// shows flat per-surface colours through vertex colours).
std::string colored_ply(const TriangleMesh& mesh, const std::vector<int>& face_surface,
                        const std::vector<Rgb>& colors);

}  // namespace quadgrasp
