// Simulation stage benchmarks: building the MuJoCo scene of an object, and tests per second
// (one close-lift-shake test, 2.7 s simulated at 1 ms steps), one thread.
#include <benchmark/benchmark.h>

#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/simulation/from_plan.hpp"
#include "quadgrasp/simulation/validate.hpp"
#include "revolved.hpp"

namespace {

using namespace quadgrasp;

const std::string kSoupCan = std::string(QUADGRASP_TEST_DATA_DIR) + "/ycb/005_tomato_soup_can.stl";

struct Object {
  TriangleMesh mesh;
  MassProperties mass;
  GraspPose grasp;
};

// The soup can with a side grasp at its centre of mass (as in the tests).
Object soup_can() {
  Object o;
  o.mesh = load_mesh(kSoupCan).mesh;
  o.mass = compute_mass_properties(o.mesh, compute_topology(o.mesh));
  o.grasp.tcp.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  o.grasp.tcp.translation() = o.mass.center_of_mass;
  o.grasp.width = bounding_box(o.mesh).size().x();
  return o;
}

// The 5 x 5 x 10 cm box with a centred top-down grasp.
Object box() {
  Object o;
  o.mesh = make_box({0.05, 0.05, 0.1}, 2);
  o.mass = compute_mass_properties(o.mesh, compute_topology(o.mesh));
  o.grasp.tcp.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  o.grasp.tcp.translation() = Eigen::Vector3d(0, 0, 0.03);
  o.grasp.width = 0.05;
  return o;
}

void BM_BuildSceneSoupCan16k(benchmark::State& state) {
  const Object o = soup_can();
  for (auto _ : state) {
    const ValidationScene scene = build_validation_scene(o.mesh, o.mass, Gripper{}, {});
    benchmark::DoNotOptimize(scene.object_mass());
  }
}
BENCHMARK(BM_BuildSceneSoupCan16k)->Unit(benchmark::kMillisecond);

// The collision model built around one grasp of the soup can (concave, so every grasp gets
// one): the mesh's pieces under the pads, the coarse parts elsewhere, the MuJoCo compile.
// The coarse decomposition is computed once, before timing (cached per mesh).
void BM_GraspCollisionModelSoupCan16k(benchmark::State& state) {
  const Object o = soup_can();
  const auto cache = std::make_shared<DecompositionCache>();
  build_validation_scene(o.mesh, o.mass, Gripper{}, {}, cache);
  for (auto _ : state) {
    state.PauseTiming();
    const ValidationScene scene = build_validation_scene(o.mesh, o.mass, Gripper{}, {}, cache);
    state.ResumeTiming();
    build_grasp_collision_model(scene, o.grasp);
    benchmark::DoNotOptimize(scene.local_models());
  }
}
BENCHMARK(BM_GraspCollisionModelSoupCan16k)->Unit(benchmark::kMillisecond);

// The same around the open cup's top grasp (the plan's, across the 2.5 mm rim wall, Franka):
// the pieces under both pads split until they follow the wall (local_parts.hpp).
void BM_GraspCollisionModelCupRim(benchmark::State& state) {
  const TriangleMesh cup = testing::make_open_cup(0.04, 0.09, 0.0025, 0.004);
  const Topology topology = compute_topology(cup);
  const MassProperties mass = compute_mass_properties(cup, topology);
  const Gripper franka = load_gripper("franka");
  const GraspPose grasp = grasp_poses(plan_grasps(cup, topology, mass, franka), 1).at(0);
  const auto cache = std::make_shared<DecompositionCache>();
  build_validation_scene(cup, mass, franka, {}, cache);
  for (auto _ : state) {
    state.PauseTiming();
    const ValidationScene scene = build_validation_scene(cup, mass, franka, {}, cache);
    state.ResumeTiming();
    build_grasp_collision_model(scene, grasp);
    benchmark::DoNotOptimize(scene.local_models());
  }
}
BENCHMARK(BM_GraspCollisionModelCupRim)->Unit(benchmark::kMillisecond);

// The base decomposition of the soup can alone (V-HACD at coarse_decomposition(), no cache):
// the once-per-mesh part of the collision model.
void BM_BaseDecompositionSoupCan16k(benchmark::State& state) {
  const Object o = soup_can();
  for (auto _ : state) {
    const ConvexDecomposition d = decompose_convex(o.mesh, coarse_decomposition());
    benchmark::DoNotOptimize(d.parts_volume);
  }
}
BENCHMARK(BM_BaseDecompositionSoupCan16k)->Unit(benchmark::kMillisecond);

// The whole collision model of one grasp of the soup can from nothing cached: the scene (its
// base decomposition) and the parts built around the grasp.
void BM_CollisionModelUncachedSoupCan16k(benchmark::State& state) {
  const Object o = soup_can();
  for (auto _ : state) {
    const ValidationScene scene = build_validation_scene(o.mesh, o.mass, Gripper{}, {});
    build_grasp_collision_model(scene, o.grasp);
    benchmark::DoNotOptimize(scene.local_models());
  }
}
BENCHMARK(BM_CollisionModelUncachedSoupCan16k)->Unit(benchmark::kMillisecond);

void run_tests(benchmark::State& state, const Object& o) {
  const ValidationScene scene = build_validation_scene(o.mesh, o.mass, Gripper{}, {});
  SimulationState data(scene);
  const Eigen::Vector3d down = o.grasp.tcp.linear().col(2);  // approach down: held, full length
  for (auto _ : state) {
    const DirectionResult r = simulate_grasp(scene, data, o.grasp, down);
    benchmark::DoNotOptimize(r.displacement);
  }
  state.SetItemsProcessed(state.iterations());  // items/s = tests per second
}

void BM_TestSoupCan(benchmark::State& state) { run_tests(state, soup_can()); }
BENCHMARK(BM_TestSoupCan)->Unit(benchmark::kMillisecond);

void BM_TestBox(benchmark::State& state) { run_tests(state, box()); }
BENCHMARK(BM_TestBox)->Unit(benchmark::kMillisecond);

}  // namespace
