#include "quadgrasp/output/json.hpp"

namespace quadgrasp {

nlohmann::json to_json(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json to_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

nlohmann::json to_json(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3)});
  return rows;
}

nlohmann::json to_json(const MeshReport& r) {
  const LoadReport& l = r.load;
  nlohmann::json j;
  j["file"] = l.file;
  j["format"] = l.format;
  // The unit of the file's coordinates; every number quadgrasp writes is in metres.
  j["file_unit"] = to_string(l.unit);
  j["unit_assumed"] = l.unit_assumed;
  j["scale_to_metres"] = l.scale_to_metres;
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["input_vertices"] = l.input_vertices;
  j["input_faces"] = l.input_faces;
  j["welded_vertices"] = l.welded_vertices;
  j["degenerate_faces"] = l.degenerate_faces;
  j["duplicate_faces"] = l.duplicate_faces;
  j["zero_area_faces"] = l.zero_area_faces;
  j["flipped_faces"] = l.flipped_faces;
  j["inverted_components"] = l.inverted_components;
  j["boundary_edges"] = r.boundary_edges;
  j["nonmanifold_edges"] = r.nonmanifold_edges;
  j["inconsistent_edges"] = r.inconsistent_edges;
  j["components"] = r.components;
  j["closed"] = r.closed;
  j["watertight"] = r.watertight;
  j["bounding_box"] = {{"min", to_json(r.bounding_box.min)}, {"max", to_json(r.bounding_box.max)}};
  j["area"] = r.area;
  j["volume"] = r.mass.volume;
  j["density"] = r.mass.density;
  j["mass"] = r.mass.mass;
  j["center_of_mass"] = to_json(r.mass.center_of_mass);
  j["inertia"] = to_json(r.mass.inertia);
  j["mass_properties_approximate"] = r.mass.approximate;
  j["warnings"] = r.warnings;
  return j;
}

std::string dump_json(const nlohmann::json& value) { return value.dump(2) + "\n"; }

}  // namespace quadgrasp
