// The `quadgrasp._core` extension: exceptions, meshes and segmentation here; planning and
// validation in plan.cpp. Every call releases the GIL while the library works.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <map>
#include <optional>

#include "bindings.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace py = pybind11;

namespace quadgrasp::python {
namespace {

py::array_t<double> points_array(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) r(static_cast<py::ssize_t>(i), k) = points[i][k];
  return a;
}

py::array_t<std::int32_t> faces_array(const std::vector<Eigen::Vector3i>& faces) {
  py::array_t<std::int32_t> a({static_cast<py::ssize_t>(faces.size()), py::ssize_t{3}});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) r(static_cast<py::ssize_t>(i), k) = faces[i][k];
  return a;
}

MeshHandle describe(LoadedMesh loaded, double density) {
  auto object = std::make_shared<MeshObject>();
  object->loaded = std::move(loaded);
  Topology topology = compute_topology(object->loaded.mesh);
  object->report = describe_mesh(object->loaded, topology, density);
  ObjectModelOptions options;
  options.density = density;
  object->model = std::make_shared<const ObjectModel>(
      build_object_model(object->loaded.mesh, std::move(topology), object->report.mass, options));
  return object;
}

MeshHandle load(const std::string& path, const std::optional<std::string>& unit, double scale,
                double density, long max_faces) {
  LoadOptions options;
  if (unit) {
    options.unit = parse_length_unit(*unit);
    if (!options.unit) throw UsageError("unit must be one of m, cm, mm, in (got '" + *unit + "')");
  }
  if (!(scale > 0.0)) throw UsageError("scale must be positive");
  if (!(density > 0.0)) throw UsageError("density must be positive");
  options.scale = scale;
  options.max_faces = max_faces;
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  MeshHandle mesh = describe(load_mesh(path, options), density);
  mesh->load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return mesh;
}

MeshHandle from_arrays(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& faces,
    double density, const std::string& name) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 3)
    throw UsageError("vertices must be an (N, 3) array of metres");
  if (faces.ndim() != 2 || faces.shape(1) != 3)
    throw UsageError("faces must be an (M, 3) array of vertex indices");
  if (!(density > 0.0)) throw UsageError("density must be positive");
  std::vector<Eigen::Vector3d> positions(static_cast<size_t>(vertices.shape(0)));
  auto v = vertices.unchecked<2>();
  for (py::ssize_t i = 0; i < vertices.shape(0); ++i)
    positions[static_cast<size_t>(i)] = {v(i, 0), v(i, 1), v(i, 2)};
  std::vector<Eigen::Vector3i> triangles(static_cast<size_t>(faces.shape(0)));
  auto f = faces.unchecked<2>();
  for (py::ssize_t i = 0; i < faces.shape(0); ++i) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t index = f(i, k);
      if (index < 0 || index >= vertices.shape(0))
        throw InputError(name, "face " + std::to_string(i) + " indexes vertex " +
                                   std::to_string(index) + ", which does not exist");
      triangles[static_cast<size_t>(i)][k] = static_cast<int>(index);
    }
  }
  py::gil_scoped_release release;
  LoadedMesh loaded;
  loaded.report.file = name;
  loaded.report.format = "array";
  loaded.report.unit_assumed = false;
  loaded.report.input_vertices = static_cast<int>(positions.size());
  loaded.report.input_faces = static_cast<int>(triangles.size());
  loaded.mesh = clean_mesh(positions, triangles, /*orient=*/true, loaded.report);
  return describe(std::move(loaded), density);
}

}  // namespace

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const nlohmann::json& item : j) list.append(to_python(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : j.items()) dict[py::str(key)] = to_python(item);
      return dict;
    }
    default:
      return py::none();
  }
}

