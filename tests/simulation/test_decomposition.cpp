// The convex decomposition the simulation collides a concave object with, and grasps judged
// on it: a box with grooves under the pads (analytic), the soup can's planned grasps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/hash.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/simulation/concavity.hpp"
#include "quadgrasp/simulation/decomposition.hpp"
#include "quadgrasp/simulation/from_plan.hpp"
#include "quadgrasp/simulation/validate.hpp"
#include "simulation_objects.hpp"
#include "test_support.hpp"

using namespace quadgrasp;
using quadgrasp::testing::grooved_box;
using quadgrasp::testing::GroovedBox;
using quadgrasp::testing::mass_of;
using quadgrasp::testing::suite_cache;
using quadgrasp::testing::top_down;

namespace {

ValidationSettings with_force(double newtons) {
  ValidationSettings s;
  s.grip_force = newtons;
  return s;
}

}  // namespace

TEST(Decomposition, GroovedBoxIsAClosedSolidOfTheAnalyticVolume) {
  const GroovedBox b;
  const TriangleMesh mesh = grooved_box(b);
  const Topology topology = compute_topology(mesh);
  EXPECT_TRUE(topology.watertight());
  EXPECT_NEAR(mass_of(mesh).volume, b.volume(), 1e-12);
}

TEST(Decomposition, PartsCoverTheGroovedBoxAndTheCacheDecomposesOnce) {
  const TriangleMesh mesh = grooved_box(GroovedBox{});
  DecompositionCache cache;
  const auto first = cache.get(mesh, mesh_hash(mesh), coarse_decomposition());
  const auto again = cache.get(mesh, mesh_hash(mesh), coarse_decomposition());
  EXPECT_EQ(first.get(), again.get());
  EXPECT_EQ(cache.decompositions(), 1);
  ASSERT_GE(first->parts.size(), 1u);
  EXPECT_LE(static_cast<int>(first->parts.size()), coarse_decomposition().max_parts);
  // The union's volume (overlaps counted twice) is at least most of the solid's and not
  // far above it; every mesh vertex lies within a few voxels (1.4 mm here) of the union.
  const double ratio = first->parts_volume / GroovedBox{}.volume();
  EXPECT_GT(ratio, 0.9);
  EXPECT_LT(ratio, 1.2);
  EXPECT_LT(mesh_part_distances(mesh, *first).max, 0.005);
}

TEST(Decomposition, GroovedBoxGraspAcrossTheGroovesIsJudged) {
  // 8 x 8 mm grooves in both x faces (hull / mesh volume 1.026: concave). The pads (20 x 20
  // mm, z 0.02 .. 0.04) press both faces across the grooves; the hull bridges them 8 mm off
  // the mesh, the parts built around the grasp do not: the grasp is simulated and judged
  // (held at 20 N: test_local_parts.cpp; docs/validation.md on why it was dropped on the
  // coarse parts alone).
  GroovedBox b;
  b.d = 0.008;
  b.w = 0.004;
  const TriangleMesh mesh = grooved_box(b);
  const ValidationScene scene =
      build_validation_scene(mesh, mass_of(mesh), Gripper{}, with_force(20.0), suite_cache());
  EXPECT_TRUE(scene.convexity().concave);
  EXPECT_NEAR(scene.convexity().volume_ratio, 2 * b.a * b.length * 2 * b.h / b.volume(), 1e-6);
  EXPECT_GT(scene.coarse_parts(), 1);
  SimulationState state(scene);
  const GraspPose grasp = top_down({0.0, 0.0, b.z0}, 2 * b.a);
  const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
  EXPECT_TRUE(r.result == ValidationOutcome::kHeld || r.result == ValidationOutcome::kSlipped ||
              r.result == ValidationOutcome::kDropped || r.result == ValidationOutcome::kOnPalm)
      << to_string(r.result) << ": " << r.reason;
  EXPECT_LE(r.pad_part_distance, ValidationSettings{}.part_tolerance);
  EXPECT_FALSE(r.collision_model.empty());
}

TEST(Decomposition, ShallowGroovesTheHullAndTheVoxelPartsBridgeAreOffByTheGrooveDepth) {
  // 3 mm deep, 4 mm tall grooves: hull / mesh 1.005 (below the concave ratio). The mesh's
  // hull bridges the grooves under the pads 2-3 mm off the mesh, and so do the coarse voxel
  // parts (1.4 mm voxels): neither is simulated there (test_local_parts.cpp: the parts built
  // around the grasp are).
  const GroovedBox b;
  const TriangleMesh mesh = grooved_box(b);
  const ValidationScene scene =
      build_validation_scene(mesh, mass_of(mesh), Gripper{}, with_force(20.0), suite_cache());
  EXPECT_FALSE(scene.convexity().concave);
  const GraspPose grasp = top_down({0.0, 0.0, b.z0}, 2 * b.a);
  const ValidationSettings s;
  const double opening = grasp.width + 2 * s.pregrasp_clearance;
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const HullAgreement hull = pad_region_on_hull(bvh, scene.convexity(), Gripper{}, grasp.tcp,
                                                opening, s.width_tolerance, s.part_tolerance);
  EXPECT_FALSE(hull.agrees);
  // The hull's face over a groove's mouth, where the pads' middle ray meets it, lies the
  // groove's half height (w) from its walls and d from its floor.
  EXPECT_NEAR(hull.worst_gap, std::min(b.d, b.w), 1e-9);
  const auto coarse = suite_cache()->get(mesh, mesh_hash(mesh), coarse_decomposition());
  const HullAgreement parts = pad_region_on_parts(bvh, *coarse, Gripper{}, grasp.tcp, opening,
                                                  s.width_tolerance, s.part_tolerance);
  EXPECT_FALSE(parts.agrees);
  EXPECT_GT(parts.worst_gap, s.part_tolerance);
}

TEST(Decomposition, SoupCansTopPlannedGraspsAreSimulatedAndHeld) {
  // The YCB soup can (tests/data): hull 12% above the mesh (recessed lids), so it is
  // decomposed. Its best three planned grasps (franka; side grasps on the cylinder, where
  // the parts follow the mesh) are simulated, and held with the approach down.
  const TriangleMesh mesh =
      load_mesh(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl")).mesh;
  const Topology topology = compute_topology(mesh);
  const MassProperties mass = mass_of(mesh);
  const Gripper franka = load_gripper("franka");
  const std::vector<GraspPose> top = grasp_poses(plan_grasps(mesh, topology, mass, franka), 3);
  ASSERT_EQ(top.size(), 3u);
  const ValidationScene scene =
      build_validation_scene(mesh, mass, franka, with_force(20.0), suite_cache());
  ASSERT_TRUE(scene.convexity().concave);
  const std::vector<GraspValidation> results = validate_grasps(scene, top, 1, 2);
  for (const GraspValidation& v : results) {
    ASSERT_EQ(v.directions.size(), 1u);
    const DirectionResult& r = v.directions[0];
    EXPECT_EQ(r.result, ValidationOutcome::kHeld)
        << r.reason << " closed " << r.closed_width.value_or(-1) << " contact "
        << r.contact_width.value_or(-1) << " rank " << v.rank << " " << r.collision_model;
    EXPECT_LE(r.pad_part_distance, ValidationSettings{}.part_tolerance);
  }
}
