// The grasp viewer: one self-contained HTML page (three.js inlined, no network access) showing
// the object coloured by surface, the surface outlines or the raw mesh, the gripper's boxes at
// the best grasps, their contacts and numbers, the support plane and the object frame.
//
// Input: the mesh (object frame, metres) and its segmentation; optionally the JSON of a
// `quadgrasp plan` result (grasps[].rank, kind, width, closing_width, score, epsilon,
// feasible, tcp.matrix, contacts[].position/normal, holds_weight, hold_class, ...; gripper
// (every field); support (optional: {normal, offset} with normal . x = offset, or [nx, ny,
// nz, d] with n . x + d = 0)) and of a `quadgrasp validate` result (grasps[].rank,
// held_fraction, directions[].result). Output: the HTML text, deterministic (same input,
// same bytes). The page's JavaScript hook: the URL fragment `#grasp=N` selects the grasp of
// rank N; the page writes its first frame's time (ms since navigation start) into
// <body data-first-frame-ms> and every script error into <pre id="qg-errors">.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp {

/// How many of the best feasible grasps the page draws and lists by default.
inline constexpr int kDefaultViewerTop = 10;

/// The JavaScript the page inlines: three.js and its OrbitControls (Debian's libjs-three).
struct ViewerScripts {
  std::string three;           ///< three.min.js
  std::string orbit_controls;  ///< examples/js/controls/OrbitControls.js (global THREE)
};

struct ViewerInput {
  std::string title;              ///< shown in the page's header (e.g. the mesh file)
  nlohmann::json plan;            ///< a `plan` result, or null
  nlohmann::json validation;      ///< a `validate` result, or null
  int top = kDefaultViewerTop;    ///< best feasible grasps drawn and listed
  std::string plan_source;        ///< names the plan in error messages
  std::string validation_source;  ///< names the validation in error messages
};

/// The directory searched for three.js: $QUADGRASP_THREE_JS_DIR when set, else the one found
/// when quadgrasp was configured (Debian: /usr/share/javascript/three).
std::string default_three_js_dir();

/// Reads three.min.js and examples/js/controls/OrbitControls.js under `dir`; throws InputError
/// naming the missing file (install Debian's libjs-three).
ViewerScripts load_viewer_scripts(const std::string& dir);

/// The page. Throws InputError (naming input.plan_source or input.validation_source) when the
/// plan or validation JSON lacks a field the page needs, or when the plan's mesh has another
/// face count than `mesh`.
std::string viewer_html(const TriangleMesh& mesh, const Segmentation& segmentation,
                        const ViewerInput& input, const ViewerScripts& scripts);

}  // namespace quadgrasp
