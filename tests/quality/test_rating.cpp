// rate_grasp: pressure per contact, epsilon, weight checks, and the contact cache.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "quadgrasp/quality/rating.hpp"
#include "quadgrasp/quality/weight.hpp"

using namespace quadgrasp;

namespace {

Surface plane(int id, const Eigen::Vector3d& normal, double offset) {
  Surface s;
  s.id = id;
  s.type = SurfaceType::kPlane;
  s.plane().normal = normal;
  s.plane().offset = offset;
  s.quadric.b = normal;
  s.quadric.c = -offset;
  return s;
}

Surface sphere(int id, double r) {
  Surface s;
  s.id = id;
  s.type = SurfaceType::kEllipsoid;
  s.quadric.A = Eigen::Matrix3d::Identity() / (r * r);
  s.quadric.c = -1;
  QuadricPart part;
  part.radii = Eigen::Vector3d::Constant(r);
  part.coefficients = Eigen::Vector3d::Constant(1.0 / (r * r));
  s.part = part;
  return s;
}

Gripper test_gripper() {
  Gripper g;
  g.pad_width = 0.02;
  g.pad_height = 0.02;
  g.friction = 0.5;
  g.pad_thickness = 0.003;
  g.pad_modulus = 1e6;
  g.grip_force = 20.0;
  return g;
}

// The TCP for a grasp across x at height z_offset (the object's CoM at the origin),
// approaching along -z... i.e. TCP z = approach direction.
Eigen::Isometry3d tcp_across_x(const Eigen::Vector3d& center, double approach_sign = 1.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d z = approach_sign * Eigen::Vector3d::UnitZ();
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  t.linear() = r;
  t.translation() = center;
  return t;
}

struct BoxGrasp {
  Surface left = plane(0, -Eigen::Vector3d::UnitX(), 0.03);
  Surface right = plane(1, Eigen::Vector3d::UnitX(), 0.03);
  std::array<GraspContact, 2> contacts(const Eigen::Vector3d& c) const {
    return {GraspContact{&left, Eigen::Vector3d(-0.03, c.y(), c.z()), -Eigen::Vector3d::UnitX()},
            GraspContact{&right, Eigen::Vector3d(0.03, c.y(), c.z()), Eigen::Vector3d::UnitX()}};
  }
};

constexpr double kRho = 0.052;  // half the diagonal of a 60 mm cube
constexpr double kMass = 0.1;

}  // namespace

