// Collision parts built around a grasp (local_parts.hpp) on the grooved box (analytic): the
// pieces under the pads are the box's lands and groove floors exactly, the coarse parts that
// bridge a groove are left out, and grasps across the grooves are judged.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/hash.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/simulation/concavity.hpp"
#include "quadgrasp/simulation/from_plan.hpp"
#include "quadgrasp/simulation/local_parts.hpp"
#include "quadgrasp/simulation/validate.hpp"
#include "revolved.hpp"
#include "simulation_objects.hpp"

using namespace quadgrasp;
using quadgrasp::testing::grooved_box;
using quadgrasp::testing::GroovedBox;
using quadgrasp::testing::mass_of;
using quadgrasp::testing::suite_cache;
using quadgrasp::testing::top_down;

namespace {

GroovedBox deep_grooves() {
  GroovedBox b;
  b.d = 0.008;
  b.w = 0.004;
  return b;
}

}  // namespace

TEST(LocalParts, PiecesUnderThePadsAreTheLandsAndGrooveFloors) {
  // 3 mm grooves, 4 mm tall, centred under 20 x 20 mm pads: per side the pad (widened by the
  // 5 mm held displacement) covers the lower land, the groove floor (3 mm deeper than the
  // lands, within the 3 mm contact depth plus the 1.5 mm tolerance) and the upper land; the
  // groove's walls are parallel to the closing direction. So 3 flat pieces per side, each
  // swept 3 mm inward (the box is 50 mm thick): the pads' rays meet them exactly where they
  // meet the mesh (gap 0 to rounding), while the coarse parts that bridge the grooves are
  // left out.
  const GroovedBox b;
  const TriangleMesh mesh = grooved_box(b);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const auto base = suite_cache()->get(mesh, mesh_hash(mesh), coarse_decomposition());
  const Gripper gripper;
  const GraspPose grasp = top_down({0.0, 0.0, b.z0}, 2 * b.a);
  const double opening = grasp.width + 2 * ValidationSettings{}.pregrasp_clearance;
  LocalPartsSettings s;
  s.footprint_margin = 0.005;
  const LocalParts local =
      grasp_local_parts(bvh, *base, gripper, grasp.tcp, opening, grasp.width, s);
  EXPECT_EQ(local.pad_pieces, 6);
  EXPECT_EQ(local.base_kept + local.base_removed, static_cast<int>(base->parts.size()));
  const int pieces_from = local.base_kept;
  for (size_t i = static_cast<size_t>(pieces_from); i < local.parts.parts.size(); ++i) {
    // A land piece: 50 (y) x 78 or 18 (z) x 3 mm; a floor piece: 50 x 4 x 3 mm.
    const double v = local.parts.parts[i].volume;
    const bool land =
        std::abs(v - 0.05 * 0.078 * 0.003) < 1e-9 || std::abs(v - 0.05 * 0.018 * 0.003) < 1e-9;
    const bool floor = std::abs(v - 0.05 * 0.004 * 0.003) < 1e-9;
    EXPECT_TRUE(land || floor) << "piece " << i << " volume " << v;
  }
  const HullAgreement on_coarse =
      pad_region_on_parts(bvh, *base, gripper, grasp.tcp, opening, s.contact_depth, s.tolerance);
  EXPECT_FALSE(on_coarse.agrees);  // the voxel parts bridge the 3 mm grooves
  const HullAgreement on_local = pad_region_on_parts(bvh, local.parts, gripper, grasp.tcp, opening,
                                                     s.contact_depth, s.tolerance);
  EXPECT_TRUE(on_local.agrees) << on_local.reason;
  EXPECT_LT(on_local.worst_gap, 1e-9);
}

TEST(LocalParts, ShallowGroovesAreJudgedOnThePartsBuiltAroundTheGrasp) {
  // The grasp the coarse parts cannot judge (3 mm grooves bridged) is simulated on the local
  // parts, and a 0.24 kg box centred between 20 N pads (friction 0.5: 20 N of grip against
  // 2.4 N of weight) is held.
  const GroovedBox b;
  const TriangleMesh mesh = grooved_box(b);
  ValidationSettings settings;
  settings.grip_force = 20.0;
  const ValidationScene scene =
      build_validation_scene(mesh, mass_of(mesh), Gripper{}, settings, suite_cache());
  SimulationState state(scene);
  const GraspPose grasp = top_down({0.0, 0.0, b.z0}, 2 * b.a);
  const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
  EXPECT_EQ(r.result, ValidationOutcome::kHeld) << to_string(r.result) << ": " << r.reason;
  EXPECT_EQ(r.collision_model, "local");
  EXPECT_LE(r.pad_part_distance, settings.part_tolerance);
  EXPECT_EQ(scene.local_models(), 1);
}

