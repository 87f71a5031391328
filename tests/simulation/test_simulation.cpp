// Physics validation: close, lift and shake in MuJoCo on analytic objects and a YCB scan.
#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/validation_json.hpp"
#include "quadgrasp/simulation/decomposition.hpp"
#include "quadgrasp/simulation/validate.hpp"
#include "test_support.hpp"

using namespace quadgrasp;

namespace {

// One decomposition per mesh for the whole suite (ctest runs each test in its own process).
std::shared_ptr<DecompositionCache> suite_cache() {
  static const auto cache = std::make_shared<DecompositionCache>(
      (std::filesystem::temp_directory_path() / "quadgrasp-test-decompositions").string());
  return cache;
}

// A top-down grasp: approach -Z (TCP z), closing along X, TCP at `position`.
GraspPose top_down(const Eigen::Vector3d& position, double width, int rank = 1) {
  GraspPose g;
  g.rank = rank;
  g.tcp.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  g.tcp.translation() = position;
  g.width = width;
  return g;
}

struct Object {
  TriangleMesh mesh;
  MassProperties mass;
};

Object solid(TriangleMesh mesh) {
  const Topology topology = compute_topology(mesh);
  MassProperties mass = compute_mass_properties(mesh, topology, kDefaultDensity);
  return {std::move(mesh), mass};
}

// A 5 x 5 x 10 cm box (250 g at 1000 kg/m^3) standing on z = -0.05 .. 0.05; the pads of a
// top-down grasp at z = 0.03 cover z 0.02 .. 0.04, the palm stays 2 cm above the top.
const Eigen::Vector3d kBoxSize(0.05, 0.05, 0.1);
const Eigen::Vector3d kBoxGraspPoint(0.0, 0.0, 0.03);

ValidationSettings with_force(double newtons) {
  ValidationSettings s;
  s.grip_force = newtons;
  return s;
}

}  // namespace

TEST(Simulation, CentredBoxGraspHoldsInEveryDirection) {
  const Object box = solid(make_box(kBoxSize, 2));
  const ValidationScene scene =
      build_validation_scene(box.mesh, box.mass, Gripper{}, with_force(20.0));
  EXPECT_FALSE(scene.convexity().concave);
  EXPECT_NEAR(scene.convexity().volume_ratio, 1.0, 1e-9);  // a box is its own hull
  SimulationState state(scene);
  const GraspPose grasp = top_down(kBoxGraspPoint, kBoxSize.x());
  for (const Eigen::Vector3d& g : gravity_directions(grasp.tcp, 6)) {
    const DirectionResult r = simulate_grasp(scene, state, grasp, g);
    SCOPED_TRACE("gravity " + std::to_string(g.x()) + " " + std::to_string(g.y()) + " " +
                 std::to_string(g.z()));
    EXPECT_EQ(r.result, ValidationOutcome::kHeld) << r.reason;
    // Soft pads squeeze in by a fraction of a millimetre at 20 N.
    ASSERT_TRUE(r.closed_width.has_value());
    EXPECT_NEAR(*r.closed_width, kBoxSize.x(), 0.001);
    EXPECT_LT(r.displacement, 0.005);
    EXPECT_LT(r.rotation, 5.0 / kDegreesPerRadian);
    EXPECT_NEAR(r.simulated_time, 2.7, 0.01);  // the whole test ran
  }
}

TEST(Simulation, GripForceFarBelowFrictionNeedDrops) {
  // Holding 0.25 kg with two pads at mu = 0.5 needs N >= m g / (2 mu) = 2.45 N: 0.5 N drops.
  const Object box = solid(make_box(kBoxSize, 2));
  const ValidationScene scene =
      build_validation_scene(box.mesh, box.mass, Gripper{}, with_force(0.5));
  SimulationState state(scene);
  const GraspPose grasp = top_down(kBoxGraspPoint, kBoxSize.x());
  const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
  EXPECT_EQ(r.result, ValidationOutcome::kDropped) << r.reason;
  EXPECT_GT(r.displacement, held_displacement(Gripper{}, ValidationSettings{}));
  // It closed properly first: the failure is the grip, not the shape.
  ASSERT_TRUE(r.closed_width.has_value());
  EXPECT_NEAR(*r.closed_width, kBoxSize.x(), 0.001);
}