TEST(PadFrames, FollowTheTcpConvention) {
  const Gripper g = test_gripper();
  const auto pads = pad_frames(g, tcp_across_x({0, 0.01, 0}), 0.06);
  EXPECT_LT((pads[0].center - Eigen::Vector3d(-0.03, 0.01, 0)).norm(), 1e-15);
  EXPECT_LT((pads[1].center - Eigen::Vector3d(0.03, 0.01, 0)).norm(), 1e-15);
  EXPECT_LT((pads[0].axis_v - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(pads[0].half_u, 0.01);
}

TEST(RateGrasp, FlatPadsOnABoxAreUniformWithTheRectangleTorsionRadius) {
  const Gripper g = test_gripper();
  const BoxGrasp box;
  const GraspRating r = rate_grasp(box.contacts(Eigen::Vector3d::Zero()),
                                   pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06), g,
                                   Eigen::Vector3d::Zero(), kRho, kMass);
  for (const RatedContact& c : r.contacts) {
    EXPECT_EQ(c.pressure.model, PressureModel::kUniform);
    EXPECT_TRUE(c.pressure.closed_form);
    EXPECT_FALSE(c.pressure.clipped);
    EXPECT_NEAR(c.pressure.area, 4e-4, 1e-15);
    EXPECT_NEAR(c.pressure.torsion_radius, torsion_radius_uniform_rectangle(0.01, 0.01), 1e-15);
    EXPECT_NEAR(c.pressure.peak_pressure, 20.0 / 4e-4, 1e-9);  // N / pad area
    EXPECT_NEAR(c.pressure.delta, 20.0 / 4e-4 / (1e6 / 0.003), 1e-15);
  }
  // Epsilon by a second method: the 16 wrenches written out from the soft-contact model (8
  // limit-surface samples per pad: torsion poles and 6 friction directions from t_u), and
  // the hull's facets found by trying every 6 of them (no Qhull). The torsion radius is the
  // closed form for a uniform square of half-side a: e = a (sqrt 2 + asinh 1) / 3.
  const double e = 0.01 * (std::sqrt(2.0) + std::asinh(1.0)) / 3.0;
  std::vector<Eigen::Matrix<double, 6, 1>> w;
  for (const RatedContact& c : r.contacts) {
    EXPECT_NEAR(c.pressure.torsion_radius, e, 1e-12);
    const Eigen::Vector3d n_in = -c.normal;
    const Eigen::Vector3d t_u = c.tangent_u;
    const Eigen::Vector3d t_v = n_in.cross(t_u);
    auto add = [&](const Eigen::Vector3d& f, double tau) {
      Eigen::Matrix<double, 6, 1> v;
      v << f, (c.center_of_pressure.cross(f) + tau * n_in) / kRho;
      w.push_back(v);
    };
    add(n_in, 0.5 * e);
    add(n_in, -0.5 * e);
    for (int k = 0; k < 6; ++k) {
      const double phi = std::numbers::pi * k / 3.0;
      add(n_in + 0.5 * (std::cos(phi) * t_u + std::sin(phi) * t_v), 0.0);
    }
  }
  double epsilon = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(w.size());
  std::array<int, 6> pick{0, 1, 2, 3, 4, 5};
  for (;;) {  // every 6-subset in lexicographic order
    Eigen::Matrix<double, 5, 6> edges;
    for (int j = 1; j < 6; ++j) edges.row(j - 1) = (w[pick[j]] - w[pick[0]]).transpose();
    Eigen::FullPivLU<Eigen::Matrix<double, 5, 6>> lu(edges);
    if (lu.rank() == 5) {
      Eigen::Matrix<double, 6, 1> normal = lu.kernel().col(0).normalized();
      double offset = normal.dot(w[pick[0]]);
      if (offset < 0) normal = -normal, offset = -offset;
      bool supporting = true;
      for (const auto& v : w) supporting &= normal.dot(v) <= offset + 1e-12;
      if (supporting) epsilon = std::min(epsilon, offset);
    }
    int i = 5;
    while (i >= 0 && pick[i] == n - 6 + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (int j = i + 1; j < 6; ++j) pick[j] = pick[j - 1] + 1;
  }
  EXPECT_NEAR(r.epsilon, epsilon, 1e-12);
  EXPECT_TRUE(r.force_closure);
  EXPECT_DOUBLE_EQ(r.score, r.epsilon);
  EXPECT_NEAR(r.total_normal_force, 40.0, 0.0);
  EXPECT_NEAR(r.weight, kMass * kStandardGravity, 1e-15);
  EXPECT_TRUE(r.holds_weight);
  EXPECT_GT(r.max_mass, kMass);
  EXPECT_NEAR(r.com_offset, 0.0, 1e-15);
  EXPECT_GT(r.max_com_offset, 0.0);
}

TEST(RateGrasp, CentredGraspBeatsOneFarOffTheCentreOfMass) {
  const Gripper g = test_gripper();
  const BoxGrasp box;
  const Eigen::Vector3d off(0, 0.0, 0.02);
  const GraspRating centred = rate_grasp(box.contacts(Eigen::Vector3d::Zero()),
                                         pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06),
                                         g, Eigen::Vector3d::Zero(), kRho, kMass);
  const GraspRating shifted = rate_grasp(box.contacts(off), pad_frames(g, tcp_across_x(off), 0.06),
                                         g, Eigen::Vector3d::Zero(), kRho, kMass);
  EXPECT_GT(centred.score, shifted.score);
  EXPECT_NEAR(shifted.com_offset, 0.02, 1e-15);
  // The tolerance is a property of the contacts, not of where the CoM is.
  EXPECT_NEAR(shifted.max_com_offset, centred.max_com_offset, 1e-6 * centred.max_com_offset);
}

TEST(RateGrasp, MaxComOffsetIsTheBoundaryOfHoldingTheWeight) {
  // Independent check: rebuild the wrench space about a displaced centre of mass and ask
  // whether it holds the weight there in every orientation.
  const Gripper g = test_gripper();
  const BoxGrasp box;
  const double heavy = 1.0;  // kg: makes the offset limit a few millimetres
  RatingOptions exact;
  exact.exact_weight = true;
  const GraspRating r = rate_grasp(box.contacts(Eigen::Vector3d::Zero()),
                                   pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06), g,
                                   Eigen::Vector3d::Zero(), kRho, heavy, exact);
  EXPECT_TRUE(r.weight_exact);
  ASSERT_GT(r.max_com_offset, 0.0);
  std::vector<SoftContact> soft;
  for (const RatedContact& c : r.contacts) {
    SoftContact s{c.center_of_pressure, c.normal, c.tangent_u, 0.5, c.pressure.torsion_radius, {}};
    for (const Eigen::Vector2d& x : c.pressure.support)
      s.region_support.push_back(c.position + x(0) * c.tangent_u + x(1) * c.tangent_v);
    soft.push_back(s);
  }
  const double w = heavy * kStandardGravity;
  auto set_of = [&](const SoftContact& c, const Eigen::Vector3d& q) {
    const auto soft_part = contact_wrenches(c, q, kRho, {});
    const auto patch_part = support_wrenches(c, q, kRho);
    Eigen::Matrix<double, 6, Eigen::Dynamic> all(6, soft_part.cols() + patch_part.cols());
    all << soft_part, patch_part;
    return all;
  };
  auto holds_at = [&](const Eigen::Vector3d& q) {
    const HalfspaceHull fingers = per_finger_hull(set_of(soft[0], q), set_of(soft[1], q));
    return check_weight(fingers, 20.0, w, q, soft[0].position, soft[1].position, kRho).holds_weight;
  };
  bool fails_outside = false;
  for (int k = 0; k < 24; ++k) {
    const double t = 2 * std::numbers::pi * k / 24;
    const Eigen::Vector3d v(0, std::cos(t), std::sin(t));
    EXPECT_TRUE(holds_at(0.995 * r.max_com_offset * v)) << k;
    if (!holds_at(1.01 * r.max_com_offset * v)) fails_outside = true;
  }
  EXPECT_TRUE(fails_outside);
}

