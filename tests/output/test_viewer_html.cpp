// The viewer page's writer: the data it embeds (mesh round trip, outlines, gripper boxes,
// verdicts), its input checks, and that the page holds no URL. The page in a browser:
// tests/viewer/check_viewer.py.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/output/candidates_json.hpp"
#include "quadgrasp/output/viewer_html.hpp"
#include "test_support.hpp"

namespace quadgrasp {
namespace {

constexpr int kBoxSubdivisions = 2;
const Eigen::Vector3d kBoxSize(0.04, 0.06, 0.08);  // m

// Stand-in scripts: the writer copies them; the real three.js is only needed in the browser.
const ViewerScripts kScripts{"var THREE = {}; // see http://example.org </script>", "// orbit"};

// The cube's six sides as six plane surfaces (make_box emits the sides in turn).
Segmentation box_sides(const TriangleMesh& mesh) {
  Segmentation s;
  const int per_side = 2 * kBoxSubdivisions * kBoxSubdivisions;
  for (int id = 0; id < 6; ++id) {
    Surface surface;
    surface.id = id;
    surface.type = SurfaceType::kPlane;
    s.surfaces.push_back(surface);
  }
  for (int f = 0; f < mesh.face_count(); ++f) {
    s.face_surface.push_back(f / per_side);
    s.surfaces[static_cast<std::size_t>(f / per_side)].faces.push_back(f);
  }
  return s;
}

std::vector<unsigned char> decode_base64(const std::string& text) {
  std::vector<unsigned char> out;
  unsigned value = 0;
  int bits = 0;
  for (const char c : text) {
    int d = -1;
    if (c >= 'A' && c <= 'Z') d = c - 'A';
    if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
    if (c >= '0' && c <= '9') d = c - '0' + 52;
    if (c == '+') d = 62;
    if (c == '/') d = 63;
    if (d < 0) continue;
    value = (value << 6) | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((value >> bits) & 0xff));
    }
  }
  return out;
}

