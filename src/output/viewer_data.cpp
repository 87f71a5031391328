// The viewer page's data: the mesh as base64 typed arrays, the surfaces and their colours,
// the outline segments, and the grasps with the gripper's boxes posed in the object frame.
#include "viewer_data.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/output/segmentation_json.hpp"

namespace quadgrasp {
namespace {

// The colour of faces no graspable surface claims (as surface_colors gives non-graspable types).
constexpr std::uint8_t kUnassignedGrey = 128;

std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const std::uint32_t b0 = p[i];
    const std::uint32_t b1 = i + 1 < bytes ? p[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < bytes ? p[i + 2] : 0;
    const std::uint32_t n = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes ? kAlphabet[n & 63] : '=';
  }
  return out;
}

// Typed arrays go into the page little-endian (what every browser's Float32Array reads on the
// platforms quadgrasp builds for).
template <typename T>
std::string base64_array(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

// Mesh edges whose two faces lie on different surfaces, and open edges: the patches' outlines,
// as pairs of points (Float32 x, y, z each).
std::vector<float> outline_segments(const TriangleMesh& mesh,
                                    const std::vector<int>& face_surface) {
  struct EdgeSide {
    std::uint64_t key;
    int face;
  };
  std::vector<EdgeSide> sides;
  sides.reserve(3 * static_cast<std::size_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f) {
    const Eigen::Vector3i& t = mesh.faces[static_cast<std::size_t>(f)];
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(std::min(t[k], t[(k + 1) % 3]));
      const auto b = static_cast<std::uint32_t>(std::max(t[k], t[(k + 1) % 3]));
      sides.push_back({(std::uint64_t{a} << 32) | b, f});
    }
  }
  std::stable_sort(sides.begin(), sides.end(),
                   [](const EdgeSide& x, const EdgeSide& y) { return x.key < y.key; });
  std::vector<float> points;
  auto emit = [&](std::uint64_t key) {
    for (const std::uint32_t v :
         {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xffffffffu)})
      for (int c = 0; c < 3; ++c) points.push_back(static_cast<float>(mesh.vertices[v][c]));
  };
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    bool differs = false;
    while (j < sides.size() && sides[j].key == sides[i].key) {
      differs = differs || face_surface[static_cast<std::size_t>(sides[j].face)] !=
                               face_surface[static_cast<std::size_t>(sides[i].face)];
      ++j;
    }
    if (differs || j - i == 1) emit(sides[i].key);
    i = j;
  }
  return points;
}

// The legend's classes: the four graspable types, the rest (other quadrics) unassigned.
const char* category(SurfaceType type) {
  switch (type) {
    case SurfaceType::kPlane:
      return "plane";
    case SurfaceType::kEllipsoid:
      return "ellipsoid";
    case SurfaceType::kEllipticCylinder:
      return "cylinder";
    case SurfaceType::kHyperboloidOneSheet:
      return "hyperboloid";
    default:
      return "unassigned";
  }
}

nlohmann::json rgb(const Rgb& c) { return nlohmann::json::array({c[0], c[1], c[2]}); }

const nlohmann::json& field(const nlohmann::json& object, const char* key, const std::string& where,
                            const std::string& source) {
  if (!object.is_object() || !object.contains(key))
    throw InputError(source, where + ": missing \"" + key + "\"");
  return object[key];
}

double number(const nlohmann::json& object, const char* key, const std::string& where,
              const std::string& source) {
  const nlohmann::json& v = field(object, key, where, source);
  if (!v.is_number()) throw InputError(source, where + ": \"" + key + "\" is not a number");
  return v.get<double>();
}

Eigen::Isometry3d pose_from_rows(const nlohmann::json& rows, const std::string& where,
                                 const std::string& source) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (!rows.is_array() || rows.size() != 4)
    throw InputError(source, where + ": tcp.matrix is not 4 rows");
  for (int r = 0; r < 3; ++r) {
    const nlohmann::json& row = rows[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4)
      throw InputError(source, where + ": tcp.matrix row is not 4 numbers");
    for (int c = 0; c < 4; ++c) {
      if (!row[static_cast<std::size_t>(c)].is_number())
        throw InputError(source, where + ": tcp.matrix holds a non-number");
      pose.matrix()(r, c) = row[static_cast<std::size_t>(c)].get<double>();
    }
  }
  return pose;
}

// Column-major 4x4, as three.js's Matrix4.fromArray reads it.
nlohmann::json column_major(const Eigen::Isometry3d& pose) {
  nlohmann::json m = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m.push_back(pose.matrix()(r, c));
  return m;
}

// "held 6/6", "dropped 0/6", "held 4/6 (slipped)": the validation's verdict on one grasp.
std::string verdict(const nlohmann::json& validated) {
  if (!validated.contains("directions") || !validated["directions"].is_array()) return "";
  int held = 0, total = 0;
  std::string failure;
  for (const nlohmann::json& d : validated["directions"]) {
    const std::string result = d.value("result", "");
    ++total;
    if (result == "held")
      ++held;
    else if (failure.empty())
      failure = result;
  }
  const std::string counts = std::to_string(held) + "/" + std::to_string(total);
  if (held == total) return "held " + counts;
  if (held == 0) return failure + " " + counts;
  return "held " + counts + " (" + failure + ")";
}

// The grasp fields the page's numbers panel shows, copied when present.
constexpr const char* kGraspNumbers[] = {
    "rank",       "kind",           "surfaces",          "width",        "closing_width",
    "score",      "epsilon",        "hold_class",        "holds_weight", "max_mass",
    "com_offset", "max_com_offset", "support_clearance", "alternatives", "total_normal_force"};

