// Contacts from the mesh under the pad: the sampled Winkler pressure against the closed
// forms on analytic meshes (within 2%), the choice between them, and a small flat tip.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "quadgrasp/candidates/pad_gap.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/quality/mesh_contact.hpp"
#include "quadgrasp/quality/pressure.hpp"

using namespace quadgrasp;

namespace {

constexpr double kAgreement = 0.02;           // mesh-sampled vs closed form, relative (issue 13)
constexpr double kStiffness = 1.0e6 / 0.003;  // K/h of the default pad, Pa/m
constexpr double kForce = 20.0;               // N

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// A 20 x 20 mm pad whose face touches the mesh at `touch`, closing along -outward.
PadPlane pad_at(const Eigen::Vector3d& touch, const Eigen::Vector3d& outward,
                const Eigen::Vector3d& u) {
  PadPlane p;
  p.center = touch;
  p.closing = -outward.normalized();
  p.axis_u = u.normalized();
  p.axis_v = p.closing.cross(p.axis_u).normalized();
  p.half_u = p.half_v = 0.01;
  return p;
}

void expect_agrees(const MeshPressure& m, const ContactPressure& closed) {
  EXPECT_LT(rel(m.pressure.delta, closed.delta), kAgreement);
  EXPECT_LT(rel(m.pressure.area, closed.area), kAgreement);
  EXPECT_LT(rel(m.pressure.torsion_radius, closed.torsion_radius), kAgreement);
}

}  // namespace

