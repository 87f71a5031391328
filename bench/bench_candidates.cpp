// Candidates + screening benchmarks: generating and screening all postures of one pair
// (collision model built once per object, outside the timed loop, as the pipeline does).
#include <benchmark/benchmark.h>

#include "../tests/candidates/hand_surfaces.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/screening/screen.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace {

using namespace quadgrasp;

// The 50 x 30 x 90 mm box; state.range(0) = subdivisions per face side.
void BM_PlanePlanePair(benchmark::State& state) {
  const TriangleMesh box = make_box(Eigen::Vector3d(0.05, 0.03, 0.09), int(state.range(0)));
  const std::vector<Surface> s = quadgrasp::testing::box_surfaces(box);
  const CollisionModel object = build_collision_model(box);
  const Gripper franka = load_gripper("franka");
  for (auto _ : state) {
    // The 30 mm pair: every posture passes the opening test and reaches the collision test.
    std::vector<Candidate> c =
        screen_candidates(plane_plane_candidates(box, s[2], s[3]), object, franka, {}, s);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["faces"] = box.face_count();
  state.SetItemsProcessed(state.iterations() * kPlanePlanePostures);
}
BENCHMARK(BM_PlanePlanePair)->Arg(4)->Arg(32)->Unit(benchmark::kMicrosecond);

void BM_EllipsoidPlanePair(benchmark::State& state) {
  const Eigen::Vector3d radii(0.04, 0.03, 0.025);
  const TriangleMesh mesh =
      make_half_ellipsoid(radii, int(state.range(0)), int(state.range(0)) / 4);
  const std::vector<Surface> s = quadgrasp::testing::half_ellipsoid_surfaces(mesh, radii);
  const CollisionModel object = build_collision_model(mesh);
  const Gripper franka = load_gripper("franka");
  for (auto _ : state) {
    std::vector<Candidate> c =
        screen_candidates(quadric_plane_candidates(mesh, s[0], s[1]), object, franka, {}, s);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["faces"] = mesh.face_count();
  state.SetItemsProcessed(state.iterations() * kEllipsoidPlanePostures);
}
BENCHMARK(BM_EllipsoidPlanePair)->Arg(48)->Arg(192)->Unit(benchmark::kMicrosecond);

void BM_CylinderPlanePair(benchmark::State& state) {
  const TriangleMesh mesh = make_half_cylinder(0.03, 0.08, 64, 16);
  const std::vector<Surface> s = quadgrasp::testing::half_cylinder_surfaces(mesh, 0.03);
  const CollisionModel object = build_collision_model(mesh);
  const Gripper franka = load_gripper("franka");
  for (auto _ : state) {
    std::vector<Candidate> c =
        screen_candidates(quadric_plane_candidates(mesh, s[0], s[3]), object, franka, {}, s);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["faces"] = mesh.face_count();
  state.SetItemsProcessed(state.iterations() * kCylinderPlanePostures);
}
BENCHMARK(BM_CylinderPlanePair)->Unit(benchmark::kMicrosecond);

void BM_BuildCollisionModel(benchmark::State& state) {
  const TriangleMesh mesh = make_ellipsoid(Eigen::Vector3d(0.04, 0.03, 0.02), 128, 64);
  for (auto _ : state) {
    const CollisionModel object = build_collision_model(mesh);
    benchmark::DoNotOptimize(&object);
  }
  state.counters["faces"] = mesh.face_count();
}
BENCHMARK(BM_BuildCollisionModel)->Unit(benchmark::kMillisecond);

// The whole stage on a real scan (YCB soup can, 16k faces), segmentation done once outside
// the loop: BVH build + all pairs and single surfaces + screening.
void BM_SoupCanAllCandidates(benchmark::State& state) {
  const LoadedMesh can =
      load_mesh(std::string(QUADGRASP_TEST_DATA_DIR) + "/ycb/005_tomato_soup_can.stl");
  const Segmentation seg = segment(can.mesh, compute_topology(can.mesh));
  const Gripper franka = load_gripper("franka");
  size_t count = 0;
  for (auto _ : state) {
    std::vector<Candidate> c = plan_candidates(can.mesh, seg.surfaces, franka);
    count = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["faces"] = can.mesh.face_count();
  state.counters["candidates"] = double(count);
}
BENCHMARK(BM_SoupCanAllCandidates)->Unit(benchmark::kMillisecond);

}  // namespace
