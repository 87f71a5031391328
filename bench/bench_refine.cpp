// The orthogonal-distance refinement of one reported surface (segmentation/refine.hpp): vertex
// samples plus Levenberg-Marquardt from the algebraic fit, as describe runs it once per
// ellipsoid or cylinder. The tennis ball is one ellipsoid of all its 16k faces; the soup can's
// side a cylinder of 10.5k.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/refine.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace {

using namespace quadgrasp;
using namespace quadgrasp::segmentation;

const std::string kSoupCan = std::string(QUADGRASP_TEST_DATA_DIR) + "/ycb/005_tomato_soup_can.stl";
const std::string kTennisBall =
    std::string(QUADGRASP_SHARED_MESH_DIR) + "/ycb/056_tennis_ball/nontextured.stl";

void run_refinement(benchmark::State& state, const std::string& path) {
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("absent: " + path).c_str());
    return;
  }
  const LoadedMesh loaded = load_mesh(path);
  SegmentationOptions algebraic;
  algebraic.refinement_iterations = 0;
  const Segmentation s = segment(loaded.mesh, compute_topology(loaded.mesh), algebraic);
  const Surface& surface = s.surfaces.front();
  CanonicalShape initial;
  initial.cylinder = surface.type == SurfaceType::kEllipticCylinder;
  initial.center = surface.center;
  initial.rotation = surface.rotation;
  initial.radii = surface.radii();
  if (initial.cylinder) initial.radii[2] = 1.0;
  std::vector<int> slot_of_vertex(static_cast<size_t>(loaded.mesh.vertex_count()), -1);
  for (auto _ : state) {
    const WeightedPoints samples = vertex_samples(loaded.mesh, surface.faces, slot_of_vertex);
    const Refinement r = refine_shape(samples, initial);
    benchmark::DoNotOptimize(r.rms_after);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(surface.faces.size()));
  state.counters["faces"] = static_cast<double>(surface.faces.size());
}

void BM_RefineTennisBall16k(benchmark::State& state) { run_refinement(state, kTennisBall); }
BENCHMARK(BM_RefineTennisBall16k)->Unit(benchmark::kMillisecond);

void BM_RefineSoupCanSide(benchmark::State& state) { run_refinement(state, kSoupCan); }
BENCHMARK(BM_RefineSoupCanSide)->Unit(benchmark::kMillisecond);

}  // namespace