TEST(MeshContact, SphereAgreesWithParaboloid) {
  const double r = 0.03;
  const TriangleMesh mesh = make_ellipsoid(Eigen::Vector3d::Constant(r), 256, 128);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const PadPlane pad = pad_at({r, 0.0, 0.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  const auto m = mesh_pressure(bvh, pad, kStiffness, kForce, 0.01, 0.003);
  ASSERT_TRUE(m);
  const ContactPressure closed =
      winkler_pressure(PressureModel::kParaboloid, Eigen::Matrix2d::Identity() / r,
                       PadRectangle{-0.01, 0.01, -0.01, 0.01}, kStiffness, kForce);
  ASSERT_TRUE(closed.closed_form);
  expect_agrees(*m, closed);
  EXPECT_NEAR(m->center_of_pressure.y(), 0.0, 1e-4);
  EXPECT_NEAR(m->center_of_pressure.z(), 0.0, 1e-4);
  EXPECT_GT(m->normal.x(), std::cos(0.01));
  EXPECT_FALSE(m->pressure.clipped);
}

TEST(MeshContact, CylinderAgreesWithParabolicCylinder) {
  const double r = 0.025;
  const TriangleMesh mesh = make_elliptic_cylinder(r, r, 0.08, 512, 8);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  // u across the axis, v along it (z).
  const PadPlane pad = pad_at({r, 0.0, 0.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  const auto m = mesh_pressure(bvh, pad, kStiffness, kForce, 0.01, 0.003);
  ASSERT_TRUE(m);
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  h(0, 0) = 1.0 / r;
  const ContactPressure closed =
      winkler_pressure(PressureModel::kParabolicCylinder, h, PadRectangle{-0.01, 0.01, -0.01, 0.01},
                       kStiffness, kForce);
  ASSERT_TRUE(closed.closed_form);
  expect_agrees(*m, closed);
}

TEST(MeshContact, PlaneAgreesWithUniform) {
  const TriangleMesh mesh = make_box(Eigen::Vector3d(0.06, 0.06, 0.06), 6);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const PadPlane pad =
      pad_at({0.03, 0.004, -0.002}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  const auto m = mesh_pressure(bvh, pad, kStiffness, kForce, 0.01, 0.003);
  ASSERT_TRUE(m);
  const ContactPressure closed =
      winkler_pressure(PressureModel::kUniform, Eigen::Matrix2d::Zero(),
                       PadRectangle{-0.01, 0.01, -0.01, 0.01}, kStiffness, kForce);
  expect_agrees(*m, closed);
  EXPECT_NEAR(m->center_of_pressure.y(), 0.004, 1e-6);
}

TEST(MeshContact, PadOverAnEdgeCarriesTheForceOnTheHalfThatTouchesAndReachesItsSides) {
  // The pad's centre on the box's edge: half the pad on the face, the force on that half.
  const TriangleMesh mesh = make_box(Eigen::Vector3d(0.06, 0.06, 0.06), 6);
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const PadPlane pad =
      pad_at({0.03, 0.03, 0.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  const auto m = mesh_pressure(bvh, pad, kStiffness, kForce, 0.01, 0.003);
  ASSERT_TRUE(m);
  EXPECT_LT(rel(m->pressure.area, 2e-4), kAgreement);  // 10 x 20 mm
  EXPECT_LT(rel(m->pressure.delta, kForce / (kStiffness * 2e-4)), kAgreement);
  EXPECT_NEAR(m->center_of_pressure.y(), 0.025, 2e-4);
  EXPECT_LT(rel(m->pressure.torsion_radius, torsion_radius_uniform_rectangle(0.005, 0.01)),
            kAgreement);
  // The region's support: the touched points farthest along the pad's +-u and +-v, on the
  // face, within a cell of the touched half's sides (the cells' centres lie half a cell in).
  const double cell = 2 * pad.half_u / kPadGapRays;
  for (const Eigen::Vector3d& x : m->region_support) EXPECT_NEAR(x.x(), 0.03, 1e-9);
  // +u is +y: the box's edge at y = 0.03; -u the pad's side at y = 0.02; v = -z: z = -+0.01.
  EXPECT_NEAR(m->region_support[0].y(), 0.03 - 0.5 * cell, 0.5 * cell + 1e-9);
  EXPECT_NEAR(m->region_support[2].y(), 0.02 + 0.5 * cell, 0.5 * cell + 1e-9);
  EXPECT_NEAR(m->region_support[1].z(), -0.01 + 0.5 * cell, 0.5 * cell + 1e-9);
  EXPECT_NEAR(m->region_support[3].z(), 0.01 - 0.5 * cell, 0.5 * cell + 1e-9);
  // Along v the support is the touched strip's middle (nearest the pad's axis).
  EXPECT_NEAR(m->region_support[1].y(), 0.025, 0.5 * cell + 1e-9);
}

TEST(MeshContact, RecessedFaceTouchesTheRimFirst) {
  // A 3 mm step: the pad over it touches the raised part only.
  const TriangleMesh low = make_box(Eigen::Vector3d(0.04, 0.04, 0.04), 4);
  TriangleMesh mesh = low;
  const TriangleMesh step = make_box(Eigen::Vector3d(0.01, 0.04, 0.04), 4);
  const int offset = mesh.vertex_count();
  for (const Eigen::Vector3d& v : step.vertices)
    mesh.vertices.push_back(v + Eigen::Vector3d(0.022, 0.015, 0.0));
  for (const Eigen::Vector3i& f : step.faces)
    mesh.faces.push_back(f + Eigen::Vector3i::Constant(offset));
  // The step's top face is at x = 0.027 over y in [-0.005, 0.035]; the box's face at x = 0.02.
  const MeshBvh bvh = build_mesh_bvh(mesh);
  const PadPlane pad = pad_at({0.02, 0.0, 0.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  const auto m = mesh_pressure(bvh, pad, kStiffness, kForce, 0.01, 0.003);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->touch_gap, -0.007, 1e-9);
  EXPECT_NEAR(m->center_of_pressure.x(), 0.027, 1e-9);
  EXPECT_LT(rel(m->pressure.area, 0.015 * 0.02), kAgreement);  // y in [-0.005, 0.01]
}

namespace {

// The end face of a 10 x 10 mm bar along x (the "1 cm^2 flat tip") as a fitted plane.
struct Tip {
  TriangleMesh mesh = make_box(Eigen::Vector3d(0.06, 0.01, 0.01), 4);
  Surface plane;
  Tip() {
    plane.id = 0;
    plane.type = SurfaceType::kPlane;
    plane.plane().normal = Eigen::Vector3d::UnitX();
    plane.plane().offset = 0.03;
    plane.quadric.b = plane.plane().normal;
    plane.quadric.c = -plane.plane().offset;
    for (int f = 0; f < mesh.face_count(); ++f)
      if (face_normal(mesh, f).x() > 0.99) plane.faces.push_back(f);
  }
};

Gripper pad_gripper() {
  Gripper g;
  g.pad_width = g.pad_height = 0.02;
  g.pad_thickness = 0.003;
  g.pad_modulus = 1.0e6;
  g.grip_force = kForce;
  return g;
}

PadFrame tip_pad() {
  PadFrame p;
  p.center = Eigen::Vector3d(0.03, 0.0, 0.0);
  p.axis_u = Eigen::Vector3d::UnitY();
  p.axis_v = Eigen::Vector3d::UnitZ();
  p.closing = -Eigen::Vector3d::UnitX();
  p.half_u = p.half_v = 0.01;
  return p;
}

}  // namespace

TEST(MeshContact, SmallFlatTipIsRatedAsTheTipNotThePad) {
  const Tip tip;
  const MeshBvh bvh = build_mesh_bvh(tip.mesh);
  const Gripper gripper = pad_gripper();
  const GraspContact contact{&tip.plane, Eigen::Vector3d(0.03, 0.0, 0.0), Eigen::Vector3d::UnitX()};
  for (ContactModel model : {ContactModel::kFitted, ContactModel::kMesh}) {
    SCOPED_TRACE(to_string(model));
    const MeshContactContext ctx =
        make_mesh_contact_context(bvh, {tip.plane}, model, 0.0015, 0.003);
    const RatedContact r = rate_contact_on_mesh(contact, tip_pad(), gripper, ctx);
    EXPECT_LT(rel(r.pressure.area, 1e-4), kAgreement);  // 1 cm^2, not the pad's 4 cm^2
    EXPECT_LT(rel(r.pressure.torsion_radius, torsion_radius_uniform_rectangle(0.005, 0.005)),
              kAgreement);
    EXPECT_NEAR(r.center_of_pressure.y(), 0.0, 1e-6);
    EXPECT_EQ(r.pressure.model,
              model == ContactModel::kFitted ? PressureModel::kUniform : PressureModel::kMesh);
  }
  // The paper's uniform() on its own rates the whole pad (what the fix replaces).
  EXPECT_NEAR(rate_contact(contact, tip_pad(), gripper).pressure.area, 4e-4, 1e-12);
}

TEST(MeshContact, PadWhollyOnItsPlaneKeepsTheClosedForm) {
  Tip tip;
  tip.mesh = make_box(Eigen::Vector3d(0.06, 0.04, 0.04), 8);  // the face is bigger than the pad
  tip.plane.faces.clear();
  for (int f = 0; f < tip.mesh.face_count(); ++f)
    if (face_normal(tip.mesh, f).x() > 0.99) tip.plane.faces.push_back(f);
  const MeshBvh bvh = build_mesh_bvh(tip.mesh);
  const MeshContactContext ctx =
      make_mesh_contact_context(bvh, {tip.plane}, ContactModel::kMesh, 0.0015, 0.003);
  const GraspContact contact{&tip.plane, Eigen::Vector3d(0.03, 0.0, 0.0), Eigen::Vector3d::UnitX()};
  const RatedContact r = rate_contact_on_mesh(contact, tip_pad(), pad_gripper(), ctx);
  EXPECT_EQ(r.pressure.model, PressureModel::kUniform);
  EXPECT_TRUE(r.pressure.closed_form);
  EXPECT_NEAR(r.pressure.area, 4e-4, 1e-12);
}

// The pads' first touch (branch and bound over the box tree) is the full field's least gap,
// bit for bit: the same gap, cell and face, over pads placed and turned at random about a
// noisy ellipsoid (many faces at near-equal depth under each pad) and a box (exact ties
// along its flat faces, where the first cell and face decide), from inside and outside.
namespace {

// The first-touch tests' objects: a noisy ellipsoid (many faces at near-equal depth under a
// pad) and a box (exact ties along its flat faces).
std::array<TriangleMesh, 2> first_touch_meshes() {
  const double r = 0.03;  // m
  return {with_vertex_noise(make_ellipsoid(Eigen::Vector3d(r, 0.8 * r, 1.2 * r), 96, 48), 2e-4),
          make_box(Eigen::Vector3d(0.05, 0.04, 0.06), 6)};
}

// A 20 x 18 mm pad closing along `closing`, its centre 4 cm back along it and moved at random.
PadPlane random_pad(const Eigen::Vector3d& closing, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  PadPlane pad;
  pad.center = -0.04 * closing + 0.02 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  pad.closing = closing;
  pad.axis_u = closing.unitOrthogonal();
  pad.axis_v = closing.cross(pad.axis_u);
  pad.half_u = 0.01;
  pad.half_v = 0.009;
  return pad;
}

}  // namespace

TEST(PadGap, FirstTouchIsTheFieldsLeastGap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int touched = 0, compared = 0;
  for (const TriangleMesh& mesh : first_touch_meshes()) {
    const MeshBvh bvh = build_mesh_bvh(mesh);
    for (int n = 0; n < 200; ++n) {
      const Eigen::Vector3d closing = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      const PadPlane pad = random_pad(closing, rng);
      const double behind = 0.02 * (1.0 + unit(rng)), ahead = 0.006 + 0.03 * (1.0 + unit(rng));
      const GapField g = pad_gap_field(bvh, pad, behind, ahead);
      const std::optional<PadTouch> t = pad_first_touch(bvh, pad, behind, ahead);
      size_t k = 0;
      for (size_t i = 0; i < g.gap.size(); ++i)
        if (g.gap[i] < g.gap[k]) k = i;
      ++compared;
      ASSERT_EQ(t.has_value(), g.face[k] >= 0);
      if (!t) continue;
      ++touched;
      EXPECT_EQ(t->gap, g.gap[k]);
      EXPECT_EQ(t->face, g.face[k]);
      const Eigen::Vector2d uv = g.cell_center(static_cast<int>(k / static_cast<size_t>(g.nv)),
                                               static_cast<int>(k % static_cast<size_t>(g.nv)));
      EXPECT_EQ(t->uv, uv);
    }
  }
  EXPECT_EQ(compared, 400);
  EXPECT_GT(touched, 100);  // most pads meet the object: the comparison is not vacuous
  EXPECT_LT(touched, 400);  // and some miss it
}

// One search for the pads that sweep one prism (a posture's two closing senses reverse axis_u,
// its approach reversed both axes): each pad's first touch bit for bit its own search's, on
// the noisy ellipsoid and the box (ties along flat faces, where the first cell decides and the
// mirrored grid orders the cells the other way).
TEST(PadGap, MirroredPadsShareOneSearch) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int touched = 0;
  for (const TriangleMesh& mesh : first_touch_meshes()) {
    const MeshBvh bvh = build_mesh_bvh(mesh);
    for (int n = 0; n < 100; ++n) {
      // Every third pad along a box axis: its faces then lie at one depth across the pad.
      const Eigen::Vector3d closing =
          n % 3 == 0 ? Eigen::Vector3d::Unit(n % 2 == 0 ? 0 : 2)
                     : Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      const PadPlane pad = random_pad(closing, rng);
      std::vector<PadPlane> pads(4, pad);
      pads[1].axis_u = -pad.axis_u;
      pads[2].axis_v = -pad.axis_v;
      pads[3].axis_u = -pad.axis_u;
      pads[3].axis_v = -pad.axis_v;
      const double behind = 0.02 * (1.0 + unit(rng)), ahead = 0.006 + 0.03 * (1.0 + unit(rng));
      const std::vector<std::optional<PadTouch>> together =
          pad_first_touches(bvh, pads, behind, ahead);
      ASSERT_EQ(together.size(), pads.size());
      for (size_t p = 0; p < pads.size(); ++p) {
        const std::optional<PadTouch> alone = pad_first_touch(bvh, pads[p], behind, ahead);
        ASSERT_EQ(together[p].has_value(), alone.has_value());
        if (!alone) continue;
        ++touched;
        EXPECT_EQ(together[p]->gap, alone->gap);
        EXPECT_EQ(together[p]->face, alone->face);
        EXPECT_EQ(together[p]->uv, alone->uv);
      }
    }
  }
  EXPECT_GT(touched, 200);  // not vacuous
  PadPlane other;
  other.center = Eigen::Vector3d(0.001, 0.0, 0.0);
  EXPECT_THROW(
      pad_first_touches(build_mesh_bvh(first_touch_meshes()[1]), {PadPlane{}, other}, 0.01, 0.01),
      std::invalid_argument);
}