void bind_errors(py::module_& m) {
  // One class per exit status of the CLI, all under quadgrasp.Error; each carries the
  // status as `exit_status` and the CLI's message (without "quadgrasp: error: ").
  static py::handle base = PyErr_NewExceptionWithDoc(
      "quadgrasp.Error", "Base of every quadgrasp error; `exit_status` is the CLI's.",
      PyExc_Exception, nullptr);
  py::setattr(base, "exit_status", py::int_(static_cast<int>(kExitInternalError)));
  m.attr("Error") = base;
  struct Kind {
    const char* name;
    int status;
    PyObject* extra_base;
    const char* doc;
  };
  const Kind kinds[] = {
      {"InternalError", kExitInternalError, nullptr, "A bug: an unexpected failure (exit 1)."},
      {"UsageError", kExitUsage, PyExc_ValueError, "A bad argument value or shape (exit 2)."},
      {"InputError", kExitInputError, nullptr,
       "A mesh or grasps input is missing, unreadable or invalid (exit 3)."},
      {"ConfigError", kExitConfigError, nullptr,
       "A gripper file, preset, hand frame or option is unknown or invalid (exit 4)."},
      {"NoGraspError", kExitNoGrasp, nullptr, "No feasible grasp where one is needed (exit 5)."},
      {"WorkLimitError", kExitWorkLimit, nullptr,
       "A bound on the work (surfaces, postures) was hit (exit 6)."},
  };
  static std::map<int, py::handle> classes;
  for (const Kind& k : kinds) {
    py::tuple bases =
        k.extra_base ? py::make_tuple(base, py::handle(k.extra_base)) : py::make_tuple(base);
    py::handle cls = PyErr_NewExceptionWithDoc((std::string("quadgrasp.") + k.name).c_str(), k.doc,
                                               bases.ptr(), nullptr);
    py::setattr(cls, "exit_status", py::int_(k.status));
    m.attr(k.name) = cls;
    classes[k.status] = cls;
  }
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](int status, const char* what) { PyErr_SetString(classes[status].ptr(), what); };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const InputError& e) {
      raise(kExitInputError, e.what());
    } catch (const ConfigError& e) {
      raise(kExitConfigError, e.what());
    } catch (const UsageError& e) {
      raise(kExitUsage, e.what());
    } catch (const NoGraspError& e) {
      raise(kExitNoGrasp, e.what());
    } catch (const WorkLimitError& e) {
      raise(kExitWorkLimit, e.what());
    } catch (const std::invalid_argument& e) {
      raise(kExitUsage, e.what());
    } catch (const std::exception& e) {
      raise(kExitInternalError, e.what());
    }
  });
}

