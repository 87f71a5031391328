// Quality stage benchmarks: rating one posture (contacts + wrench space + weight checks),
// its parts, and the cached rating of postures that share contacts.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "quadgrasp/gripper/load.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/quality/mesh_contact.hpp"
#include "quadgrasp/quality/pressure.hpp"
#include "quadgrasp/quality/rating.hpp"

namespace {

using namespace quadgrasp;

Surface plane_surface(int id, const Eigen::Vector3d& normal, double offset) {
  Surface s;
  s.id = id;
  s.type = SurfaceType::kPlane;
  s.plane().normal = normal;
  s.plane().offset = offset;
  s.quadric.b = normal;
  s.quadric.c = -offset;
  return s;
}

Surface ellipsoid_surface(int id, const Eigen::Vector3d& radii) {
  Surface s;
  s.id = id;
  s.type = SurfaceType::kEllipsoid;
  s.quadric.A = radii.cwiseInverse().cwiseAbs2().asDiagonal();
  s.quadric.c = -1.0;
  QuadricPart part;
  part.coefficients = radii.cwiseInverse().cwiseAbs2();
  part.radii = radii;
  s.part = part;
  return s;
}

// A grasp across x through (0, y, z) of a 60 mm box, pads 20 x 20 mm; the TCP approaches
// along z, rotated about the closing axis by `roll`.
struct Scene {
  Gripper gripper;
  Surface left = plane_surface(0, -Eigen::Vector3d::UnitX(), 0.03);
  Surface right = plane_surface(1, Eigen::Vector3d::UnitX(), 0.03);
  Surface ellipsoid = ellipsoid_surface(2, {0.03, 0.04, 0.05});

  Eigen::Isometry3d tcp(double y, double z, double roll) const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    t.translation() = Eigen::Vector3d(0, y, z);
    return t;
  }
};

void BM_RateGraspPlanePlane(benchmark::State& state) {
  const Scene s;
  int i = 0;
  for (auto _ : state) {
    // A new offset every time: no cache anywhere.
    const double y = 0.001 * (i++ % 10);
    const std::array<GraspContact, 2> c{
        GraspContact{&s.left, {-0.03, y, 0.002}, -Eigen::Vector3d::UnitX()},
        GraspContact{&s.right, {0.03, y, 0.002}, Eigen::Vector3d::UnitX()}};
    const GraspRating r = rate_grasp(c, pad_frames(s.gripper, s.tcp(y, 0.002, 0.3), 0.06),
                                     s.gripper, Eigen::Vector3d::Zero(), 0.052, 0.1);
    benchmark::DoNotOptimize(r.epsilon);
  }
}
BENCHMARK(BM_RateGraspPlanePlane)->Unit(benchmark::kMicrosecond);

void BM_RateGraspEllipsoidPlane(benchmark::State& state) {
  const Scene s;
  for (auto _ : state) {
    const std::array<GraspContact, 2> c{
        GraspContact{&s.ellipsoid, {-0.03, 0, 0}, -Eigen::Vector3d::UnitX()},
        GraspContact{&s.right, {0.03, 0, 0}, Eigen::Vector3d::UnitX()}};
    const GraspRating r = rate_grasp(c, pad_frames(s.gripper, s.tcp(0, 0, 0.3), 0.06), s.gripper,
                                     Eigen::Vector3d::Zero(), 0.06, 0.1);
    benchmark::DoNotOptimize(r.epsilon);
  }
}
BENCHMARK(BM_RateGraspEllipsoidPlane)->Unit(benchmark::kMicrosecond);

// The 16 postures of a plane-plane pair (2 closing x 8 approach senses about 4 axes) through
// one GraspRater: 4 distinct contact pairs are rated, the rest come from the cache.
void BM_RatePlanePlanePairSixteenPostures(benchmark::State& state) {
  const Scene s;
  const std::array<GraspContact, 2> c{
      GraspContact{&s.left, {-0.03, 0, 0}, -Eigen::Vector3d::UnitX()},
      GraspContact{&s.right, {0.03, 0, 0}, Eigen::Vector3d::UnitX()}};
  for (auto _ : state) {
    GraspRater rater(s.gripper, Eigen::Vector3d::Zero(), 0.052, 0.1);
    double sum = 0.0;
    for (int axis = 0; axis < 4; ++axis)
      for (double sense : {0.0, 3.14159265358979}) {
        const auto pads = pad_frames(s.gripper, s.tcp(0, 0, 0.4 * axis + sense), 0.06);
        sum += rater.rate(c, pads).epsilon;
        sum += rater.rate({c[1], c[0]}, {pads[1], pads[0]}).epsilon;
      }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 16);
}
BENCHMARK(BM_RatePlanePlanePairSixteenPostures)->Unit(benchmark::kMicrosecond);