nlohmann::json grasp_data(const nlohmann::json& g, const Gripper& gripper, const std::string& where,
                          const std::string& source) {
  const Eigen::Isometry3d tcp =
      pose_from_rows(field(field(g, "tcp", where, source), "matrix", where, source), where, source);
  const double width = number(g, "width", where, source);
  const nlohmann::json& closing = g.contains("closing_width") ? g["closing_width"] : nullptr;
  // What the hand closes to (Candidate::hand_opening): the closing width once screened.
  const double opening = closing.is_number() ? std::max(width, closing.get<double>()) : width;
  nlohmann::json out;
  for (const char* key : kGraspNumbers)
    if (g.contains(key)) out[key] = g[key];
  out["tcp"] = column_major(tcp);
  nlohmann::json boxes = nlohmann::json::array();
  for (const GripperBox& box : gripper_boxes(gripper, opening)) {
    const nlohmann::json half = {box.half_extents.x(), box.half_extents.y(), box.half_extents.z()};
    boxes.push_back({{"part", box.part}, {"matrix", column_major(tcp * box.pose)}, {"half", half}});
  }
  out["boxes"] = boxes;
  nlohmann::json contacts = nlohmann::json::array();
  if (g.contains("contacts") && g["contacts"].is_array()) {
    for (const nlohmann::json& c : g["contacts"]) {
      nlohmann::json k;
      for (const char* key : {"surface", "position", "normal", "pressure", "area", "normal_force",
                              "peak_pressure", "torsion_radius"})
        if (c.contains(key)) k[key] = c[key];
      if (!k.contains("position") || !k.contains("normal"))
        throw InputError(source, where + ": a contact lacks position or normal");
      contacts.push_back(k);
    }
  }
  out["contacts"] = contacts;
  return out;
}

}  // namespace

nlohmann::json viewer_data(const TriangleMesh& mesh, const Segmentation& segmentation,
                           const ViewerInput& input) {
  nlohmann::json data;
  data["title"] = input.title;
  std::vector<float> positions;
  positions.reserve(3 * static_cast<std::size_t>(mesh.vertex_count()));
  for (const Eigen::Vector3d& v : mesh.vertices)
    for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(v[c]));
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * static_cast<std::size_t>(mesh.face_count()));
  for (const Eigen::Vector3i& f : mesh.faces)
    for (int c = 0; c < 3; ++c) indices.push_back(static_cast<std::uint32_t>(f[c]));
  std::vector<std::int32_t> face_surface(segmentation.face_surface.begin(),
                                         segmentation.face_surface.end());
  face_surface.resize(static_cast<std::size_t>(mesh.face_count()), -1);
  data["mesh"] = {{"positions", base64_array(positions)},
                  {"indices", base64_array(indices)},
                  {"face_surface", base64_array(face_surface)},
                  {"outline", base64_array(outline_segments(mesh, face_surface))}};
  const std::vector<Rgb> colors = surface_colors(segmentation);
  nlohmann::json surfaces = nlohmann::json::array();
  for (const Surface& s : segmentation.surfaces) {
    surfaces.push_back({{"id", s.id},
                        {"type", to_string(s.type)},
                        {"category", category(s.type)},
                        {"faces", static_cast<int>(s.faces.size())},
                        {"area", s.area},
                        {"color", rgb(colors[static_cast<std::size_t>(s.id)])}});
  }
  data["surfaces"] = surfaces;
  data["unassigned_color"] = rgb({kUnassignedGrey, kUnassignedGrey, kUnassignedGrey});

  nlohmann::json grasps = nlohmann::json::array();
  const nlohmann::json& plan = input.plan;
  if (!plan.is_null()) {
    const std::string& source = input.plan_source;
    const nlohmann::json& mesh_report = field(plan, "mesh", "plan", source);
    if (mesh_report.contains("faces") && mesh_report["faces"].is_number_integer() &&
        mesh_report["faces"].get<int>() != mesh.face_count())
      throw InputError(source, "the plan was made for a mesh of " +
                                   std::to_string(mesh_report["faces"].get<int>()) +
                                   " faces, this mesh has " + std::to_string(mesh.face_count()));
    // The plan's gripper JSON is YAML too, so the gripper reader validates it; a bad one is
    // the plan file's fault.
    Gripper gripper;
    try {
      gripper = parse_gripper_yaml(field(plan, "gripper", "plan", source).dump(), source, "plan");
    } catch (const ConfigError& e) {
      throw InputError(source, std::string("the plan's gripper: ") + e.what());
    }
    data["gripper"] = gripper.name;
    const nlohmann::json& list = field(plan, "grasps", "plan", source);
    if (!list.is_array()) throw InputError(source, "\"grasps\" is not an array");
    std::size_t index = 0;
    for (const nlohmann::json& g : list) {
      const std::string where = "grasps[" + std::to_string(index++) + "]";
      if (static_cast<int>(grasps.size()) >= input.top) break;
      if (!g.value("feasible", true)) continue;
      grasps.push_back(grasp_data(g, gripper, where, source));
    }
    if (plan.contains("support") && !plan["support"].is_null()) data["support"] = plan["support"];
  }
  if (!input.validation.is_null()) {
    const nlohmann::json& validated =
        field(input.validation, "grasps", "validation", input.validation_source);
    if (!validated.is_array())
      throw InputError(input.validation_source, "\"grasps\" is not an array");
    for (nlohmann::json& g : grasps) {
      for (const nlohmann::json& v : validated) {
        if (v.value("rank", -1) != g.value("rank", -2)) continue;
        g["verdict"] = verdict(v);
        if (v.contains("held_fraction")) g["held_fraction"] = v["held_fraction"];
      }
    }
  }
  data["grasps"] = grasps;
  return data;
}

}  // namespace quadgrasp
