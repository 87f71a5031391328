// Wall time of each stage function of segment() for docs/profile.md: the face moments
// (fit_frame + face_plane_moments), the clustering (cluster_faces) and the description of the
// clusters cut at the tolerance (describe_clusters), each the minimum over the runs (the
// machine is shared: the minimum is the least disturbed run), and segment() as a whole.
//   quadgrasp_segmentation_stages RUNS MESH...   (a Markdown table on stdout)
// The internal stage functions (src/segmentation/cluster.hpp) are called as segment() calls
// them, with the default options.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/segment.hpp"
#include "segmentation/cluster.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double milliseconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RUNS MESH...\n", argv[0]);
    return 2;
  }
  const int runs = std::max(1, std::stoi(argv[1]));
  std::printf(
      "| mesh | faces | face moments (ms) | clustering (ms) | describe (ms) | segment() (ms) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int i = 2; i < argc; ++i) {
    const quadgrasp::TriangleMesh mesh = quadgrasp::load_mesh(argv[i]).mesh;
    const quadgrasp::Topology topology = quadgrasp::compute_topology(mesh);
    const quadgrasp::SegmentationOptions options;
    constexpr double kNone = std::numeric_limits<double>::infinity();
    double moments = kNone, clustering = kNone, describe = kNone, whole = kNone;
    for (int run = 0; run < runs; ++run) {
      const Clock::time_point t0 = Clock::now();
      const quadgrasp::segmentation::FitFrame frame = quadgrasp::segmentation::fit_frame(mesh);
      quadgrasp::segmentation::PlaneMomentArray faces =
          quadgrasp::segmentation::face_plane_moments(mesh, frame);
      const Clock::time_point t1 = Clock::now();
      quadgrasp::MergeTree tree =
          quadgrasp::segmentation::cluster_faces(mesh, std::move(faces), topology, frame, options);
      const Clock::time_point t2 = Clock::now();
      const int merges = quadgrasp::merges_within(tree, options.tolerance);
      const quadgrasp::Segmentation cut = quadgrasp::segmentation::describe_clusters(
          mesh, topology, frame, std::move(tree), merges, options);
      const Clock::time_point t3 = Clock::now();
      const quadgrasp::Segmentation all = quadgrasp::segment(mesh, topology, options);
      const Clock::time_point t4 = Clock::now();
      if (cut.surfaces.size() != all.surfaces.size()) {
        std::fprintf(stderr, "%s: the stages disagree with segment()\n", argv[i]);
        return 1;
      }
      moments = std::min(moments, milliseconds(t0, t1));
      clustering = std::min(clustering, milliseconds(t1, t2));
      describe = std::min(describe, milliseconds(t2, t3));
      whole = std::min(whole, milliseconds(t3, t4));
    }
    std::printf("| %s | %d | %.2f | %.2f | %.2f | %.2f |\n", argv[i], mesh.face_count(), moments,
                clustering, describe, whole);
  }
  return 0;
}
