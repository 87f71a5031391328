// The viewer page's data object (see quadgrasp/output/viewer_html.hpp for what it reads):
// mesh {positions (Float32 x,y,z), indices (Uint32), face_surface (Int32, -1 unassigned),
// outline (Float32 segment end points)} as base64, surfaces [{id, type, category, faces, area,
// color}], grasps [{rank, kind, width, score, ..., tcp and boxes[].matrix (column-major 4x4,
// object frame), boxes[].half (m), contacts[{position, normal, ...}], verdict}], support.
#pragma once

#include <nlohmann/json.hpp>

#include "quadgrasp/output/viewer_html.hpp"

namespace quadgrasp {

nlohmann::json viewer_data(const TriangleMesh& mesh, const Segmentation& segmentation,
                           const ViewerInput& input);

}  // namespace quadgrasp
