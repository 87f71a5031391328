// The antipodal sampler (candidates/antipodal.hpp) on solids whose pairs can be derived: a
// cone, whose side is tilted from the axis by less than the friction cone's half-angle, so
// that only lines between the two normals (not along either) lie in both friction cones, and
// a box, whose opposite faces pair along the inward normal itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "quadgrasp/candidates/antipodal.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "revolved.hpp"

using namespace quadgrasp;

namespace {

constexpr double kFriction = 0.5;
// A cone 60 mm across its base and 80 mm high: its side's normal is tilted by
// atan(30/80) = 20.6 degrees from the horizontal, less than atan(0.5) = 26.6 degrees.
constexpr double kConeRadius = 0.03, kConeHeight = 0.08;
constexpr int kConeSlices = 96;
// rad: the faceted side's normals lie within half a slice of the meridian.
constexpr double kAngleTolerance = 1e-9;

TriangleMesh make_cone() {
  return quadgrasp::testing::make_revolved({{0.0, 0.0}, {kConeRadius, 0.0}, {0.0, kConeHeight}},
                                           kConeSlices);
}

AntipodalOptions options() {
  AntipodalOptions o;
  o.friction = kFriction;
  o.max_width = 0.08;
  return o;
}

// The angle between the closing axis and each contact's inward (near, -x pad) or outward
// (far) normal, radians.
std::array<double, 2> cone_angles(const Candidate& c) {
  const Eigen::Vector3d x = c.tcp.linear().col(0);
  return {std::acos(std::clamp(-c.contacts[0].normal.dot(x), -1.0, 1.0)),
          std::acos(std::clamp(c.contacts[1].normal.dot(x), -1.0, 1.0))};
}

}  // namespace

TEST(Antipodal, ConeSidesPairAlongTheLineBetweenTheirNormals) {
  const TriangleMesh cone = make_cone();
  const MeshBvh bvh = build_mesh_bvh(cone);
  const std::vector<int> no_surfaces(static_cast<size_t>(cone.face_count()), -1);
  const std::vector<Candidate> found = antipodal_candidates(bvh, no_surfaces, options());
  ASSERT_FALSE(found.empty());
  const double half_angle = std::atan(kFriction);
  const double side_tilt = std::atan(kConeRadius / kConeHeight);  // from the horizontal
  int side_pairs = 0;
  for (const Candidate& c : found) {
    ASSERT_EQ(c.contacts.size(), 2u);
    const std::array<double, 2> a = cone_angles(c);
    // Every pair lies inside both friction cones.
    EXPECT_LE(a[0], half_angle + kAngleTolerance);
    EXPECT_LE(a[1], half_angle + kAngleTolerance);
    const bool on_side = c.contacts[0].position.z() > 1e-6 && c.contacts[1].position.z() > 1e-6;
    if (!on_side) continue;
    ++side_pairs;
    // Side to side: along the inward normal the far side's normal is 2 x 20.6 = 41 degrees
    // off the line, outside the cone, so the line is the balanced one, close to horizontal
    // (exactly so between opposite faces), each contact about 20.6 degrees off it.
    const Eigen::Vector3d x = c.tcp.linear().col(0);
    EXPECT_LT(std::abs(x.z()), std::sin(2.0 * std::numbers::pi / kConeSlices));
    EXPECT_NEAR(a[0], side_tilt, 2.0 * std::numbers::pi / kConeSlices);
    EXPECT_NEAR(a[1], side_tilt, 2.0 * std::numbers::pi / kConeSlices);
    // No wider than the cone at the contacts' height.
    EXPECT_LE(c.width, 2.0 * kConeRadius + 1e-9);
  }
  EXPECT_GT(side_pairs, 0);
}

TEST(Antipodal, SteeperThanTheFrictionConeNothingPairs) {
  // A cone 60 mm across and 45 mm high: the side is atan(30/45) = 33.7 degrees from the
  // horizontal, beyond atan(0.5) = 26.6, so no line lies in both sides' cones; the base and
  // the side are 56.3 degrees apart, so their balanced line is 28.2 degrees off each: no pair.
  const TriangleMesh low = quadgrasp::testing::make_revolved(
      {{0.0, 0.0}, {kConeRadius, 0.0}, {0.0, 0.045}}, kConeSlices);
  const MeshBvh bvh = build_mesh_bvh(low);
  const std::vector<int> no_surfaces(static_cast<size_t>(low.face_count()), -1);
  EXPECT_TRUE(antipodal_candidates(bvh, no_surfaces, options()).empty());
}

TEST(Antipodal, BoxFacesPairAlongTheInwardNormal) {
  const TriangleMesh box = make_box(Eigen::Vector3d(0.05, 0.04, 0.03));
  const MeshBvh bvh = build_mesh_bvh(box);
  const std::vector<int> no_surfaces(static_cast<size_t>(box.face_count()), -1);
  const std::vector<Candidate> found = antipodal_candidates(bvh, no_surfaces, options());
  ASSERT_FALSE(found.empty());
  for (const Candidate& c : found) {
    const std::array<double, 2> a = cone_angles(c);
    EXPECT_NEAR(a[0], 0.0, 1e-6);
    EXPECT_NEAR(a[1], 0.0, 1e-6);
    // Across one of the box's three sizes.
    const double w = c.width;
    EXPECT_TRUE(std::abs(w - 0.05) < 1e-9 || std::abs(w - 0.04) < 1e-9 || std::abs(w - 0.03) < 1e-9)
        << w;
  }
}