void BM_GraspWrenchSpaceTwoSoftContacts(benchmark::State& state) {
  const std::vector<SoftContact> c{{{-0.03, 0.004, 0.002}, {-1, 0, 0}, {0, 1, 0}, 0.5, 0.004, {}},
                                   {{0.03, 0.004, 0.002}, {1, 0, 0}, {0, 1, 0}, 0.5, 0.0035, {}}};
  for (auto _ : state) {
    const WrenchSpace ws = grasp_wrench_space(c, Eigen::Vector3d::Zero(), 0.05);
    benchmark::DoNotOptimize(ws.epsilon);
  }
}
BENCHMARK(BM_GraspWrenchSpaceTwoSoftContacts)->Unit(benchmark::kMicrosecond);

// A clipped paraboloid contact: the numerical path (indentation solve + moments).
void BM_WinklerPressureClippedNumeric(benchmark::State& state) {
  Eigen::Matrix2d h;
  h << 1 / 0.1, 0.0, 0.0, 1 / 0.2;
  const PadRectangle pad{-0.008, 0.008, -0.008, 0.008};
  for (auto _ : state) {
    const ContactPressure p =
        winkler_pressure(PressureModel::kParaboloid, h, pad, 1e6 / 0.003, 60.0);
    benchmark::DoNotOptimize(p.torsion_radius);
  }
}
BENCHMARK(BM_WinklerPressureClippedNumeric)->Unit(benchmark::kMicrosecond);

// `quadgrasp plan` on a 16k-face scan, everything included: load (parse, weld, topology,
// mass), segment, generate, screen, rate, rank (the franka preset). Arg: 0 contacts from the
// mesh under the pads (the default), 1 the paper's fitted contacts.
void plan_scan(benchmark::State& state, const std::string& file, int jobs = 1) {
  const std::string path = std::string(QUADGRASP_TEST_DATA_DIR) + "/ycb/" + file;
  const Gripper gripper = load_gripper("franka");
  PlanOptions options;
  options.jobs = jobs;
  options.screening.contacts = state.range(0) == 0 ? ContactModel::kMesh : ContactModel::kFitted;
  int feasible = 0;
  for (auto _ : state) {
    const LoadedMesh loaded = load_mesh(path);
    const Topology topology = compute_topology(loaded.mesh);
    const MeshReport report = describe_mesh(loaded, topology);
    const Plan plan = plan_grasps(loaded.mesh, topology, report.mass, gripper, options);
    feasible = plan.feasible_count();
    benchmark::DoNotOptimize(plan.grasps.data());
  }
  state.counters["feasible"] = feasible;
}

void BM_PlanSoupCan16k(benchmark::State& state) { plan_scan(state, "005_tomato_soup_can.stl"); }
BENCHMARK(BM_PlanSoupCan16k)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PlanMug16k(benchmark::State& state) { plan_scan(state, "025_mug.obj"); }
BENCHMARK(BM_PlanMug16k)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The same with `plan --jobs 2` (the same plan; real time is what threads change).
void BM_PlanMug16kTwoJobs(benchmark::State& state) { plan_scan(state, "025_mug.obj", 2); }
BENCHMARK(BM_PlanMug16kTwoJobs)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// One contact from the mesh under the pad: the gap raster (32 x 32 rays, refined around a
// small region) and the Winkler solve, on a 16k-face sphere.
void BM_MeshPressureSphere16k(benchmark::State& state) {
  const double r = 0.03;
  const TriangleMesh mesh = make_ellipsoid(Eigen::Vector3d::Constant(r), 128, 64);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  PadPlane pad;
  pad.center = Eigen::Vector3d(r, 0.0, 0.0);
  pad.closing = -Eigen::Vector3d::UnitX();
  pad.axis_u = Eigen::Vector3d::UnitY();
  pad.axis_v = -Eigen::Vector3d::UnitZ();
  for (auto _ : state) {
    const auto m = mesh_pressure(bvh, pad, 1e6 / 0.003, 20.0, 0.003, 0.003);
    benchmark::DoNotOptimize(m->pressure.torsion_radius);
  }
}
BENCHMARK(BM_MeshPressureSphere16k)->Unit(benchmark::kMicrosecond);

}  // namespace