TEST(LocalParts, DeepGroovesHeldAt20NAndDroppedAtHalfANewton) {
  // 8 x 8 mm grooves (hull / mesh 1.026: concave) under the pads: judged, held at 20 N;
  // at 0.5 N the grip (2 x 0.5 x 0.5 = 0.5 N of friction) cannot carry 2.2 N of weight.
  const GroovedBox b = deep_grooves();
  const TriangleMesh mesh = grooved_box(b);
  for (double force : {20.0, 0.5}) {
    ValidationSettings settings;
    settings.grip_force = force;
    const ValidationScene scene =
        build_validation_scene(mesh, mass_of(mesh), Gripper{}, settings, suite_cache());
    SimulationState state(scene);
    const GraspPose grasp = top_down({0.0, 0.0, b.z0}, 2 * b.a);
    for (ValidationProtocol protocol : {ValidationProtocol::kShake, ValidationProtocol::kTug}) {
      const DirectionResult r =
          simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2), protocol);
      EXPECT_LE(r.pad_part_distance, settings.part_tolerance) << r.reason;
      if (force > 1.0)
        EXPECT_EQ(r.result, ValidationOutcome::kHeld)
            << to_string(protocol) << " " << to_string(r.result) << ": " << r.reason;
      else
        EXPECT_TRUE(r.result == ValidationOutcome::kDropped ||
                    r.result == ValidationOutcome::kSlipped)
            << to_string(protocol) << " " << to_string(r.result) << ": " << r.reason;
    }
  }
}

TEST(LocalParts, PadsOnSlopesSteeperThanFrictionPushTheObjectOutAndItIsDropped) {
  // A square prism turned 45 degrees (a diamond of half-diagonal a in x-z, extruded along
  // y), gripped across its upper faces: their normals are 45 degrees from the closing axis,
  // beyond the friction cone (atan 0.5 = 26.6 degrees), so the pads squeeze the weightless
  // object out along -z while closing: dropped (the pads pushed it out), not a shape mismatch.
  const double a = 0.03, length = 0.04;
  TriangleMesh mesh;
  const std::vector<Eigen::Vector2d> outline = {{0, -a}, {a, 0}, {0, a}, {-a, 0}};  // ccw (x, z)
  for (double y : {-0.5 * length, 0.5 * length})
    for (const Eigen::Vector2d& p : outline) mesh.vertices.emplace_back(p.x(), y, p.y());
  mesh.faces = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    mesh.faces.emplace_back(i, 4 + j, j);
    mesh.faces.emplace_back(i, 4 + i, 4 + j);
  }
  ASSERT_NEAR(mass_of(mesh).volume, 2 * a * a * length, 1e-12);
  // The open pads (20 mm tall) clear the 45 degree faces only with more than 10 mm per side.
  ValidationSettings settings;
  settings.pregrasp_clearance = 0.015;
  const ValidationScene scene =
      build_validation_scene(mesh, mass_of(mesh), Gripper{}, settings, suite_cache());
  EXPECT_FALSE(scene.convexity().concave);
  SimulationState state(scene);
  const GraspPose grasp = top_down({0.0, 0.0, 0.5 * a}, a);  // width a at z = a / 2
  const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
  EXPECT_EQ(r.result, ValidationOutcome::kDropped) << to_string(r.result) << ": " << r.reason;
  EXPECT_NE(r.reason.find("pushed the object out"), std::string::npos) << r.reason;
  EXPECT_GT(r.displacement, ValidationSettings{}.part_tolerance);
}

TEST(LocalParts, PalmClearanceMeasuresPartsStandingOutTowardThePalm) {
  // The 50 x 50 x 100 mm box (top at z = 50 mm) gripped top-down with the TCP at z = 30 mm:
  // the palm's front face lies finger_length - pad_height / 2 = 40 mm above the TCP, at
  // z = 70 mm, 20 mm above the top. As its own hull the box stands out nowhere; a 40 x 40 mm
  // slab reaching 2 mm above the top stands out 2 mm, 18 mm from the palm, which counts as
  // standing out at a 1.5 mm tolerance and not at 2.5 mm.
  const TriangleMesh mesh = make_box({0.05, 0.05, 0.1}, 2);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const Gripper gripper;
  const GraspPose grasp = top_down({0.0, 0.0, 0.03}, 0.05);
  constexpr double kSpacing = 0.002;  // m
  ConvexDecomposition parts;
  parts.parts.push_back(*convex_part_of(mesh.vertices));
  const PalmClearance own = palm_clearance(bvh, parts, gripper, grasp.tcp, kSpacing, 0.0015);
  EXPECT_NEAR(own.mesh, 0.020, 1e-9);
  EXPECT_NEAR(own.parts, 0.020, 1e-9);
  EXPECT_NEAR(own.stand_out, 0.0, 1e-9);
  EXPECT_TRUE(std::isinf(own.standing_out_gap));
  std::vector<Eigen::Vector3d> slab;
  for (double x : {-0.02, 0.02})
    for (double y : {-0.02, 0.02})
      for (double z : {0.04, 0.052}) slab.emplace_back(x, y, z);
  parts.parts.push_back(*convex_part_of(slab));
  const PalmClearance proud = palm_clearance(bvh, parts, gripper, grasp.tcp, kSpacing, 0.0015);
  EXPECT_NEAR(proud.mesh, 0.020, 1e-9);
  EXPECT_NEAR(proud.parts, 0.018, 1e-9);
  EXPECT_NEAR(proud.stand_out, 0.002, 1e-9);
  EXPECT_NEAR(proud.standing_out_gap, 0.018, 1e-9);
  const PalmClearance loose = palm_clearance(bvh, parts, gripper, grasp.tcp, kSpacing, 0.0025);
  EXPECT_TRUE(std::isinf(loose.standing_out_gap));
}