// Two flat pads across x, CoM midway, 6 friction directions per contact (a hexagon inscribed
// in the friction circle: its radius is cos 30 deg of mu N between its corners). Per finger,
// f_1, f_2 in [0, N]: gravity along the closing axis needs f_1 - f_2 = m g u_x; zero torque
// about the CoM needs equal tangential forces, each at most c mu min(f_1, f_2), c = cos 30
// deg in the worst tangential direction. So m g (|u_t| / 2 + c mu |u_x|) <= c mu N, worst
// over unit u at |u_t| : |u_x| = 1 : 2 c mu: m g <= 2 c mu N / sqrt(1 + (2 c mu)^2).
// Gravity along the approach (tangential, 90 deg from t_u: between two corners):
// m g <= 2 c mu N. The pooled L1 space would let one finger press 2N.
TEST(RateGrasp, PerFingerWeightOfAFlatPadGraspIsTheAnalyticBound) {
  const Gripper g = test_gripper();
  const BoxGrasp box;
  const auto pads = pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06);
  RatingOptions exact;
  exact.exact_weight = true;
  exact.patch_moments = false;  // the derivation above is for point contacts
  auto rate = [&](double mass, const RatingOptions& options) {
    return rate_grasp(box.contacts(Eigen::Vector3d::Zero()), pads, g, Eigen::Vector3d::Zero(), kRho,
                      mass, options);
  };
  const GraspRating r = rate(kMass, exact);
  EXPECT_TRUE(r.weight_exact);
  const double cmu = std::cos(std::numbers::pi / 6) * g.friction;
  const double every = 2 * cmu * g.grip_force / std::sqrt(1 + 4 * cmu * cmu) / kStandardGravity;
  EXPECT_NEAR(r.max_mass, every, 1e-6 * every);
  const double down = 2 * cmu * g.grip_force / kStandardGravity;
  EXPECT_NEAR(r.max_mass_approach_down, down, 1e-6 * down);
  EXPECT_NEAR(r.max_mass_approach_up, down, 1e-6 * down);
  EXPECT_LT((r.approach - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_EQ(r.hold_class, HoldClass::kEveryOrientation);
  // 1.5 kg: more than every orientation holds (1.34 kg), less than approaching down (1.77 kg).
  EXPECT_EQ(rate(1.5, exact).hold_class, HoldClass::kApproachDown);
  EXPECT_EQ(rate(2.0, exact).hold_class, HoldClass::kNone);
  EXPECT_EQ(to_string(HoldClass::kApproachDown), "approach_down");

  // Without exact_weight: the pooled unit space's N P bounds from below, 2N P from above.
  // Approaching down the pooled space carries c mu N in all: exactly half the per-finger set.
  RatingOptions pooled;
  pooled.patch_moments = false;
  const GraspRating bound = rate(kMass, pooled);
  EXPECT_FALSE(bound.weight_exact);
  EXPECT_LE(bound.max_mass, r.max_mass);
  EXPECT_GE(2 * bound.max_mass, r.max_mass);
  EXPECT_NEAR(bound.max_mass_approach_down, 0.5 * down, 1e-6 * down);
  EXPECT_EQ(bound.hold_class, HoldClass::kEveryOrientation);  // 0.1 kg: decided
  const GraspRating open = rate(1.5, pooled);
  EXPECT_EQ(open.hold_class, HoldClass::kNone);                    // below every lower bound...
  EXPECT_EQ(open.hold_class_bound, HoldClass::kEveryOrientation);  // ...within 2x the bound
}

// A 10 mm wall taken across its thickness w by flat pads (pressure over the whole 20 x 20 mm
// pad, half-height b along the approach z), the CoM on the closing line d = 50 mm beyond the
// grasp's centre (a bowl or a pan held at its rim). Approach down, gravity along z: the
// fingers' tangential forces t_1 + t_2 = m g, and about the CoM the moment
// d m g - (w/2)(t_1 - t_2) about y must come from the pads. Point contacts (C = c mu N the
// friction along z, c = cos 30 deg): t_1 - t_2 alone, t_1 = m g (1/2 + d/w) <= C. Pads: a
// share lambda_i of finger i's force N at its region's edge z = +-b gives lambda_i N b and
// leaves (1 - lambda_i) C of friction, so at best lambda_i = 1 - |t_i| / C; where w C < 2 N b
// (the pad's moment is the cheaper) the optimum is t_1 = m g, t_2 = 0:
//   (2 - m g / C) N b >= (d - w/2) m g,  m g <= 2 N b / (d - w/2 + N b / C)   (and <= C).
TEST(RateGrasp, PadsResistTheMomentOfAWeightOffTheirWallByTheirPressureRegion) {
  const Gripper g = test_gripper();
  const double half_wall = 0.005, d = 0.05;
  const Surface left = plane(0, -Eigen::Vector3d::UnitX(), half_wall);
  const Surface right = plane(1, Eigen::Vector3d::UnitX(), half_wall);
  const std::array<GraspContact, 2> contacts{
      GraspContact{&left, Eigen::Vector3d(-half_wall, 0, 0), -Eigen::Vector3d::UnitX()},
      GraspContact{&right, Eigen::Vector3d(half_wall, 0, 0), Eigen::Vector3d::UnitX()}};
  const auto pads = pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 2 * half_wall);
  const Eigen::Vector3d com(d, 0, 0);
  RatingOptions exact;
  exact.exact_weight = true;
  RatingOptions point = exact;
  point.patch_moments = false;
  const GraspRating r = rate_grasp(contacts, pads, g, com, kRho, kMass, exact);
  const GraspRating p = rate_grasp(contacts, pads, g, com, kRho, kMass, point);
  for (const RatedContact& c : r.contacts) {
    ASSERT_EQ(c.pressure.model, PressureModel::kUniform);
    double top = -1, bottom = 1;  // the region's support spans the pad: v = +-b
    for (const Eigen::Vector2d& x : c.pressure.support) {
      top = std::max(top, x(1));
      bottom = std::min(bottom, x(1));
    }
    EXPECT_NEAR(top, 0.5 * g.pad_height, 1e-15);
    EXPECT_NEAR(bottom, -0.5 * g.pad_height, 1e-15);
  }
  const double w = 2 * half_wall, b = 0.5 * g.pad_height, n = g.grip_force;
  const double c = std::cos(std::numbers::pi / 6) * g.friction * n;
  ASSERT_LT(w * c, 2 * n * b);  // the regime of the derivation
  const double with_pads = std::min(c, 2 * n * b / (d - 0.5 * w + n * b / c)) / kStandardGravity;
  const double without = c / (0.5 + d / w) / kStandardGravity;
  EXPECT_NEAR(r.max_mass_approach_down, with_pads, 1e-6 * with_pads);
  EXPECT_NEAR(p.max_mass_approach_down, without, 1e-6 * without);
  EXPECT_GT(with_pads, 3 * without);  // 0.60 kg against 0.16 kg
  // Every orientation too: the pads' set contains the points', so it holds at least as much.
  EXPECT_GE(r.max_mass, p.max_mass);
}

