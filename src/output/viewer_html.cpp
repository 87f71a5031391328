#include "quadgrasp/output/viewer_html.hpp"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "quadgrasp/core/error.hpp"
#include "viewer_data.hpp"

namespace quadgrasp {
namespace {

// src/output/viewer/{page.html, viewer.js}, embedded by CMakeLists.txt.
#include "viewer_assets.inc"

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read three.js (install Debian's libjs-three)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// Script text made safe inside <script>: "</" cannot end the element early. "://" becomes
// ":\/\/", the same characters to JavaScript (it occurs only in string literals and comments:
// the XHTML namespace name, authors' pages), so the page's text holds no URL.
std::string inline_script(const std::string& js) {
  return replace_all(replace_all(js, "</", "<\\/"), "://", ":\\/\\/");
}

std::string escape_html(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Fills the template's @NAME@ markers in one pass, so no inserted text is scanned again.
std::string fill(const std::string& page, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find('@', at);
    const std::size_t close = open == std::string::npos ? open : page.find('@', open + 1);
    if (close == std::string::npos) break;
    const auto it = values.find(page.substr(open + 1, close - open - 1));
    if (it == values.end()) {
      out += page.substr(at, open + 1 - at);
      at = open + 1;
      continue;
    }
    out += page.substr(at, open - at);
    out += it->second;
    at = close + 1;
  }
  return out + page.substr(at);
}

}  // namespace

std::string default_three_js_dir() {
  if (const char* dir = std::getenv("QUADGRASP_THREE_JS_DIR"); dir != nullptr && *dir != '\0')
    return dir;
  return QUADGRASP_THREE_JS_DIR;
}

ViewerScripts load_viewer_scripts(const std::string& dir) {
  return {read_file(dir + "/three.min.js"),
          read_file(dir + "/examples/js/controls/OrbitControls.js")};
}

std::string viewer_html(const TriangleMesh& mesh, const Segmentation& segmentation,
                        const ViewerInput& input, const ViewerScripts& scripts) {
  const std::string data = viewer_data(mesh, segmentation, input).dump();
  return fill(kViewerPage, {{"TITLE", escape_html(input.title)},
                            {"THREE", inline_script(scripts.three)},
                            {"ORBIT_CONTROLS", inline_script(scripts.orbit_controls)},
                            {"DATA", inline_script(data)},
                            {"VIEWER", inline_script(kViewerScript)}});
}

}  // namespace quadgrasp