template <typename T>
std::vector<T> decode_array(const std::string& text) {
  const std::vector<unsigned char> bytes = decode_base64(text);
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"qg-data\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

nlohmann::json grasp(int rank, bool feasible, double x) {
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.translation() = Eigen::Vector3d(x, 0.0, 0.0);
  return {{"rank", rank},
          {"kind", "plane-plane"},
          {"width", 0.04},
          {"closing_width", 0.045},
          {"score", 0.5 / rank},
          {"feasible", feasible},
          {"tcp", pose_to_json(tcp)},
          {"contacts", {{{"surface", 0}, {"position", {x - 0.02, 0, 0}}, {"normal", {-1, 0, 0}}}}}};
}

Gripper named_gripper() {
  Gripper g;
  g.name = "test";
  return g;
}

nlohmann::json plan_for(const TriangleMesh& mesh) {
  return {{"mesh", {{"faces", mesh.face_count()}}},
          {"gripper", to_json(named_gripper())},
          {"grasps", {grasp(1, true, 0.01), grasp(2, false, 0.0), grasp(3, true, 0.0)}}};
}

class ViewerHtml : public ::testing::Test {
 protected:
  TriangleMesh mesh = make_box(kBoxSize, kBoxSubdivisions);
  Segmentation segmentation = box_sides(mesh);
};

TEST_F(ViewerHtml, MeshRoundTripsThroughTheBase64Arrays) {
  const nlohmann::json data = page_data(viewer_html(mesh, segmentation, {}, kScripts));
  const auto positions = decode_array<float>(data["mesh"]["positions"]);
  const auto indices = decode_array<std::uint32_t>(data["mesh"]["indices"]);
  const auto faces = decode_array<std::int32_t>(data["mesh"]["face_surface"]);
  ASSERT_EQ(positions.size(), 3u * static_cast<std::size_t>(mesh.vertex_count()));
  ASSERT_EQ(indices.size(), 3u * static_cast<std::size_t>(mesh.face_count()));
  ASSERT_EQ(faces.size(), static_cast<std::size_t>(mesh.face_count()));
  for (int v = 0; v < mesh.vertex_count(); ++v)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(positions[static_cast<std::size_t>(3 * v + c)],
                static_cast<float>(mesh.vertices[static_cast<std::size_t>(v)][c]));
  for (int f = 0; f < mesh.face_count(); ++f) {
    EXPECT_EQ(faces[static_cast<std::size_t>(f)],
              segmentation.face_surface[static_cast<std::size_t>(f)]);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(indices[static_cast<std::size_t>(3 * f + c)],
                static_cast<std::uint32_t>(mesh.faces[static_cast<std::size_t>(f)][c]));
  }
  EXPECT_EQ(data["surfaces"].size(), 6u);
  EXPECT_EQ(data["surfaces"][0]["category"], "plane");
  EXPECT_TRUE(data["grasps"].empty());
}

TEST_F(ViewerHtml, OutlinesAreTheCubesEdges) {
  // Six sides, one surface each: the outline is the 12 edges, each cut into
  // kBoxSubdivisions mesh edges; the sides' inner edges and diagonals are not in it.
  const nlohmann::json data = page_data(viewer_html(mesh, segmentation, {}, kScripts));
  const auto outline = decode_array<float>(data["mesh"]["outline"]);
  ASSERT_EQ(outline.size(), 12u * kBoxSubdivisions * 2 * 3);
  const Eigen::Vector3d half = 0.5 * kBoxSize;
  for (std::size_t p = 0; p < outline.size(); p += 3) {
    int on_faces = 0;  // coordinates on a side: an edge point has at least two
    for (int c = 0; c < 3; ++c)
      if (std::abs(std::abs(outline[p + static_cast<std::size_t>(c)]) - half[c]) < 1e-6) ++on_faces;
    EXPECT_GE(on_faces, 2) << "point " << p / 3;
  }
}

TEST_F(ViewerHtml, GrippersAreTheGeometrysBoxesAtTheClosingWidth) {
  ViewerInput input;
  input.plan = plan_for(mesh);
  const nlohmann::json data = page_data(viewer_html(mesh, segmentation, input, kScripts));
  ASSERT_EQ(data["grasps"].size(), 2u);  // the infeasible rank 2 is left out
  EXPECT_EQ(data["grasps"][0]["rank"], 1);
  EXPECT_EQ(data["grasps"][1]["rank"], 3);
  const Gripper gripper;
  const std::vector<GripperBox> boxes = gripper_boxes(gripper, 0.045);
  const nlohmann::json& drawn = data["grasps"][0]["boxes"];
  ASSERT_EQ(drawn.size(), boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    EXPECT_EQ(drawn[b]["part"], boxes[b].part);
    for (int c = 0; c < 3; ++c) {
      // Column-major: the translation is elements 12..14; the TCP sits at x = 0.01 m.
      const double expected = boxes[b].pose.translation()[c] + (c == 0 ? 0.01 : 0.0);
      EXPECT_NEAR(drawn[b]["matrix"][static_cast<std::size_t>(12 + c)].get<double>(), expected,
                  1e-12);
      EXPECT_NEAR(drawn[b]["half"][static_cast<std::size_t>(c)].get<double>(),
                  boxes[b].half_extents[c], 1e-12);
    }
  }
  // pad_left's inner face at the closing width's half, left of the TCP (gripper.hpp).
  EXPECT_NEAR(drawn[0]["matrix"][12].get<double>(), 0.01 - 0.0225 - 0.5 * gripper.pad_thickness,
              1e-12);
  EXPECT_EQ(data["grasps"][0]["contacts"].size(), 1u);
  input.top = 1;
  EXPECT_EQ(page_data(viewer_html(mesh, segmentation, input, kScripts))["grasps"].size(), 1u);
}

TEST_F(ViewerHtml, VerdictCountsTheHeldDirections) {
  ViewerInput input;
  input.plan = plan_for(mesh);
  input.validation = {
      {"grasps",
       {{{"rank", 1},
         {"held_fraction", 2.0 / 3.0},
         {"directions", {{{"result", "held"}}, {{"result", "slipped"}}, {{"result", "held"}}}}},
        {{"rank", 3},
         {"held_fraction", 0.0},
         {"directions", {{{"result", "dropped"}}, {{"result", "dropped"}}}}}}}};
  const nlohmann::json data = page_data(viewer_html(mesh, segmentation, input, kScripts));
  EXPECT_EQ(data["grasps"][0]["verdict"], "held 2/3 (slipped)");
  EXPECT_EQ(data["grasps"][1]["verdict"], "dropped 0/2");
}

TEST_F(ViewerHtml, SupportIsPassedOnWhenThePlanHasOne) {
  ViewerInput input;
  input.plan = plan_for(mesh);
  EXPECT_FALSE(page_data(viewer_html(mesh, segmentation, input, kScripts)).contains("support"));
  input.plan["support"] = {{"normal", {0, 0, 1}}, {"offset", -0.04}};
  EXPECT_EQ(page_data(viewer_html(mesh, segmentation, input, kScripts))["support"]["offset"],
            -0.04);
}

TEST_F(ViewerHtml, BadPlansAreInputErrors) {
  ViewerInput input;
  input.plan_source = "plan.json";
  input.plan = plan_for(mesh);
  input.plan["mesh"]["faces"] = mesh.face_count() + 1;
  EXPECT_THROW(viewer_html(mesh, segmentation, input, kScripts), InputError);
  input.plan = plan_for(mesh);
  input.plan["grasps"][0].erase("width");
  EXPECT_THROW(viewer_html(mesh, segmentation, input, kScripts), InputError);
  input.plan = plan_for(mesh);
  input.plan["grasps"][0]["tcp"]["matrix"] = {1, 2};
  EXPECT_THROW(viewer_html(mesh, segmentation, input, kScripts), InputError);
  input.plan = plan_for(mesh);
  input.plan["gripper"]["max_width"] = -1.0;
  EXPECT_THROW(viewer_html(mesh, segmentation, input, kScripts), InputError);
  EXPECT_THROW(load_viewer_scripts("/nonexistent/three"), InputError);
}

TEST_F(ViewerHtml, PageIsDeterministicAndHoldsNoUrl) {
  ViewerInput input;
  input.title = "box <1>";
  input.plan = plan_for(mesh);
  const std::string html = viewer_html(mesh, segmentation, input, kScripts);
  EXPECT_EQ(html, viewer_html(mesh, segmentation, input, kScripts));
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_NE(html.find("box &lt;1&gt;"), std::string::npos);
  // The stand-in three.js's "</script>" cannot close its element early.
  EXPECT_NE(html.find("<\\/script>"), std::string::npos);
  std::size_t closes = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos;
       at = html.find("</script>", at + 1))
    ++closes;
  EXPECT_EQ(closes, 5u);  // error sink, three.js, OrbitControls, data, viewer
}