// The wall grasp above, its faces tilted by `tilt` (rad) about y (a wedge, thinner upwards
// for tilt > 0, so approaching down and up differ): the pads' region carries moments the soft
// contacts cannot, so their figures differ by a factor of several.
struct WallGrasp {
  static constexpr double kHalfWall = 0.005;
  explicit WallGrasp(double tilt = 0.0)
      : left_normal(-std::cos(tilt), 0, std::sin(tilt)),
        right_normal(std::cos(tilt), 0, std::sin(tilt)) {}
  Gripper gripper = test_gripper();
  Eigen::Vector3d left_normal, right_normal;
  Surface left = plane(0, left_normal, kHalfWall* std::cos(std::asin(left_normal.z())));
  Surface right = plane(1, right_normal, kHalfWall* std::cos(std::asin(right_normal.z())));
  std::array<GraspContact, 2> contacts() const {
    return {GraspContact{&left, Eigen::Vector3d(-kHalfWall, 0, 0), left_normal},
            GraspContact{&right, Eigen::Vector3d(kHalfWall, 0, 0), right_normal}};
  }
  std::array<PadFrame, 2> pads(double approach_sign) const {
    return pad_frames(gripper, tcp_across_x(Eigen::Vector3d::Zero(), approach_sign), 2 * kHalfWall);
  }
};