TEST(Simulation, TugTestPassesTheCentredBoxAt20NAndFailsItAtHalfANewton) {
  // Tugs of 1 x the weight (2.45 N) on top of it: at 20 N per pad the friction limit,
  // 2 mu N = 20 N, is far above 2 m g; at 0.5 N (0.5 N of friction) the box drops.
  const Object box = solid(make_box(kBoxSize, 2));
  const GraspPose grasp = top_down(kBoxGraspPoint, kBoxSize.x());
  ValidationSettings strong = with_force(20.0), weak = with_force(0.5);
  strong.protocol = weak.protocol = ValidationProtocol::kTug;
  const ValidationScene held_scene = build_validation_scene(box.mesh, box.mass, Gripper{}, strong);
  const ValidationScene weak_scene = build_validation_scene(box.mesh, box.mass, Gripper{}, weak);
  const std::vector<GraspValidation> held = validate_grasps(held_scene, {grasp}, 1);
  const std::vector<GraspValidation> dropped = validate_grasps(weak_scene, {grasp}, 1);
  ASSERT_EQ(held[0].directions.size(), 1u);
  const DirectionResult& h = held[0].directions[0];
  EXPECT_EQ(h.protocol, ValidationProtocol::kTug);
  EXPECT_EQ(h.result, ValidationOutcome::kHeld) << h.reason;
  // close 0.3 + weight 0.1 + lift 0.5 + hold 1 + five tugs of 0.5 s
  EXPECT_NEAR(h.simulated_time, 4.4, 0.01);
  EXPECT_LT(h.displacement, 0.005);
  EXPECT_EQ(held[0].tug_held_fraction, 1.0);
  EXPECT_EQ(dropped[0].directions[0].result, ValidationOutcome::kDropped)
      << dropped[0].directions[0].reason;
  EXPECT_EQ(dropped[0].tug_held_fraction, 0.0);
}

TEST(Simulation, BothProtocolsRunShakeThenTugPerDirection) {
  const Object box = solid(make_box(kBoxSize, 2));
  ValidationSettings s = with_force(20.0);
  s.protocol = ValidationProtocol::kBoth;
  const ValidationScene scene = build_validation_scene(box.mesh, box.mass, Gripper{}, s);
  const std::vector<GraspValidation> v =
      validate_grasps(scene, {top_down(kBoxGraspPoint, kBoxSize.x())}, 2);
  ASSERT_EQ(v[0].directions.size(), 4u);
  EXPECT_EQ(v[0].directions[0].protocol, ValidationProtocol::kShake);
  EXPECT_EQ(v[0].directions[1].protocol, ValidationProtocol::kTug);
  EXPECT_EQ(v[0].shake_held_fraction, 1.0);
  EXPECT_EQ(v[0].tug_held_fraction, 1.0);
  EXPECT_EQ(parse_protocol("both"), ValidationProtocol::kBoth);
  EXPECT_THROW(parse_protocol("wiggle"), ConfigError);
}

TEST(Simulation, ContactWidthDoesNotDependOnPadIndentation) {
  // At 20 N the pads sink deeper than at 4 N; the contact width (gap + indentation) is the
  // box's width either way, within 0.2 mm, so the width check cannot flip on indentation.
  const Object box = solid(make_box(kBoxSize, 2));
  const GraspPose grasp = top_down(kBoxGraspPoint, kBoxSize.x());
  double gap[2] = {0, 0};
  int i = 0;
  for (double force : {4.0, 20.0}) {
    const ValidationScene scene =
        build_validation_scene(box.mesh, box.mass, Gripper{}, with_force(force));
    SimulationState state(scene);
    const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
    ASSERT_TRUE(r.contact_width.has_value()) << r.reason;
    EXPECT_NEAR(*r.contact_width, kBoxSize.x(), 0.0002);
    gap[i++] = *r.closed_width;
  }
  EXPECT_LT(gap[1], gap[0]);  // the stronger grip squeezes the pads further in
}

TEST(Simulation, HeldLimitsFollowThePadAndTheFrictionCone) {
  const Gripper g;  // 20 x 20 mm pads, mu 0.5
  EXPECT_NEAR(held_displacement(g, ValidationSettings{}), 0.005, 1e-15);
  EXPECT_NEAR(held_rotation(g, ValidationSettings{}), 0.5 * std::atan(0.5), 1e-15);  // 13.3 deg
  ValidationSettings s;
  s.max_displacement = 0.002;
  EXPECT_EQ(held_displacement(g, s), 0.002);
}