TEST(ViewCommand, WritesThePageAndRefusesBadInput) {
  const std::string dir = testing::temp_dir("view_command");
  const std::string mesh = testing::test_data("ycb/005_tomato_soup_can.stl");
  const std::string page = dir + "/view.html";
  if (!std::filesystem::exists(default_three_js_dir() + "/three.min.js"))
    GTEST_SKIP() << "three.js (Debian libjs-three) is not installed";
  const testing::CommandResult ok = testing::run_cli("view '" + mesh + "' --out '" + page + "'");
  ASSERT_EQ(ok.exit_status, 0) << ok.err;
  EXPECT_NE(testing::read_file(page).find("quadgrasp view: 005_tomato_soup_can.stl"),
            std::string::npos);
  EXPECT_EQ(testing::run_cli("view '" + mesh + "'").exit_status, kExitUsage);  // no --out
  EXPECT_EQ(testing::run_cli("view '" + mesh + "' --grasps /nonexistent.json --out '" + page + "'")
                .exit_status,
            kExitInputError);
  EXPECT_EQ(testing::run_cli("view '" + mesh + "' --out -").exit_status, kExitInputError);
  // A plan of another mesh (the demo bottle) is refused, naming the face counts.
  const std::string plan = dir + "/plan.json";
  ASSERT_EQ(testing::run_cli("plan --out '" + plan + "'").exit_status, 0);
  const testing::CommandResult other =
      testing::run_cli("view '" + mesh + "' --grasps '" + plan + "' --out '" + page + "'");
  EXPECT_EQ(other.exit_status, kExitInputError);
  EXPECT_NE(other.err.find("faces"), std::string::npos) << other.err;
}

}  // namespace
}  // namespace quadgrasp