TEST(WeightUpperBounds, MovedFacetsOfTheWholeSetAreItsFiguresAndOfAPartBoundThemFromAbove) {
  const WallGrasp wall;
  const auto pads = wall.pads(1.0);
  const Eigen::Vector3d com(0.03, 0.01, -0.02), down = -pads[0].axis_v;
  std::vector<SoftContact> soft;
  for (const RatedContact& c : {rate_contact(wall.contacts()[0], pads[0], wall.gripper),
                                rate_contact(wall.contacts()[1], pads[1], wall.gripper)}) {
    SoftContact s;
    s.position = c.center_of_pressure;
    s.normal = c.normal;
    s.tangent_u = c.tangent_u;
    s.friction = wall.gripper.friction;
    s.torsion_radius = c.pressure.torsion_radius;
    for (const Eigen::Vector2d& x : c.pressure.support)
      s.region_support.push_back(c.position + x(0) * c.tangent_u + x(1) * c.tangent_v);
    soft.push_back(s);
  }
  const LimitSurfaceSampling sampling;
  Eigen::Matrix<double, 6, Eigen::Dynamic> points_only(6, 0), all(6, 0);
  for (const SoftContact& s : soft) {
    const auto w = contact_wrenches(s, com, kRho, sampling);
    const auto extra = support_wrenches(s, com, kRho);
    const Eigen::Index at = points_only.cols();
    points_only.conservativeResize(Eigen::NoChange, at + w.cols());
    points_only.rightCols(w.cols()) = w;
    const Eigen::Index k = all.cols();
    all.conservativeResize(Eigen::NoChange, k + w.cols() + extra.cols());
    all.middleCols(k, w.cols()) = w;
    all.rightCols(extra.cols()) = extra;
  }
  const double n = wall.gripper.grip_force, weight = 1.0;
  const HalfspaceHull part = convex_hull(points_only), whole = convex_hull(all);
  ASSERT_TRUE(part.full_dimensional);
  ASSERT_GT(part.offsets.minCoeff(), 0.0);  // the soft contacts alone are in force closure
  const Eigen::Vector3d a = soft[0].position, b = soft[1].position;
  const double whole_max = check_weight(whole, n, weight, com, a, b, kRho).max_weight;
  const double whole_down = max_weight_along(whole, n, down);
  const double whole_up = max_weight_along(whole, n, -down);
  // Of the whole set: its own facets, so its figures (up to the hull's rounding).
  const WeightUpperBounds self = weight_upper_bounds(whole, all, n, down);
  EXPECT_NEAR(self.max_weight, whole_max, 1e-9 * whole_max);
  EXPECT_NEAR(self.along_down, whole_down, 1e-9 * whole_down);
  EXPECT_NEAR(self.along_up, whole_up, 1e-9 * whole_up);
  // Of the soft contacts' part: above the whole set's figures, and above the part's own.
  const WeightUpperBounds moved = weight_upper_bounds(part, all, n, down);
  EXPECT_GE(moved.max_weight, whole_max * (1 - 1e-12));
  EXPECT_GE(moved.along_down, whole_down * (1 - 1e-12));
  EXPECT_GE(moved.along_up, whole_up * (1 - 1e-12));
  EXPECT_GT(whole_down, 2 * max_weight_along(part, n, down));  // the pads' moments count
  // A set whose moved facets leave the origin outside bounds every figure by 0.
  const Eigen::Matrix<double, 6, Eigen::Dynamic> shifted =
      all.colwise() + 10.0 * part.normals.col(0) * all.cwiseAbs().maxCoeff();
  const WeightUpperBounds outside = weight_upper_bounds(part, -shifted, n, down);
  EXPECT_EQ(outside.max_weight, 0.0);
  EXPECT_EQ(outside.along_down, 0.0);
}

