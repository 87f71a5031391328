#include "quadgrasp/model/object_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace quadgrasp {
namespace {

// The hull of the vertices, or an empty one (full_dimensional = false) when Qhull cannot
// build it: only validation needs the hull, and it reports that case itself.
HalfspaceHull vertex_hull(const TriangleMesh& mesh) {
  Eigen::MatrixXd points(3, mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i)
    points.col(i) = mesh.vertices[static_cast<size_t>(i)];
  try {
    return convex_hull(points, /*with_volume=*/true);
  } catch (const std::exception&) {
    HalfspaceHull empty;
    empty.dimension = 3;
    return empty;
  }
}

}  // namespace

double torque_scale(const TriangleMesh& mesh, const Eigen::Vector3d& center_of_mass) {
  double r = 0.0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k)
      r = std::max(r, (mesh.vertices[static_cast<size_t>(f[k])] - center_of_mass).norm());
  }
  return r;
}

Eigen::Vector3d principal_extents(const ObjectModel& object) {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  if (object.mass_properties.volume > 0.0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(object.mass_properties.inertia);
    if (solver.info() == Eigen::Success) axes = solver.eigenvectors();
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& v : object.mesh().vertices) {
    const Eigen::Vector3d q = axes.transpose() * v;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (object.mesh().vertices.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d extents = hi - lo;
  std::sort(extents.data(), extents.data() + 3);
  return extents;
}

MassProperties scaled_mass_properties(const ObjectModel& object) {
  MassProperties m = object.mass_properties;
  if (m.mass > 0.0 && object.mass != m.mass) {
    const double factor = object.mass / m.mass;
    m.inertia *= factor;
    m.mass = object.mass;
    m.density *= factor;
  }
  return m;
}

ObjectModel build_object_model(TriangleMesh mesh, const ObjectModelOptions& options) {
  Topology topology = compute_topology(mesh);
  MassProperties mass = compute_mass_properties(mesh, topology, options.density);
  return build_object_model(std::move(mesh), std::move(topology), std::move(mass), options);
}

ObjectModel build_object_model(TriangleMesh mesh, Topology topology, MassProperties mass_properties,
                               const ObjectModelOptions& options) {
  ObjectModel model;
  model.mass = options.mass.value_or(mass_properties.mass);
  model.mesh_data = std::make_shared<const TriangleMesh>(std::move(mesh));
  model.topology = std::move(topology);
  model.mass_properties = std::move(mass_properties);
  model.torque_scale = torque_scale(model.mesh(), model.center_of_mass());
  model.surface = build_mesh_bvh(model.mesh_data);
  model.collision = build_collision_model(model.surface);
  if (options.with_hull) model.hull = vertex_hull(model.mesh());
  return model;
}

}  // namespace quadgrasp