TEST(Simulation, ObjectSlidingOntoThePalmIsOnPalm) {
  // The centred grasp (pads over z 0.02 .. 0.04, the palm 2 cm above the box top) with
  // gravity pulling the box toward the palm: at 1 N (1 N of friction against a 2.45 N
  // weight) it slides 2 cm and comes to rest on the palm, both pads still on its sides.
  const Object box = solid(make_box(kBoxSize, 2));
  const ValidationScene scene =
      build_validation_scene(box.mesh, box.mass, Gripper{}, with_force(1.0));
  SimulationState state(scene);
  const GraspPose grasp = top_down(kBoxGraspPoint, kBoxSize.x());
  const DirectionResult r = simulate_grasp(scene, state, grasp, -grasp.tcp.linear().col(2));
  EXPECT_EQ(r.result, ValidationOutcome::kOnPalm) << r.reason << " " << r.displacement;
}

TEST(Simulation, PenetratingPoseIsCollision) {
  // TCP 3 cm lower: the palm's front face (4 cm behind the TCP) sinks 1 cm into the box top.
  const Object box = solid(make_box(kBoxSize, 2));
  const ValidationScene scene =
      build_validation_scene(box.mesh, box.mass, Gripper{}, with_force(20.0));
  SimulationState state(scene);
  const GraspPose grasp = top_down({0.0, 0.0, 0.0}, kBoxSize.x());
  const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
  EXPECT_EQ(r.result, ValidationOutcome::kCollision);
  EXPECT_FALSE(r.closed_width.has_value());
  EXPECT_EQ(r.simulated_time, 0.0);
}

TEST(Simulation, GraspPlannedForAnotherWidthIsShapeMismatch) {
  // Planned across the 5 cm box, run on the box scaled to 4 cm: the fingers close 1 cm further.
  const Object small = solid(scaled(make_box(kBoxSize, 2), 0.8));
  const ValidationScene scene =
      build_validation_scene(small.mesh, small.mass, Gripper{}, with_force(20.0));
  SimulationState state(scene);
  const GraspPose grasp = top_down(kBoxGraspPoint, kBoxSize.x());
  const DirectionResult r = simulate_grasp(scene, state, grasp, grasp.tcp.linear().col(2));
  EXPECT_EQ(r.result, ValidationOutcome::kShapeMismatch) << r.reason;
  ASSERT_TRUE(r.closed_width.has_value());
  EXPECT_NEAR(*r.closed_width, 0.8 * kBoxSize.x(), 0.001);
}