TEST(GraspRater, ThePadsHullOnlyToDecideGivesTheSameClassesAndOnRequestTheSameRating) {
  constexpr double kTilt = 0.2;  // rad: the wedge's faces hold the weight better one way up
  RatingOptions decide;
  decide.pads_hull_only_to_decide = true;
  int decided_by_bounds = 0, built = 0;
  // CoM off the wall and masses from below the soft contacts' figures to far above the pads',
  // 10% apart: some classes are decided by the bounds, some need the pads' hull.
  constexpr int kMassSteps = 60;
  constexpr double kLightest = 0.005, kMassRatio = 1.1;  // kg; up to 1.4 kg
  // The wedge either way up: the bounds decide the classes of the first approach sense before
  // those of the other, or after.
  for (const double tilt : {kTilt, -kTilt}) {
    const WallGrasp wall(tilt);
    for (const Eigen::Vector3d& com :
         {Eigen::Vector3d(0.02, 0, 0.03), Eigen::Vector3d(0.05, 0, -0.02),
          Eigen::Vector3d(0.1, 0.01, 0.03)}) {
      const double off = com.x();
      for (int step = 0; step < kMassSteps; ++step) {
        const double mass = kLightest * std::pow(kMassRatio, step);
        GraspRater plain(wall.gripper, com, kRho, mass);
        GraspRater deciding(wall.gripper, com, kRho, mass, decide);
        // The first posture approaches along +z, the second (sharing its rating) along -z.
        for (const double sense : {1.0, -1.0}) {
          const auto pads = wall.pads(sense);
          const GraspRating full = plain.rate(wall.contacts(), pads);
          const GraspRating r = deciding.rate(wall.contacts(), pads);
          ASSERT_FALSE(full.weight_from_soft);
          EXPECT_EQ(r.hold_class, full.hold_class) << off << " m, " << mass << " kg, " << sense;
          EXPECT_EQ(r.hold_class_bound, full.hold_class_bound) << off << " m, " << mass << " kg";
          EXPECT_EQ(r.epsilon, full.epsilon);
          if (r.weight_from_soft) {
            ++decided_by_bounds;
            EXPECT_LE(r.max_mass, full.max_mass);  // lower bounds
            EXPECT_LE(r.max_mass_approach_down, full.max_mass_approach_down);
          } else {
            ++built;
          }
        }
        // Asked for the pads' figures (after both senses), the very rating made without the
        // option.
        for (const double sense : {1.0, -1.0}) {
          const auto pads = wall.pads(sense);
          const GraspRating full = plain.rate(wall.contacts(), pads);
          const GraspRating asked = deciding.rate_with_pads_figures(wall.contacts(), pads);
          EXPECT_FALSE(asked.weight_from_soft);
          EXPECT_EQ(asked.max_mass, full.max_mass);
          EXPECT_EQ(asked.max_mass_approach_down, full.max_mass_approach_down);
          EXPECT_EQ(asked.max_mass_approach_up, full.max_mass_approach_up);
          EXPECT_EQ(asked.max_com_offset, full.max_com_offset);
          EXPECT_EQ(asked.hold_class, full.hold_class);
        }
        EXPECT_EQ(deciding.grasps_rated(), 1u);
      }
    }
  }
  EXPECT_GT(decided_by_bounds, 0);
  EXPECT_GT(built, 0);
}