void bind_mesh(py::module_& m) {
  py::class_<MeshObject, std::shared_ptr<MeshObject>>(
      m, "Mesh",
      "A cleaned triangle mesh in metres (object frame) with its topology and mass "
      "properties, computed once.\n\n"
      "Mesh(vertices, faces, density=1000.0, name='<array>'): from an (N, 3) float array of "
      "metres and an (M, 3) integer array of vertex indices (counter-clockwise seen from "
      "outside); welded, cleaned and oriented like a loaded file. Raises InputError for "
      "indices out of range or non-finite coordinates, UsageError for wrong shapes.")
      .def(
          py::init([](const py::array_t<double, py::array::c_style | py::array::forcecast>& v,
                      const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& f,
                      double density,
                      const std::string& name) { return from_arrays(v, f, density, name); }),
          py::arg("vertices"), py::arg("faces"), py::arg("density") = kDefaultDensity,
          py::arg("name") = "<array>")
      .def_property_readonly(
          "vertices", [](const MeshObject& o) { return points_array(o.loaded.mesh.vertices); },
          "(N, 3) float64 array, metres, object frame (a copy).")
      .def_property_readonly(
          "faces", [](const MeshObject& o) { return faces_array(o.loaded.mesh.faces); },
          "(M, 3) int32 array of vertex indices (a copy).")
      .def_property_readonly(
          "file", [](const MeshObject& o) { return o.report.load.file; },
          "The source path or name.")
      .def_property_readonly(
          "warnings", [](const MeshObject& o) { return o.report.warnings; },
          "What the CLI prints as `quadgrasp: warning: ...`.")
      .def(
          "info", [](const MeshObject& o) { return to_python(to_json(o.report)); },
          "The check report as a dict: exactly `quadgrasp info --json` (SI units; `file_unit` "
          "is the file's unit, every number is in metres).")
      .def("__repr__", [](const MeshObject& o) {
        return "<quadgrasp.Mesh '" + o.report.load.file +
               "': " + std::to_string(o.report.vertices) + " vertices, " +
               std::to_string(o.report.faces) + " faces>";
      });
  m.def(
      "load_mesh",
      [](const std::string& path, const std::optional<std::string>& unit, double scale,
         double density, long max_faces) { return load(path, unit, scale, density, max_faces); },
      py::arg("path"), py::arg("unit") = py::none(), py::arg("scale") = 1.0,
      py::arg("density") = kDefaultDensity, py::arg("max_faces") = kDefaultMaxFaces,
      "Reads a mesh file (any format Assimp reads) into a Mesh, like the CLI's MESH "
      "argument.\n\nunit: 'm', 'cm', 'mm' or 'in'; None: metres, warning (Mesh.warnings) "
      "when the size is implausible (the CLI without --unit). scale: an extra factor. "
      "density: kg/m^3 for the mass properties. max_faces: refuse bigger files (0: no "
      "limit). Raises InputError (the CLI's exit 3) with the CLI's message.");

  py::class_<Surface>(m, "Surface",
                      "One surface of the piecewise quadric approximation (object frame, "
                      "metres).")
      .def_readonly("id", &Surface::id)
      .def_property_readonly(
          "type", [](const Surface& s) { return to_string(s.type); },
          "'plane', 'ellipsoid', 'elliptic_cylinder', 'hyperboloid_one_sheet', ...")
      .def_property_readonly(
          "faces",
          [](const Surface& s) {
            return py::array_t<std::int32_t>(s.faces.size(), s.faces.data());
          },
          "Indices into Mesh.faces, ascending.")
      .def_readonly("area", &Surface::area, "m^2")
      .def_readonly("rms_error", &Surface::rms_error, "m, the faces' RMS distance to the fit")
      .def_readonly("center", &Surface::center, "(3,) m: canonical frame origin")
      .def_readonly("rotation", &Surface::rotation, "(3, 3): canonical axes as columns")
      .def_property_readonly("radii", &Surface::radii, "(3,) m, semi-axes (inf where flat)")
      .def_property_readonly("axis", &Surface::axis,
                             "(3,) unit: cylinder / hyperboloid axis (a plane: its normal)")
      .def_property_readonly(
          "normal",
          [](const Surface& s) -> std::optional<Eigen::Vector3d> {
            if (!s.is_plane_fit()) return std::nullopt;
            return s.plane().normal;
          },
          "(3,) unit: a plane's outward normal; None for a quadric")
      .def_property_readonly("convex", &Surface::convex,
                             "the object lies inside the surface over the patch")
      .def_readonly("neighbors", &Surface::neighbors)
      .def("__repr__", [](const Surface& s) {
        return "<quadgrasp.Surface " + std::to_string(s.id) + " " + to_string(s.type) + ", " +
               std::to_string(s.faces.size()) + " faces>";
      });
  m.def(
      "segment",
      [](const MeshObject& mesh, double tolerance) {
        if (!(tolerance > 0.0)) throw UsageError("tolerance must be positive (metres)");
        SegmentationOptions options;
        options.tolerance = tolerance;
        py::gil_scoped_release release;
        return segment(mesh.model->mesh(), mesh.model->topology, options).surfaces;
      },
      py::arg("mesh"), py::arg("tolerance") = kDefaultSegmentationTolerance,
      "Piecewise quadric approximation (`quadgrasp segment`): a list of Surface. tolerance: "
      "m, the RMS distance of a surface's faces to its fit.");
}

}  // namespace quadgrasp::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "quadgrasp: grasp planning for two-finger grippers with soft pads (C++ core).";
  quadgrasp::python::bind_errors(m);
  quadgrasp::python::bind_mesh(m);
  quadgrasp::python::bind_plan(m);
}
