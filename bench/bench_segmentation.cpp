// Segmentation benchmarks: faces per second of segment() (clustering + surface description)
// on 16k-face YCB scans, on the 75k-face remeshed bunny (skipped when ../shared is absent),
// and on generated 100k-face meshes with scan-like vertex noise.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace {

const std::string kSoupCan = std::string(QUADGRASP_TEST_DATA_DIR) + "/ycb/005_tomato_soup_can.stl";
const std::string kBunny = std::string(QUADGRASP_SHARED_MESH_DIR) + "/cgal/bunny00.off";
const std::string kCrackerBox =
    std::string(QUADGRASP_SHARED_MESH_DIR) + "/ycb/003_cracker_box/nontextured.stl";

// Vertex noise of the generated meshes, m: about a scanner's.
constexpr double kScanNoise = 1e-4;

void run_segmentation(benchmark::State& state, const quadgrasp::TriangleMesh& mesh) {
  const quadgrasp::Topology topology = quadgrasp::compute_topology(mesh);
  for (auto _ : state) {
    const quadgrasp::Segmentation s = quadgrasp::segment(mesh, topology);
    benchmark::DoNotOptimize(s.surfaces.data());
  }
  state.SetItemsProcessed(state.iterations() * mesh.face_count());
  state.counters["faces"] = mesh.face_count();
}

void run_segmentation(benchmark::State& state, const std::string& path) {
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("absent: " + path).c_str());
    return;
  }
  run_segmentation(state, quadgrasp::load_mesh(path).mesh);
}

void BM_SegmentSoupCan16k(benchmark::State& state) { run_segmentation(state, kSoupCan); }
BENCHMARK(BM_SegmentSoupCan16k)->Unit(benchmark::kMillisecond);

void BM_SegmentCrackerBox16k(benchmark::State& state) { run_segmentation(state, kCrackerBox); }
BENCHMARK(BM_SegmentCrackerBox16k)->Unit(benchmark::kMillisecond);

void BM_SegmentBunny75k(benchmark::State& state) { run_segmentation(state, kBunny); }
BENCHMARK(BM_SegmentBunny75k)->Unit(benchmark::kMillisecond);

// One ellipsoid (semi-axes 40, 30, 50 mm) of 99,224 faces: 316 slices, 158 stacks.
void BM_SegmentNoisyEllipsoid100k(benchmark::State& state) {
  run_segmentation(state, quadgrasp::with_vertex_noise(
                              quadgrasp::make_ellipsoid({0.04, 0.03, 0.05}, 316, 158), kScanNoise));
}
BENCHMARK(BM_SegmentNoisyEllipsoid100k)->Unit(benchmark::kMillisecond);

// A 160 x 60 x 210 mm box (six planes) of 99,372 faces: 91 x 91 quads a side.
void BM_SegmentNoisyBox100k(benchmark::State& state) {
  run_segmentation(
      state, quadgrasp::with_vertex_noise(quadgrasp::make_box({0.16, 0.06, 0.21}, 91), kScanNoise));
}
BENCHMARK(BM_SegmentNoisyBox100k)->Unit(benchmark::kMillisecond);

}  // namespace
