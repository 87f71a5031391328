// Physics validation: close, lift and shake in MuJoCo on analytic objects and a YCB scan.
#include <gtest/gtest.h>

#include <cmath>

#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/validation_json.hpp"
#include "quadgrasp/simulation/validate.hpp"
#include "test_support.hpp"

using namespace quadgrasp;

namespace {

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
  EXPECT_GT(r.displacement, ValidationSettings{}.max_displacement);
  // It closed properly first: the failure is the grip, not the shape.
  ASSERT_TRUE(r.closed_width.has_value());
  EXPECT_NEAR(*r.closed_width, kBoxSize.x(), 0.001);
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
      build_validation_scene(can.mesh, can.mass, Gripper{}, with_force(20.0));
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

TEST(Simulation, ConcaveMugRimGraspIsNotValidated) {
  // The mug's hull is far larger than the mug (open top, handle). A top-down grasp across
  // its +x wall puts the inner pad inside the hull: MuJoCo would judge a shape that is not
  // there, so the result is not_validated, reason concave.
  const LoadedMesh loaded = load_mesh(quadgrasp::testing::test_data("ycb/025_mug.obj"));
  const Object mug = solid(loaded.mesh);
  const ValidationScene scene =
      build_validation_scene(mug.mesh, mug.mass, Gripper{}, with_force(20.0));
  EXPECT_TRUE(scene.convexity().concave);
  EXPECT_GT(scene.convexity().volume_ratio, 1.5);
  SimulationState state(scene);
  const GraspPose rim = top_down({0.044, 0.0173, 0.075}, 0.009);
  const DirectionResult r = simulate_grasp(scene, state, rim, rim.tcp.linear().col(2));
  EXPECT_EQ(r.result, ValidationOutcome::kNotValidated);
  EXPECT_EQ(r.reason.rfind("concave", 0), 0u) << r.reason;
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
