#include "quadgrasp/output/segmentation_json.hpp"

#include <cmath>
#include <sstream>

#include "quadgrasp/output/json.hpp"

namespace quadgrasp {

nlohmann::json to_json(const Surface& s) {
  nlohmann::json j;
  j["id"] = s.id;
  j["type"] = to_string(s.type);
  j["faces"] = static_cast<int>(s.faces.size());
  j["area"] = s.area;
  j["rms_error"] = s.rms_error;
  j["max_error"] = s.max_error;
  j["center"] = to_json(s.center);
  j["rotation"] = to_json(s.rotation);
  j["canonical_coefficients"] = to_json(s.canonical_coefficients());
  j["convex"] = s.convex();
  j["boundary_centroid"] = to_json(s.boundary_centroid);
  j["boundary_point_count"] = static_cast<int>(s.boundary_points.size());
  j["neighbors"] = s.neighbors;
  j["graspable"] = is_graspable(s.type);
  nlohmann::json radii = nlohmann::json::array();
  const Eigen::Vector3d semi_axes = s.radii();
  for (int i = 0; i < 3; ++i)
    if (std::isfinite(semi_axes[i])) radii.push_back(semi_axes[i]);
  if (s.type != SurfaceType::kPlane) j["radii"] = radii;
  if (s.type == SurfaceType::kEllipticCylinder || s.type == SurfaceType::kHyperboloidOneSheet) {
    j["axis"] = to_json(s.axis());
    j["axis_min"] = s.quadric_part().axis_min;
    j["axis_max"] = s.quadric_part().axis_max;
  }
  if (s.type == SurfaceType::kPlane) {
    j["normal"] = to_json(s.plane().normal);
    j["offset"] = s.plane().offset;
    const BoundaryEllipse& e = s.plane().boundary_ellipse;
    j["boundary_ellipse"] = {{"center", to_json(e.center)},
                             {"major_axis", to_json(e.major_axis)},
                             {"minor_axis", to_json(e.minor_axis)},
                             {"major_radius", e.major_radius},
                             {"minor_radius", e.minor_radius}};
  } else {
    j["quadric"] = {{"A", to_json(s.quadric.A)}, {"b", to_json(s.quadric.b)}, {"c", s.quadric.c}};
  }
  return j;
}

nlohmann::json to_json(const MeshReport& mesh, const Segmentation& segmentation) {
  nlohmann::json j;
  j["mesh"] = to_json(mesh);
  j["tolerance"] = segmentation.tolerance;
  j["surface_count"] = static_cast<int>(segmentation.surfaces.size());
  nlohmann::json surfaces = nlohmann::json::array();
  for (const Surface& s : segmentation.surfaces) surfaces.push_back(to_json(s));
  j["surfaces"] = std::move(surfaces);
  return j;
}

namespace {

// Hue (degrees) of each type in the coloured mesh.
constexpr double kHuePlane = 215.0;
constexpr double kHueEllipsoid = 0.0;
constexpr double kHueCylinder = 120.0;
constexpr double kHueHyperboloid = 55.0;
constexpr double kHueJitter = 25.0;  // +- per surface within its type's band

Rgb hsv(double h, double s, double v) {
  h = std::fmod(h + 360.0, 360.0) / 60.0;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i) {
    case 0:
      r = v, g = t, b = p;
      break;
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    default:
      r = v, g = p, b = q;
      break;
  }
  auto byte = [](double x) { return static_cast<std::uint8_t>(std::lround(255.0 * x)); };
  return {byte(r), byte(g), byte(b)};
}

}  // namespace

std::vector<Rgb> surface_colors(const Segmentation& segmentation) {
  std::vector<Rgb> colors;
  for (const Surface& s : segmentation.surfaces) {
    // Golden-ratio sequence: successive ids spread evenly over the variations.
    const double u = std::fmod(s.id * 0.6180339887498949, 1.0);
    const double w = std::fmod(s.id * 0.7548776662466927, 1.0);
    double hue = 0.0, saturation = 0.45 + 0.5 * w, value = 0.55 + 0.45 * u;
    switch (s.type) {
      case SurfaceType::kPlane:
        hue = kHuePlane;
        break;
      case SurfaceType::kEllipsoid:
        hue = kHueEllipsoid;
        break;
      case SurfaceType::kEllipticCylinder:
        hue = kHueCylinder;
        break;
      case SurfaceType::kHyperboloidOneSheet:
        hue = kHueHyperboloid;
        break;
      default:
        saturation = 0.0;
        break;
    }
    colors.push_back(hsv(hue + kHueJitter * (2.0 * u - 1.0), saturation, value));
  }
  return colors;
}

std::string colored_ply(const TriangleMesh& mesh, const std::vector<int>& face_surface,
                        const std::vector<Rgb>& colors) {
  std::ostringstream out;
  out.precision(9);
  out << "ply\nformat ascii 1.0\ncomment quadgrasp segmentation: a colour per surface\n"
      << "element vertex " << 3 * mesh.face_count() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element face " << mesh.face_count() << "\nproperty list uchar int vertex_indices\n"
      << "end_header\n";
  for (int f = 0; f < mesh.face_count(); ++f) {
    const Rgb& c = colors[static_cast<size_t>(face_surface[static_cast<size_t>(f)])];
    for (const Eigen::Vector3d& v : mesh.corners(f))
      out << v.x() << ' ' << v.y() << ' ' << v.z() << ' ' << int{c[0]} << ' ' << int{c[1]} << ' '
          << int{c[2]} << '\n';
  }
  for (int f = 0; f < mesh.face_count(); ++f)
    out << "3 " << 3 * f << ' ' << 3 * f + 1 << ' ' << 3 * f + 2 << '\n';
  return out.str();
}

}  // namespace quadgrasp