TEST(RateGrasp, SphereContactsUseTheParaboloid) {
  const Gripper g = test_gripper();
  const double radius = 0.03;
  const Surface ball = sphere(3, radius);
  const std::array<GraspContact, 2> c{GraspContact{&ball, {-radius, 0, 0}, {-1, 0, 0}},
                                      GraspContact{&ball, {radius, 0, 0}, {1, 0, 0}}};
  const GraspRating r = rate_grasp(c, pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06), g,
                                   Eigen::Vector3d::Zero(), radius, kMass);
  const double k = 1e6 / 0.003;
  const double delta = std::sqrt(20.0 / (k * std::numbers::pi * radius));
  const double a = std::sqrt(2 * radius * delta);
  for (const RatedContact& rc : r.contacts) {
    EXPECT_EQ(rc.pressure.model, PressureModel::kParaboloid);
    EXPECT_TRUE(rc.pressure.closed_form);
    EXPECT_NEAR(rc.pressure.delta, delta, 1e-12);
    EXPECT_NEAR(rc.pressure.torsion_radius, 8 * a / 15, 1e-12);
    EXPECT_NEAR(rc.pressure.area, std::numbers::pi * a * a, 1e-12);
  }
  EXPECT_TRUE(r.force_closure);
}

TEST(RateGrasp, FlatPadsResistTorsionBetterThanASphere) {
  // Same gripper, same CoM distance: the larger torsion radius of the flat pads wins.
  const Gripper g = test_gripper();
  const BoxGrasp box;
  const Surface ball = sphere(3, 0.03);
  const auto pads = pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06);
  const GraspRating flat = rate_grasp(box.contacts(Eigen::Vector3d::Zero()), pads, g,
                                      Eigen::Vector3d::Zero(), kRho, kMass);
  const GraspRating round = rate_grasp({GraspContact{&ball, {-0.03, 0, 0}, {-1, 0, 0}},
                                        GraspContact{&ball, {0.03, 0, 0}, {1, 0, 0}}},
                                       pads, g, Eigen::Vector3d::Zero(), kRho, kMass);
  EXPECT_GT(flat.epsilon, round.epsilon);
}

