#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "hand_surfaces.hpp"
#include "quadgrasp/candidates/generate.hpp"
#include "quadgrasp/geometry/line_hits.hpp"
#include "quadgrasp/mesh/primitives.hpp"

using namespace quadgrasp;
using quadgrasp::testing::box_surfaces;
using quadgrasp::testing::half_cylinder_surfaces;
using quadgrasp::testing::half_ellipsoid_surfaces;

namespace {

const Eigen::Vector3d kBoxSize(0.05, 0.03, 0.09);

void expect_rigid(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

}  // namespace

TEST(Raycast, LineThroughBoxHitsTwoOppositeFacesOnce) {
  const TriangleMesh box = make_box(kBoxSize, 4);
  std::vector<int> all(static_cast<size_t>(box.face_count()));
  for (int f = 0; f < box.face_count(); ++f) all[static_cast<size_t>(f)] = f;
  // Through the face centres, which are grid vertices shared by six triangles: the hits
  // must still be exactly two (duplicates merged).
  const std::vector<LineHit> hits =
      intersect_line(box, all, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t, -0.025, 1e-15);
  EXPECT_NEAR(hits[1].t, 0.025, 1e-15);
}

TEST(Candidates, BoxGivesThreePlanePlanePairsOf16AcrossItsWidths) {
  const TriangleMesh box = make_box(kBoxSize, 4);
  const std::vector<Surface> surfaces = box_surfaces(box);
  ASSERT_EQ(surfaces.size(), 6u);
  const std::vector<Candidate> all = generate_candidates(box, surfaces);
  std::map<std::pair<int, int>, int> per_pair;
  for (const Candidate& c : all) {
    ASSERT_EQ(c.kind, CandidateKind::kPlanePlane);
    ASSERT_EQ(c.surfaces.size(), 2u);
    ++per_pair[{c.surfaces[0], c.surfaces[1]}];
    const int axis = c.surfaces[0] / 2;  // faces 2k, 2k+1 are the two sides of axis k
    EXPECT_EQ(c.surfaces[1], c.surfaces[0] + 1);
    EXPECT_EQ(c.rejection, Rejection::kNone);
    EXPECT_NEAR(c.width, kBoxSize[axis], 1e-12);
    // Closing axis along the face normals, TCP at the box centre, approach orthogonal.
    EXPECT_NEAR(std::abs(c.tcp.linear().col(0)[axis]), 1.0, 1e-12);
    EXPECT_LT(c.tcp.translation().norm(), 1e-12);
    EXPECT_NEAR(c.tcp.linear().col(2).dot(c.tcp.linear().col(0)), 0.0, 1e-12);
    expect_rigid(c.tcp);
    ASSERT_EQ(c.contacts.size(), 2u);
    // Pad at -x first: contact positions on the -x and +x sides of the TCP frame.
    const Eigen::Vector3d x = c.tcp.linear().col(0);
    EXPECT_NEAR(x.dot(c.contacts[0].position - c.tcp.translation()), -0.5 * kBoxSize[axis], 1e-12);
    EXPECT_NEAR(x.dot(c.contacts[1].position - c.tcp.translation()), 0.5 * kBoxSize[axis], 1e-12);
    // The object's outward normals point away from the TCP, against each pad's closing motion.
    EXPECT_NEAR(c.contacts[0].normal.dot(x), -1.0, 1e-12);
    EXPECT_NEAR(c.contacts[1].normal.dot(x), 1.0, 1e-12);
  }
  ASSERT_EQ(per_pair.size(), 3u);
  for (const auto& [pair, count] : per_pair) EXPECT_EQ(count, kPlanePlanePostures) << pair.first;
}

TEST(Candidates, PlanePlaneOrderIsTwoSensesTimesEightApproaches) {
  const TriangleMesh box = make_box(kBoxSize, 4);
  const std::vector<Surface> s = box_surfaces(box);
  const std::vector<Candidate> c = plane_plane_candidates(box, s[0], s[1]);
  ASSERT_EQ(c.size(), 16u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(c[i].tcp.linear().col(0).dot(c[i + 8].tcp.linear().col(0)), -1.0, 1e-12);
  }
  // x faces: 30 x 90 mm, boundary ellipse major axis along z, minor along y.
  EXPECT_NEAR(std::abs(c[0].tcp.linear().col(2).z()), 1.0, 1e-12);
  EXPECT_NEAR(c[0].tcp.linear().col(2).dot(c[1].tcp.linear().col(2)), -1.0, 1e-12);
  EXPECT_NEAR(std::abs(c[2].tcp.linear().col(2).y()), 1.0, 1e-12);
  // Non-opposite planes are not a pair.
  EXPECT_TRUE(plane_plane_candidates(box, s[0], s[2]).empty());
  EXPECT_TRUE(plane_plane_candidates(box, s[1], s[1]).empty());
}

TEST(Candidates, NonOverlappingParallelPlanesAreRejected) {
  const TriangleMesh box = make_box(kBoxSize, 4);
  // Keep the +x face only for y > 7.5 mm and the -x face only for y < -7.5 mm: parallel,
  // but they do not face each other, so the perpendiculars from m_p miss both.
  using quadgrasp::testing::plane_surface;
  using quadgrasp::testing::select_faces;
  const Surface minus = plane_surface(box,
                                      select_faces(box,
                                                   [&](int f) {
                                                     return face_normal(box, f).x() < -0.99 &&
                                                            face_centroid(box, f).y() < -0.0075;
                                                   }),
                                      0);
  const Surface plus = plane_surface(box,
                                     select_faces(box,
                                                  [&](int f) {
                                                    return face_normal(box, f).x() > 0.99 &&
                                                           face_centroid(box, f).y() > 0.0075;
                                                  }),
                                     1);
  const std::vector<Candidate> c = plane_plane_candidates(box, minus, plus);
  ASSERT_EQ(c.size(), 16u);
  for (const Candidate& k : c) EXPECT_EQ(k.rejection, Rejection::kNoOverlap);
}

TEST(Candidates, HalfEllipsoidGivesEllipsoidPlanePairAcrossItsHeight) {
  const Eigen::Vector3d radii(0.04, 0.03, 0.025);
  const TriangleMesh mesh = make_half_ellipsoid(radii, 48, 12);
  const std::vector<Surface> s = half_ellipsoid_surfaces(mesh, radii);
  const std::vector<Candidate> c = quadric_plane_candidates(mesh, s[0], s[1]);
  ASSERT_EQ(c.size(), static_cast<size_t>(kEllipsoidPlanePostures));
  for (const Candidate& k : c) {
    EXPECT_EQ(k.kind, CandidateKind::kEllipsoidPlane);
    EXPECT_EQ(k.rejection, Rejection::kNone);
    EXPECT_EQ(k.surfaces, (std::vector<int>{0, 1}));
    // Closing axis = the base normal; width = the dome's height (the pole is a mesh vertex).
    EXPECT_NEAR(std::abs(k.tcp.linear().col(0).z()), 1.0, 1e-9);
    EXPECT_NEAR(k.width, radii.z(), 1e-9);
    EXPECT_NEAR(k.tcp.translation().z(), 0.5 * radii.z(), 1e-9);
    // Approach along the base ellipse's axes (x, y), orthogonal to the closing axis.
    EXPECT_NEAR(std::abs(k.tcp.linear().col(2).z()), 0.0, 1e-9);
    expect_rigid(k.tcp);
    ASSERT_EQ(k.contacts.size(), 2u);
    for (const Contact& contact : k.contacts) {
      const Eigen::Vector3d expected = contact.surface == 0
                                           ? Eigen::Vector3d(-Eigen::Vector3d::UnitZ())
                                           : Eigen::Vector3d::UnitZ();
      EXPECT_LT((contact.normal - expected).norm(), 1e-9);
    }
  }
  // The generator over all surfaces finds the same pair plus the dome's single postures.
  const std::vector<Candidate> all = generate_candidates(mesh, s);
  int pairs = 0;
  for (const Candidate& k : all) pairs += k.kind == CandidateKind::kEllipsoidPlane;
  EXPECT_EQ(pairs, kEllipsoidPlanePostures);
}

TEST(Candidates, EllipsoidPointOffItsClusterIsOffSurface) {
  const Eigen::Vector3d radii(0.04, 0.03, 0.025);
  const TriangleMesh mesh = make_half_ellipsoid(radii, 48, 12);
  std::vector<Surface> s = half_ellipsoid_surfaces(mesh, radii);
  // Keep only the dome's lower band: the fitted ellipsoid has its pole p_e, but the cluster
  // has no surface there.
  std::vector<int> band;
  for (int f : s[1].faces) {
    if (face_centroid(mesh, f).z() < 0.5 * radii.z()) band.push_back(f);
  }
  s[1].faces = band;
  const std::vector<Candidate> c = quadric_plane_candidates(mesh, s[0], s[1]);
  ASSERT_EQ(c.size(), 8u);
  for (const Candidate& k : c) EXPECT_EQ(k.rejection, Rejection::kOffSurface);
}

TEST(Candidates, HalfCylinderGivesCylinderPlanePairAcrossTheFlatSide) {
  const double radius = 0.03;
  const double height = 0.08;
  const TriangleMesh mesh = make_half_cylinder(radius, height, 32, 8);
  const std::vector<Surface> s = half_cylinder_surfaces(mesh, radius);
  const std::vector<Candidate> c = generate_candidates(mesh, s);
  int pair_postures = 0;
  for (const Candidate& k : c) {
    if (k.kind != CandidateKind::kCylinderPlane) continue;
    ++pair_postures;
    // Only the flat side (id 0) faces the curved side: the caps' normals run along the axis.
    EXPECT_EQ(k.surfaces, (std::vector<int>{0, 3}));
    EXPECT_EQ(k.rejection, Rejection::kNone);
    EXPECT_NEAR(std::abs(k.tcp.linear().col(0).x()), 1.0, 1e-9);
    EXPECT_NEAR(k.width, radius, 1e-9);  // a mesh vertex lies on the line at y = z = 0
    expect_rigid(k.tcp);
  }
  EXPECT_EQ(pair_postures, kCylinderPlanePostures);
  // Cylinder-plane with a cap (normal along the axis): no pair.
  EXPECT_TRUE(quadric_plane_candidates(mesh, s[1], s[3]).empty());
}

TEST(Candidates, SingleEllipsoidGraspsAcrossEachPrincipalAxis) {
  const Eigen::Vector3d radii(0.04, 0.03, 0.02);
  const TriangleMesh mesh = make_ellipsoid(radii, 48, 24);
  std::vector<int> all(static_cast<size_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f) all[static_cast<size_t>(f)] = f;
  const Surface s = quadgrasp::testing::quadric_surface(mesh, all, 0, SurfaceType::kEllipsoid,
                                                        radii.cwiseProduct(radii).cwiseInverse());
  const std::vector<Candidate> c = single_surface_candidates(mesh, s);
  ASSERT_EQ(c.size(), static_cast<size_t>(kEllipsoidPostures));
  for (size_t i = 0; i < c.size(); ++i) {
    const int axis = static_cast<int>(i) / 4;
    EXPECT_EQ(c[i].kind, CandidateKind::kEllipsoid);
    EXPECT_EQ(c[i].rejection, Rejection::kNone);
    // UV-sphere vertices lie on the x, y and z axes' ends: exact widths 2 r.
    EXPECT_NEAR(c[i].width, 2.0 * radii[axis], 1e-9);
    EXPECT_NEAR(std::abs(c[i].tcp.linear().col(0)[axis]), 1.0, 1e-12);
    expect_rigid(c[i].tcp);
  }
}

TEST(Candidates, SingleCylinderGraspsAcrossItsCrossSections) {
  const double rx = 0.03, ry = 0.02, height = 0.1;
  const TriangleMesh mesh = make_elliptic_cylinder(rx, ry, height, 64, 8);
  using quadgrasp::testing::select_faces;
  const Surface side = quadgrasp::testing::quadric_surface(
      mesh, select_faces(mesh, [&](int f) { return std::abs(face_normal(mesh, f).z()) < 0.5; }), 0,
      SurfaceType::kEllipticCylinder, Eigen::Vector3d(1 / (rx * rx), 1 / (ry * ry), 0.0));
  const std::vector<Candidate> c = single_surface_candidates(mesh, side);
  ASSERT_EQ(c.size(), 3u * kCylinderPosturesPerPosition);
  for (size_t i = 0; i < c.size(); ++i) {
    const int position = static_cast<int>(i) / 8;
    const int axis = (static_cast<int>(i) / 4) % 2;
    EXPECT_EQ(c[i].rejection, Rejection::kNone);
    EXPECT_NEAR(c[i].width, axis == 0 ? 2 * rx : 2 * ry, 1e-9);
    EXPECT_NEAR(c[i].tcp.translation().z(), -0.5 * height + (position + 0.5) / 3 * height, 1e-9);
    expect_rigid(c[i].tcp);
  }
}

TEST(Candidates, ConcaveAndUnsupportedSurfacesGiveNoSinglePostures) {
  const TriangleMesh mesh = make_ellipsoid(Eigen::Vector3d(0.03, 0.03, 0.03), 24, 12);
  Surface s = quadgrasp::testing::quadric_surface(mesh, {0, 1, 2}, 0, SurfaceType::kEllipsoid,
                                                  Eigen::Vector3d::Constant(1 / 9e-4));
  s.quadric_part().convex = false;
  EXPECT_TRUE(single_surface_candidates(mesh, s).empty());
  s.quadric_part().convex = true;
  s.type = SurfaceType::kCone;
  EXPECT_TRUE(single_surface_candidates(mesh, s).empty());
}

TEST(Candidates, SingleHyperboloidGraspsAcrossTheNeck) {
  // An open tube x^2/a^2 + y^2/b^2 - z^2/c^2 = 1, |z| <= h: the neck is the ellipse at z = 0.
  const double a = 0.02, b = 0.015, c = 0.03, h = 0.03;
  const int slices = 48, rings = 8;
  TriangleMesh tube;
  for (int i = 0; i <= rings; ++i) {
    const double z = -h + 2.0 * h * i / rings;
    const double grow = std::sqrt(1.0 + z * z / (c * c));
    for (int j = 0; j < slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      tube.vertices.emplace_back(a * grow * std::cos(phi), b * grow * std::sin(phi), z);
    }
  }
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < slices; ++j) {
      const int p = i * slices + j, q = i * slices + (j + 1) % slices;
      tube.faces.emplace_back(p, q, q + slices);
      tube.faces.emplace_back(p, q + slices, p + slices);
    }
  }
  std::vector<int> all(static_cast<size_t>(tube.face_count()));
  for (int f = 0; f < tube.face_count(); ++f) all[static_cast<size_t>(f)] = f;
  const Surface s =
      quadgrasp::testing::quadric_surface(tube, all, 0, SurfaceType::kHyperboloidOneSheet,
                                          Eigen::Vector3d(1 / (a * a), 1 / (b * b), -1 / (c * c)));
  const std::vector<Candidate> postures = single_surface_candidates(tube, s);
  ASSERT_EQ(postures.size(), static_cast<size_t>(kHyperboloidPostures));
  for (size_t i = 0; i < postures.size(); ++i) {
    const int axis = static_cast<int>(i) / 4;
    EXPECT_EQ(postures[i].kind, CandidateKind::kHyperboloid);
    EXPECT_EQ(postures[i].rejection, Rejection::kNone);
    EXPECT_NEAR(postures[i].width, axis == 0 ? 2 * a : 2 * b, 1e-9);  // ring vertices on the axes
    EXPECT_NEAR(postures[i].tcp.translation().norm(), 0.0, 1e-12);
    ASSERT_EQ(postures[i].contacts.size(), 2u);
    // At the neck the outward normal is along the closing axis.
    EXPECT_NEAR(postures[i].contacts[1].normal.dot(postures[i].tcp.linear().col(0)), 1.0, 1e-9);
  }
}