TEST(Simulation, SoupCanSideGraspHolds) {
  // The YCB soup can (axis z, centre of mass about (-0.0093, 0.0842, 0.0500), 68 mm wide):
  // a horizontal approach along +y at the centre of mass, closing along x.
  const LoadedMesh loaded = load_mesh(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl"));
  const Object can = solid(loaded.mesh);
  const ValidationScene scene =
      build_validation_scene(can.mesh, can.mass, Gripper{}, with_force(20.0), suite_cache());
  // The can's lids are recessed (hull 12% above the mesh): concave, so the side grasp is
  // only reported because its pads and contacts lie where hull and mesh agree.
  EXPECT_TRUE(scene.convexity().concave);
  EXPECT_NEAR(scene.convexity().volume_ratio, 1.12, 0.02);
  const BoundingBox box = bounding_box(can.mesh);
  GraspPose grasp;
  grasp.tcp.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x = X, y = -Z, z = +Y: right-handed
  ASSERT_NEAR(grasp.tcp.linear().determinant(), 1.0, 1e-12);
  grasp.tcp.translation() = can.mass.center_of_mass;
  grasp.width = box.size().x();
  const std::vector<GraspValidation> results = validate_grasps(scene, {grasp}, 6, 2);
  ASSERT_EQ(results.size(), 1u);
  for (const DirectionResult& r : results[0].directions) {
    EXPECT_EQ(r.result, ValidationOutcome::kHeld) << r.reason;
    EXPECT_LT(r.displacement, 0.005);
  }
  EXPECT_EQ(results[0].held_fraction, 1.0);
}

TEST(Simulation, SharedTennisBallGraspHolds) {
  // A second scan, from the shared corpus: the YCB tennis ball (67 mm, 156 g at 1000
  // kg/m^3), a top-down grasp through its centre of mass.
  const std::string path = quadgrasp::testing::shared_mesh("ycb/056_tennis_ball/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  const Object ball = solid(load_mesh(path).mesh);
  const ValidationScene scene =
      build_validation_scene(ball.mesh, ball.mass, Gripper{}, with_force(20.0));
  EXPECT_FALSE(scene.convexity().concave);
  const GraspPose grasp = top_down(ball.mass.center_of_mass, bounding_box(ball.mesh).size().x());
  const std::vector<GraspValidation> results = validate_grasps(scene, {grasp}, 3, 2);
  for (const DirectionResult& r : results[0].directions) {
    EXPECT_EQ(r.result, ValidationOutcome::kHeld) << r.reason;
    EXPECT_LT(r.displacement, 0.005);
  }
}

TEST(Simulation, ConcaveMugRimGraspIsJudgedOnlyWhereThePartsAreTheMesh) {
  // The mug's hull is far larger than the mug (open top, handle): it is decomposed. A
  // top-down grasp across its +x wall (9 mm) puts the inner pad inside the cavity: it is
  // simulated only where the parts lie within part_tolerance of the mesh under both pads,
  // else it is not_validated with the reason and the measured distance. Never a pass on
  // geometry that is not there.
  const LoadedMesh loaded = load_mesh(quadgrasp::testing::test_data("ycb/025_mug.obj"));
  const Object mug = solid(loaded.mesh);
  const ValidationScene scene =
      build_validation_scene(mug.mesh, mug.mass, Gripper{}, with_force(20.0), suite_cache());
  EXPECT_TRUE(scene.convexity().concave);
  EXPECT_GT(scene.convexity().volume_ratio, 1.5);
  EXPECT_GT(scene.coarse_parts(), 1);
  SimulationState state(scene);
  const GraspPose rim = top_down({0.044, 0.0173, 0.075}, 0.009);
  const DirectionResult r = simulate_grasp(scene, state, rim, rim.tcp.linear().col(2));
  if (r.result == ValidationOutcome::kNotValidated) {
    EXPECT_EQ(r.reason.rfind("concave", 0), 0u) << r.reason;
    EXPECT_NE(r.reason.find(" mm"), std::string::npos) << r.reason;
    EXPECT_TRUE(r.collision_model.empty());
  } else {
    EXPECT_LE(r.pad_part_distance, ValidationSettings{}.part_tolerance) << r.reason;
    EXPECT_FALSE(r.collision_model.empty());
  }
}

TEST(Simulation, GravityDirectionsStartApproachDownAndSpread) {
  const GraspPose grasp = top_down(kBoxGraspPoint, 0.05);
  const std::vector<Eigen::Vector3d> six = gravity_directions(grasp.tcp, 6);
  ASSERT_EQ(six.size(), 6u);
  EXPECT_NEAR((six[0] - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);  // approach is -Z
  for (size_t i = 0; i < six.size(); ++i)
    for (size_t j = i + 1; j < six.size(); ++j) EXPECT_GT((six[i] - six[j]).norm(), 1.0);
  const std::vector<Eigen::Vector3d> many = gravity_directions(grasp.tcp, 33);
  ASSERT_EQ(many.size(), 33u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t i = 1; i < many.size(); ++i) {
    EXPECT_NEAR(many[i].norm(), 1.0, 1e-12);
    mean += many[i] / 32.0;
  }
  EXPECT_LT(mean.norm(), 0.05);  // evenly spread: the spiral's mean is near the centre
}

TEST(Simulation, ResultsDoNotDependOnJobs) {
  const Object box = solid(make_box(kBoxSize, 2));
  const ValidationScene scene =
      build_validation_scene(box.mesh, box.mass, Gripper{}, with_force(4.0));
  // A centred and an off-centre grasp, in two directions each, on two threads: at 4 N some
  // hold and some do not.
  const std::vector<GraspPose> grasps = {top_down(kBoxGraspPoint, 0.05, 1),
                                         top_down({0.0, 0.02, 0.03}, 0.05, 2)};
  auto dump = [](const std::vector<GraspValidation>& v) {
    nlohmann::json j = nlohmann::json::array();
    for (const GraspValidation& g : v) j.push_back(to_json(g));
    return dump_json(j);
  };
  const std::vector<GraspValidation> serial = validate_grasps(scene, grasps, 2, 1);
  EXPECT_EQ(dump(serial), dump(validate_grasps(scene, grasps, 2, 2)));
  int held = 0, failed = 0;
  for (const GraspValidation& v : serial)
    for (const DirectionResult& r : v.directions)
      ++(r.result == ValidationOutcome::kHeld ? held : failed);
  EXPECT_GT(held, 0);
  EXPECT_GT(failed, 0);
}

TEST(Simulation, LightObjectsAreSimulatedAtAFinerStep) {
  // Below light_mass_per_newton x grip force (40 g at 20 N) the step shrinks as the square
  // root of the mass, so that the pads sink in as deep as into a 40 g object at the full step.
  ValidationSettings s;
  // The mass the pads move: a 10 cm rod of 100 g (I = m L^2 / 12 across it) pushed at its
  // centre moves all of it; at its end, 1 / (1/m + (L/2)^2 / I) = m / 4.
  MassProperties rod;
  rod.mass = 0.1;
  rod.inertia = Eigen::Vector3d(rod.mass * 0.01 / 12.0, rod.mass * 0.01 / 12.0, 1e-6).asDiagonal();
  Eigen::Isometry3d across = Eigen::Isometry3d::Identity();  // closing along x, the rod along z
  EXPECT_NEAR(grasp_effective_mass(rod, across, 0.0), rod.mass, 1e-12);
  across.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);
  EXPECT_NEAR(grasp_effective_mass(rod, across, 0.0), 0.25 * rod.mass, 1e-12);
  EXPECT_DOUBLE_EQ(simulation_timestep(s, 0.5, 20.0), s.timestep);
  EXPECT_DOUBLE_EQ(simulation_timestep(s, 0.04, 20.0), s.timestep);
  EXPECT_NEAR(simulation_timestep(s, 0.01, 20.0), 0.5 * s.timestep, 1e-15);
  EXPECT_NEAR(simulation_timestep(s, 0.01, 5.0), s.timestep, 1e-15);  // 10 g at 5 N: not light
  EXPECT_NEAR(simulation_timestep(s, 1e-6, 20.0), s.min_timestep_fraction * s.timestep, 1e-15);
}

TEST(Simulation, SmallLightPartHeldByTheUpperPartOfItsFacesHolds) {
  // A 10 mm cube of 10 g standing on z = 0, held as on a table: the pads (20 mm tall) reach
  // down to 2 mm above its base. At the full 1 ms step MuJoCo's contacts let the pads sink
  // into so light an object until it is pushed out of them while they close; at the step
  // simulation_timestep gives for the mass the pads move it holds in every direction.
  constexpr double kSide = 0.01, kMass = 0.01;
  TriangleMesh cube = make_box(Eigen::Vector3d::Constant(kSide), 2);
  for (Eigen::Vector3d& v : cube.vertices) v.z() += 0.5 * kSide;
  const Topology topology = compute_topology(cube);
  const MassProperties mass =
      compute_mass_properties(cube, topology, kMass / (kSide * kSide * kSide));
  ASSERT_NEAR(mass.mass, kMass, 1e-9);
  const Gripper gripper;  // 20 N, pads 20 x 20 mm
  const GraspPose grasp =
      top_down(Eigen::Vector3d(0.0, 0.0, 0.002 + 0.5 * gripper.pad_height), kSide);
  auto held = [&](const ValidationSettings& settings) {
    const ValidationScene scene = build_validation_scene(cube, mass, gripper, settings);
    SimulationState state(scene);
    int n = 0;
    double step = 0.0;
    for (const Eigen::Vector3d& g : gravity_directions(grasp.tcp, 6)) {
      const DirectionResult r = simulate_grasp(scene, state, grasp, g);
      n += r.result == ValidationOutcome::kHeld ? 1 : 0;
      step = r.timestep;
    }
    return std::pair{n, step};
  };
  const auto [fine, step] = held(ValidationSettings{});
  // The pads push 7 mm above the centre of mass (I = m a^2 / 6): they move 1 / (1/m +
  // 0.007^2 / I) = 2.5 g, simulated at 1 ms x sqrt(2.5 g / 40 g).
  const double arm = grasp.tcp.translation().z() - 0.5 * kSide;
  const double moved = 1.0 / (1.0 / kMass + arm * arm / (kMass * kSide * kSide / 6.0));
  EXPECT_NEAR(step, 1e-3 * std::sqrt(moved / (0.002 * gripper.grip_force)), 1e-9);
  EXPECT_EQ(fine, 6);
  ValidationSettings full_step;
  full_step.light_mass_per_newton = 1e-9;  // never light: the 1 ms step
  const auto [coarse, coarse_step] = held(full_step);
  EXPECT_DOUBLE_EQ(coarse_step, 1e-3);
  EXPECT_LT(coarse, 6);
}
