// Measures convex decompositions of meshes for docs/validation.md: for each mesh and each
// candidate (the single convex hull MuJoCo 2.2.2 makes of a mesh, V-HACD at the coarse and
// refined settings, and a cheaper one), the part count, the CPU time (one thread), the parts'
// volume over the mesh's and the distance between mesh and the parts' union at the mesh's vertices
// (all of them, and within 10 mm of the planned top-5 grasps' contacts).
//   quadgrasp_decomposition_report MESH...   (a Markdown table on stdout)
// QUADGRASP_REPORT_SKIP_REFINED=1 leaves out the refined level (the slowest);
// QUADGRASP_REPORT_COARSE_ONLY=1 measures only the coarse level (the base of the parts built
// around the grasps). A second table: for each top grasp, the parts built around it seen
// from the palm (local_parts.hpp's palm_clearance).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/simulation/concavity.hpp"
#include "quadgrasp/simulation/decomposition.hpp"
#include "quadgrasp/simulation/from_plan.hpp"
#include "quadgrasp/simulation/local_parts.hpp"
#include "quadgrasp/simulation/validate.hpp"

using namespace quadgrasp;

namespace {

constexpr double kContactRadius = 0.010;  // m, "within 10 mm of each contact"
constexpr int kTopGrasps = 5;
constexpr double kPalmRaySpacing = 0.002;  // m, rays from the palm's front face
// A recursion depth whose 2^6 = 64 leaves still exceed the 32 parts the merge keeps.
constexpr int kShallowDepth = 6;

// The single hull as a one-part decomposition (its planes from Qhull).
ConvexDecomposition hull_as_parts(const ConvexityAnalysis& hull) {
  ConvexDecomposition d;
  ConvexPart part;
  part.planes = hull.hull_planes;
  part.volume = hull.hull_volume;
  d.parts.push_back(part);
  d.parts_volume = hull.hull_volume;
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  std::printf(
      "| object | candidate | parts | time s | parts/mesh volume | max mm | mean mm | "
      "max within 10 mm of contacts, mm |\n|---|---|---|---|---|---|---|---|\n");
  const Gripper franka = load_gripper("franka");
  std::ostringstream palm;  // the palm table, printed after the decomposition table
  palm << "\n| object | base | rank | palm-mesh gap mm | palm-parts gap mm | parts stand out "
          "toward the palm, max mm | palm gap to parts standing out > 1.5 mm, mm |\n"
          "|---|---|---|---|---|---|---|\n";
  for (int i = 1; i < argc; ++i) {
    const std::string path = argv[i];
    const TriangleMesh mesh = load_mesh(path).mesh;
    const Topology topology = compute_topology(mesh);
    const MassProperties mass = compute_mass_properties(mesh, topology);
    std::vector<Eigen::Vector3d> contacts;
    const Plan plan = plan_grasps(mesh, topology, mass, franka);
    const std::vector<GraspPose> poses = grasp_poses(plan, kTopGrasps);
    const MeshBvh bvh = build_mesh_bvh(mesh);
    const ValidationSettings defaults;
    for (const PlannedGrasp& g : plan.grasps) {
      if (!g.candidate.feasible() || !g.rating) continue;
      for (const RatedContact& c : g.rating->contacts) contacts.push_back(c.position);
      if (contacts.size() >= 2 * kTopGrasps) break;
    }
    std::string name = path.substr(0, path.find_last_of('/'));
    name = name.substr(name.find_last_of('/') + 1);
    auto row = [&](const std::string& candidate, const ConvexDecomposition& d, double seconds) {
      const PartDistances all = mesh_part_distances(mesh, d);
      double near = 0.0;
      for (const Eigen::Vector3d& c : contacts)
        near = std::max(near, mesh_part_distances(mesh, d, c, kContactRadius).max);
      std::printf("| %s | %s | %zu | %.2f | %.3f | %.1f | %.2f | %.1f |\n", name.c_str(),
                  candidate.c_str(), d.parts.size(), seconds, d.parts_volume / mass.volume,
                  1e3 * all.max, 1e3 * all.mean, 1e3 * near);
      std::fflush(stdout);
    };
    // CPU time of this single-threaded process: the machine is shared, wall time is not ours.
    auto cpu_seconds = [](std::clock_t since) {
      return static_cast<double>(std::clock() - since) / CLOCKS_PER_SEC;
    };
    std::clock_t start = std::clock();
    const ConvexityAnalysis hull = analyse_convexity(mesh, mass.volume);
    row("convex hull (Qhull)", hull_as_parts(hull), cpu_seconds(start));
    // V-HACD's defaults but for parts and voxels (depth 10) at 16/50k and 32/50k, the last
    // round's coarse level (32/100k, depth 10), 100k voxels at depth 6 and the coarse level
    // now (32/50k, depth 6).
    DecompositionSettings cheap;
    cheap.max_parts = 16;
    cheap.resolution = 50000;
    DecompositionSettings fewer_voxels;
    fewer_voxels.resolution = 50000;
    DecompositionSettings shallow = coarse_decomposition();
    shallow.resolution = DecompositionSettings{}.resolution;
    for (const DecompositionSettings& settings :
         {cheap, fewer_voxels, DecompositionSettings{}, shallow, coarse_decomposition(),
          refined_decomposition()}) {
      if (argc > 1 && std::getenv("QUADGRASP_REPORT_SKIP_REFINED") &&
          settings.resolution == refined_decomposition().resolution)
        continue;
      if (std::getenv("QUADGRASP_REPORT_COARSE_ONLY") &&
          settings_hash(settings) != settings_hash(coarse_decomposition()))
        continue;
      start = std::clock();
      const ConvexDecomposition d = decompose_convex(mesh, settings);
      const double seconds = cpu_seconds(start);
      row("V-HACD (" + std::to_string(settings.max_parts) + " parts, " +
              std::to_string(settings.resolution / 1000) + "k voxels, depth " +
              std::to_string(settings.max_recursion_depth) + ")",
          d, seconds);
      // The parts built around each top grasp on this base, seen from the palm.
      LocalPartsSettings local;
      local.tolerance = defaults.part_tolerance;
      local.contact_depth = defaults.width_tolerance;
      local.footprint_margin = held_displacement(franka, defaults);
      for (const GraspPose& pose : poses) {
        const double opening = std::clamp(pose.width + 2.0 * defaults.pregrasp_clearance,
                                          franka.min_width, franka.max_width);
        const LocalParts parts =
            grasp_local_parts(bvh, d, franka, pose.tcp, opening, pose.width, local);
        const PalmClearance c = palm_clearance(bvh, parts.parts, franka, pose.tcp, kPalmRaySpacing,
                                               defaults.part_tolerance);
        char line[256];
        std::snprintf(line, sizeof(line),
                      "| %s | %d parts, %dk, depth %d | %d | %.1f | %.1f | %.1f | %.1f |\n",
                      name.c_str(), settings.max_parts, settings.resolution / 1000,
                      settings.max_recursion_depth, pose.rank, 1e3 * c.mesh, 1e3 * c.parts,
                      1e3 * c.stand_out, 1e3 * c.standing_out_gap);
        palm << line;
      }
    }
  }
  std::cout << palm.str();
  return 0;
}
