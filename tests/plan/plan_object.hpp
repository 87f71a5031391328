// An object as plan_grasps takes it: mesh, topology and mass properties (the plan tests').
#pragma once

#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/topology.hpp"

namespace quadgrasp::testing {

struct Object {
  TriangleMesh mesh;
  Topology topology;
  MassProperties mass;
};

inline Object make_object(const TriangleMesh& mesh) {
  Object o{mesh, compute_topology(mesh), {}};
  o.mass = compute_mass_properties(o.mesh, o.topology);
  return o;
}

}  // namespace quadgrasp::testing