TEST(LocalParts, BasePartsStandingOutTowardThePalmAreLeftOut) {
  // The box gripped top-down as above (palm 20 mm above its top, 60 mm wide along y; the
  // 20 mm wide fingers and their stand-out rays span y +-10 mm). A base part at y 15-24 mm
  // (beside the fingers, under the palm) inside the box under its top (z 40-49 mm) is kept;
  // one reaching 2 mm above the top (more than the 1.5 mm tolerance) would meet the palm
  // where the box is not and is left out; the pieces under the pads are built either way.
  const TriangleMesh mesh = make_box({0.05, 0.05, 0.1}, 2);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const Gripper gripper;
  const GraspPose grasp = top_down({0.0, 0.0, 0.03}, 0.05);
  const double opening = grasp.width + 2 * ValidationSettings{}.pregrasp_clearance;
  auto slab_to = [](double top) {
    std::vector<Eigen::Vector3d> slab;
    for (double x : {-0.02, 0.02})
      for (double y : {0.015, 0.024})
        for (double z : {0.04, top}) slab.emplace_back(x, y, z);
    ConvexDecomposition base;
    base.parts.push_back(*convex_part_of(slab));
    return base;
  };
  const LocalPartsSettings s;
  const LocalParts inside =
      grasp_local_parts(bvh, slab_to(0.049), gripper, grasp.tcp, opening, grasp.width, s);
  EXPECT_EQ(inside.base_kept, 1);
  EXPECT_EQ(inside.base_removed, 0);
  EXPECT_GT(inside.pad_pieces, 0);
  const LocalParts proud =
      grasp_local_parts(bvh, slab_to(0.052), gripper, grasp.tcp, opening, grasp.width, s);
  EXPECT_EQ(proud.base_kept, 0);
  EXPECT_EQ(proud.base_removed, 1);
  EXPECT_EQ(proud.pad_pieces, inside.pad_pieces);
}

TEST(LocalParts, AnOpenCupsRimGraspsAreJudged) {
  // The open cup of issue 13 (80 mm across, 2.5 mm wall) taken by its rim across the wall:
  // one pad on the convex outside, one on the concave inside. The outer patch under its pad
  // (the footprint widened by the 4.5 mm held displacement: +-15 mm across) is one convex
  // piece; swept 2.5 mm through the wall, its hull's back is the chord between its swept
  // ends, sqrt(40^2 - 15^2) - 2.5 = 34.6 mm from the axis: 2.9 mm into the cup past the
  // 37.5 mm inner wall, where the inner pad met it (3.0 mm). Split until each piece stands out by
  // at most half the part tolerance, the pieces follow the wall, so the plan's top 5 grasps
  // (all across the rim) are simulated: a verdict, with the parts within the part tolerance
  // of the mesh under both pads.
  constexpr double kRadius = 0.04, kHeight = 0.09, kWall = 0.0025, kBase = 0.004;
  constexpr double kMass = 0.2;  // kg, as the plan test's cup
  constexpr int kTop = 5;        // as the truth study (scripts/validate_dataset.py --top 5)
  const TriangleMesh cup = quadgrasp::testing::make_open_cup(kRadius, kHeight, kWall, kBase);
  const Topology topology = compute_topology(cup);
  const double volume = compute_mass_properties(cup, topology).volume;
  const MassProperties mass = compute_mass_properties(cup, topology, kMass / volume);
  const Gripper franka = load_gripper("franka");
  PlanOptions options;
  options.mass = kMass;
  const Plan plan = plan_grasps(cup, topology, mass, franka, options);
  const std::vector<GraspPose> top = grasp_poses(plan, kTop);
  ASSERT_EQ(top.size(), static_cast<size_t>(kTop));
  ValidationSettings settings;
  settings.grip_force = 20.0;
  const ValidationScene scene = build_validation_scene(cup, mass, franka, settings, suite_cache());
  ASSERT_TRUE(scene.convexity().concave);
  SimulationState state(scene);
  for (const GraspPose& grasp : top) {
    // Across the wall (the planned width is the wall plus the inner sagitta under the pad),
    // not around the whole cup.
    EXPECT_LT(grasp.width, 2 * kWall) << "rank " << grasp.rank;
    const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
    EXPECT_TRUE(r.result == ValidationOutcome::kHeld || r.result == ValidationOutcome::kSlipped ||
                r.result == ValidationOutcome::kDropped || r.result == ValidationOutcome::kOnPalm)
        << "rank " << grasp.rank << ": " << to_string(r.result) << ": " << r.reason;
    EXPECT_EQ(r.collision_model, "local") << "rank " << grasp.rank;
    EXPECT_LE(r.pad_part_distance, settings.part_tolerance) << "rank " << grasp.rank;
  }
}