TEST(RateGrasp, RejectsBadInput) {
  const Gripper g = test_gripper();
  const BoxGrasp box;
  const auto pads = pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06);
  auto contacts = box.contacts(Eigen::Vector3d::Zero());
  EXPECT_THROW(rate_grasp(contacts, pads, g, Eigen::Vector3d::Zero(), 0.0, kMass),
               std::invalid_argument);
  EXPECT_THROW(rate_grasp(contacts, pads, g, Eigen::Vector3d::Zero(), kRho, -1.0),
               std::invalid_argument);
  contacts[0].surface = nullptr;
  EXPECT_THROW(rate_grasp(contacts, pads, g, Eigen::Vector3d::Zero(), kRho, kMass),
               std::invalid_argument);
}

TEST(GraspRater, PosturesSharingContactsAreRatedOnce) {
  const Gripper g = test_gripper();
  const BoxGrasp box;
  GraspRater rater(g, Eigen::Vector3d::Zero(), kRho, kMass);
  const auto contacts = box.contacts(Eigen::Vector3d::Zero());
  const GraspRating direct =
      rate_grasp(contacts, pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero()), 0.06), g,
                 Eigen::Vector3d::Zero(), kRho, kMass);
  // The four postures of one approach axis: two approach senses x two closing senses.
  for (double approach : {1.0, -1.0}) {
    const auto pads = pad_frames(g, tcp_across_x(Eigen::Vector3d::Zero(), approach), 0.06);
    const GraspRating a = rater.rate(contacts, pads);
    const GraspRating b = rater.rate({contacts[1], contacts[0]}, {pads[1], pads[0]});
    EXPECT_NEAR(a.epsilon, direct.epsilon, 1e-15);
    EXPECT_NEAR(b.epsilon, direct.epsilon, 1e-15);
    EXPECT_EQ(b.contacts[0].surface_id, 1);  // contacts come back in the order asked
    // The cached rating is turned to the asked approach sense.
    EXPECT_NEAR(a.approach.z(), approach, 1e-15);
    EXPECT_NEAR(b.approach.z(), approach, 1e-15);
  }
  EXPECT_EQ(rater.requests(), 4u);
  EXPECT_EQ(rater.contacts_rated(), 2u);
  EXPECT_EQ(rater.grasps_rated(), 1u);
  // A different pad orientation (rotated about the closing axis) is a different contact.
  Eigen::Isometry3d t = tcp_across_x(Eigen::Vector3d::Zero());
  t.linear() = t.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  rater.rate(contacts, pad_frames(g, t, 0.06));
  EXPECT_EQ(rater.contacts_rated(), 4u);
  EXPECT_EQ(rater.grasps_rated(), 2u);
}
