// segment() on analytic meshes (exact answers), on YCB scans, and the CLI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <random>
#include <vector>

#include "analytic_patches.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/segment.hpp"
#include "test_support.hpp"

using namespace quadgrasp;
using quadgrasp::testing::bent_sheet;

namespace {

Segmentation run(const TriangleMesh& mesh, SegmentationOptions options = {}) {
  return segment(mesh, compute_topology(mesh), options);
}

std::map<SurfaceType, int> type_counts(const Segmentation& s) {
  std::map<SurfaceType, int> counts;
  for (const Surface& surface : s.surfaces) ++counts[surface.type];
  return counts;
}

std::string describe(const Segmentation& s) {
  std::string text;
  for (const Surface& f : s.surfaces)
    text += to_string(f.type) + "(" + std::to_string(f.faces.size()) + ") ";
  return text;
}

// Every face belongs to exactly one surface, consistently with face_surface.
void expect_partition(const Segmentation& s, int face_count) {
  std::vector<int> seen(static_cast<size_t>(face_count), -1);
  for (const Surface& surface : s.surfaces)
    for (int f : surface.faces) {
      EXPECT_EQ(seen[static_cast<size_t>(f)], -1);
      seen[static_cast<size_t>(f)] = surface.id;
    }
  EXPECT_EQ(seen, s.face_surface);
}

constexpr double kNoise = 2e-4;  // m, uniform vertex noise of the "noisy" variants

}  // namespace

class Analytic : public ::testing::TestWithParam<double> {};  // parameter: noise amplitude

TEST_P(Analytic, EllipsoidIsOneEllipsoidWithItsSemiAxes) {
  const Eigen::Vector3d radii(0.06, 0.045, 0.03);
  const TriangleMesh mesh = with_vertex_noise(make_ellipsoid(radii, 64, 32), GetParam());
  const Segmentation s = run(mesh);
  ASSERT_EQ(s.surfaces.size(), 1u) << describe(s);
  const Surface& e = s.surfaces[0];
  EXPECT_EQ(e.type, SurfaceType::kEllipsoid);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e.radii()[i], radii[i], 0.02 * radii[i]) << i;
  // Columns of the rotation are the principal axes, radii decreasing: x, y, z here.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(e.rotation(i, i)), 1.0, 1e-3) << i;
  EXPECT_NEAR(e.rotation.determinant(), 1.0, 1e-9);
  EXPECT_LT(e.center.norm(), 1e-3);
  EXPECT_TRUE(e.convex());
  EXPECT_LT(e.rms_error, 1e-3);
  EXPECT_TRUE(e.neighbors.empty());
  expect_partition(s, mesh.face_count());
}

TEST_P(Analytic, ClosedCylinderIsACylinderAndTwoPlanes) {
  const TriangleMesh mesh =
      with_vertex_noise(make_elliptic_cylinder(0.04, 0.025, 0.1, 64, 8), GetParam());
  const Segmentation s = run(mesh);
  ASSERT_EQ(s.surfaces.size(), 3u) << describe(s);
  const auto counts = type_counts(s);
  EXPECT_EQ(counts.at(SurfaceType::kEllipticCylinder), 1);
  EXPECT_EQ(counts.at(SurfaceType::kPlane), 2);
  const Surface& side = s.surfaces[0];  // largest
  ASSERT_EQ(side.type, SurfaceType::kEllipticCylinder);
  EXPECT_NEAR(side.radii()[0], 0.04, 0.02 * 0.04);
  EXPECT_NEAR(side.radii()[1], 0.025, 0.02 * 0.025);
  EXPECT_NEAR(std::abs(side.axis().z()), 1.0, 1e-3);
  EXPECT_NEAR(side.quadric_part().axis_min, -0.05, 1e-3);
  EXPECT_NEAR(side.quadric_part().axis_max, 0.05, 1e-3);
  EXPECT_TRUE(side.convex());
  EXPECT_EQ(side.neighbors, (std::vector<int>{1, 2}));
  for (int i = 1; i <= 2; ++i) {
    const Surface& cap = s.surfaces[static_cast<size_t>(i)];
    EXPECT_NEAR(std::abs(cap.plane().normal.z()), 1.0, 1e-3);
    EXPECT_NEAR(cap.plane().offset, 0.05, 5e-4);  // outward normal: n . x = +h/2 on both caps
    EXPECT_NEAR(cap.plane().boundary_ellipse.major_radius, 0.04, 0.002);
    EXPECT_NEAR(cap.plane().boundary_ellipse.minor_radius, 0.025, 0.002);
    EXPECT_NEAR(std::abs(cap.plane().boundary_ellipse.major_axis.x()), 1.0, 1e-2);
  }
}

TEST_P(Analytic, BoxIsSixPlanesWithNormalsAndOffsets) {
  const Eigen::Vector3d size(0.08, 0.05, 0.12);
  const TriangleMesh mesh = with_vertex_noise(make_box(size, 6), GetParam());
  const Segmentation s = run(mesh);
  ASSERT_EQ(s.surfaces.size(), 6u) << describe(s);
  std::vector<int> axis_seen(6, 0);
  for (const Surface& p : s.surfaces) {
    ASSERT_EQ(p.type, SurfaceType::kPlane);
    int axis = 0;
    p.plane().normal.cwiseAbs().maxCoeff(&axis);
    const double sign = p.plane().normal[axis] > 0 ? 1.0 : -1.0;
    EXPECT_NEAR(p.plane().normal[axis], sign, 1e-4);
    EXPECT_NEAR(p.plane().offset, size[axis] / 2, 5e-4);
    EXPECT_EQ(p.neighbors.size(), 4u);
    ++axis_seen[static_cast<size_t>(2 * axis + (sign > 0 ? 1 : 0))];
    EXPECT_NEAR(p.area, size.prod() / size[axis], 0.02 * size.prod() / size[axis]);
    // The boundary is the face's rectangle: centroid at its centre.
    EXPECT_NEAR(p.boundary_centroid[axis], sign * size[axis] / 2, 5e-4);
  }
  EXPECT_EQ(axis_seen, std::vector<int>(6, 1));
}

TEST_P(Analytic, HalfEllipsoidOnAFlatBase) {
  const Eigen::Vector3d radii(0.05, 0.04, 0.035);
  const TriangleMesh mesh = with_vertex_noise(make_half_ellipsoid(radii, 64, 16), GetParam());
  const Segmentation s = run(mesh);
  ASSERT_EQ(s.surfaces.size(), 2u) << describe(s);
  const auto counts = type_counts(s);
  ASSERT_EQ(counts.count(SurfaceType::kEllipsoid), 1u) << describe(s);
  ASSERT_EQ(counts.count(SurfaceType::kPlane), 1u) << describe(s);
  for (const Surface& f : s.surfaces) {
    if (f.type == SurfaceType::kEllipsoid) {
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.radii()[i], radii[i], 0.02 * radii[i]) << i;
    } else {
      EXPECT_NEAR(f.plane().normal.z(), -1.0, 1e-4);
      EXPECT_NEAR(f.plane().offset, 0.0, 5e-4);
    }
  }
}

TEST_P(Analytic, HalfCylinderWithAFlatSide) {
  const TriangleMesh mesh = with_vertex_noise(make_half_cylinder(0.03, 0.1, 48, 8), GetParam());
  const Segmentation s = run(mesh);
  const auto counts = type_counts(s);
  ASSERT_EQ(s.surfaces.size(), 4u) << describe(s);
  ASSERT_EQ(counts.count(SurfaceType::kEllipticCylinder), 1u) << describe(s);
  EXPECT_EQ(counts.at(SurfaceType::kPlane), 3);  // the flat side and two half-disc caps
  for (const Surface& f : s.surfaces)
    if (f.type == SurfaceType::kEllipticCylinder) {
      EXPECT_NEAR(f.radii()[0], 0.03, 0.02 * 0.03);
      EXPECT_NEAR(f.radii()[1], 0.03, 0.02 * 0.03);
      EXPECT_NEAR(std::abs(f.axis().z()), 1.0, 1e-3);
    }
}

INSTANTIATE_TEST_SUITE_P(CleanAndNoisy, Analytic, ::testing::Values(0.0, kNoise));

TEST(Segment, TreeCutsWithoutReclustering) {
  const TriangleMesh mesh = make_elliptic_cylinder(0.04, 0.025, 0.1, 64, 8);
  const Topology topo = compute_topology(mesh);
  const Segmentation s = segment(mesh, topo);
  // The full tree: one cluster per edge-connected component at the end.
  EXPECT_EQ(static_cast<int>(s.tree.merges.size()), mesh.face_count() - 1);
  const int k = merges_within(s.tree, s.tolerance);
  EXPECT_EQ(mesh.face_count() - k, 3);
  const Segmentation again = cut_segmentation(mesh, topo, s.tree, k);
  EXPECT_EQ(again.face_surface, s.face_surface);
  // Two surfaces: the next merge joins a cap to the side, a surface that does not fit where
  // the pads go (SegmentationOptions::misfit_*), so it is reported as the two it joined.
  SegmentationOptions old_rules;
  old_rules.misfit_area_fraction = 1.0;
  const int two_merges = merges_for_count(s.tree, 2);
  EXPECT_EQ(cut_segmentation(mesh, topo, s.tree, two_merges, old_rules).surfaces.size(), 2u);
  const Segmentation two = cut_segmentation(mesh, topo, s.tree, two_merges);
  EXPECT_EQ(two.face_surface, s.face_surface);
  SegmentationOptions options;
  options.surface_count = 2;
  EXPECT_EQ(segment(mesh, topo, options).face_surface, two.face_surface);
  // Merge costs up to the tolerance are what the clustering accepted.
  for (int i = 0; i < k; ++i) EXPECT_LE(s.tree.merges[static_cast<size_t>(i)].cost, s.tolerance);
}

TEST(Segment, ZeroAreaFacesJoinANeighbour) {
  TriangleMesh mesh = make_box({0.05, 0.05, 0.05}, 2);
  // Split one face's edge at its midpoint with a zero-area sliver: (a, mid, b) collinear.
  const Eigen::Vector3i t = mesh.faces[0];
  const Eigen::Vector3d mid =
      0.5 * (mesh.vertices[static_cast<size_t>(t[0])] + mesh.vertices[static_cast<size_t>(t[1])]);
  mesh.vertices.push_back(mid);
  const int m = mesh.vertex_count() - 1;
  mesh.faces[0] = Eigen::Vector3i(t[0], m, t[2]);
  mesh.faces.emplace_back(m, t[1], t[2]);
  mesh.faces.emplace_back(t[0], t[1], m);  // zero area, on the split edge
  const Segmentation s = run(mesh);
  EXPECT_EQ(s.surfaces.size(), 6u) << describe(s);
  for (const Surface& f : s.surfaces) {
    EXPECT_TRUE(std::isfinite(f.rms_error));
    EXPECT_TRUE(f.plane().normal.allFinite());
    EXPECT_GT(f.area, 0.0);
  }
}

// A plate thinner than twice the tolerance: its two broad faces lie within 1.5 mm of the
// mid-plane, but face away from each other, so they are two planes (without the folded-plane
// rule they are one, leaving no plane pair to grasp across: the last check). The thin rims
// join the broad faces (each within the tolerance of either).
TEST(Segment, ThinPlateFacesStayTwoPlanes) {
  for (const double thickness : {0.001, 0.002, 0.003}) {
    const Segmentation s = run(make_box({0.08, 0.05, thickness}, 8));
    ASSERT_EQ(s.surfaces.size(), 2u) << thickness << ": " << describe(s);
    const Surface& a = s.surfaces[0];
    const Surface& b = s.surfaces[1];
    ASSERT_EQ(a.type, SurfaceType::kPlane);
    ASSERT_EQ(b.type, SurfaceType::kPlane);
    // Along z within a degree (the rim strips they took tilt them slightly).
    EXPECT_GT(std::abs(a.plane().normal.z()), std::cos(M_PI / 180.0)) << thickness;
    EXPECT_LT(a.plane().normal.dot(b.plane().normal), -std::cos(2.0 * M_PI / 180.0)) << thickness;
    // Together the whole plate: 2 x 80 x 50 mm plus the rim, 2 x 130 mm x thickness.
    EXPECT_NEAR(a.area + b.area, 0.008 + 0.26 * thickness, 1e-9) << thickness;
    EXPECT_GT(std::min(a.area, b.area), 0.004) << thickness;
  }
  SegmentationOptions folded;
  folded.refuse_folded_planes = false;
  EXPECT_EQ(run(make_box({0.08, 0.05, 0.002}, 8), folded).surfaces.size(), 1u);
}

TEST(Segment, RejectsBadOptions) {
  const TriangleMesh mesh = make_box({0.05, 0.05, 0.05}, 1);
  SegmentationOptions options;
  options.tolerance = 0.0;
  EXPECT_THROW(run(mesh, options), std::invalid_argument);
  EXPECT_THROW(segment(mesh, Topology{}, {}), std::invalid_argument);
}

// The demo object at the default options, in its shipped proportions (radius 35 mm, flats at
// +-22 mm, 40 mm side, 20 mm dome) and in other ones (radius 30 mm, 50 mm side): dome
// ellipsoid, two cylinder arcs, the two flats and the base. The plane-first fraction keeps a
// flat and the arc beside it, and the dome and the arcs, from growing into plane patches
// across their tangent-continuous seams, which would then merge into one loose quadric.
struct BottleProportions {
  const char* name;
  double radius, side, dome;
};
// Printed as its name (ctest lists parameterised tests with their printed parameter).
void PrintTo(const BottleProportions& p, std::ostream* os) { *os << p.name; }
class DemoBottle : public ::testing::TestWithParam<BottleProportions> {};

TEST_P(DemoBottle, PartsAndTypesAtTheDefaults) {
  const double flat = 0.022;
  const BottleProportions p = GetParam();
  const Segmentation s = run(make_flattened_bottle(p.radius, flat, p.side, p.dome));
  const auto counts = type_counts(s);
  ASSERT_EQ(s.surfaces.size(), 6u) << describe(s);
  ASSERT_EQ(counts.count(SurfaceType::kEllipsoid), 1u) << describe(s);
  ASSERT_EQ(counts.count(SurfaceType::kEllipticCylinder), 1u) << describe(s);
  EXPECT_EQ(counts.at(SurfaceType::kEllipticCylinder), 2) << describe(s);
  EXPECT_EQ(counts.at(SurfaceType::kPlane), 3) << describe(s);
  int flats = 0, bases = 0;
  for (const Surface& f : s.surfaces) {
    if (f.type == SurfaceType::kEllipsoid) {
      // Vertices on the spheroid: the refined fit is exact at its optimum (35.01/34.98/20.01).
      EXPECT_NEAR(f.radii()[0], p.radius, 0.002 * p.radius);
      EXPECT_NEAR(f.radii()[1], p.radius, 0.002 * p.radius);
      EXPECT_NEAR(f.radii()[2], p.dome, 0.002 * p.dome);
    } else if (f.type == SurfaceType::kEllipticCylinder) {
      // The side's vertices lie on the circle of radius p.radius, so the orthogonal-distance
      // refinement's optimum is exact; its 8 trials stop short on arcs of 77-94 degrees, where
      // the cross-section is loosely determined (shipped: 35.15/35.06 mm): within 1%.
      EXPECT_NEAR(f.radii()[0], p.radius, 0.01 * p.radius);
      EXPECT_NEAR(f.radii()[1], p.radius, 0.01 * p.radius);
      EXPECT_NEAR(std::abs(f.axis().z()), 1.0, 0.01);
    } else if (std::abs(f.plane().normal.y()) > 0.99) {
      ++flats;
      EXPECT_NEAR(f.plane().offset, flat, 1e-3);
    } else if (f.plane().normal.z() < -0.999) {
      ++bases;
      EXPECT_NEAR(f.plane().offset, 0.0, 1e-6);
    }
  }
  EXPECT_EQ(flats, 2) << describe(s);
  EXPECT_EQ(bases, 1) << describe(s);
}

INSTANTIATE_TEST_SUITE_P(Proportions, DemoBottle,
                         ::testing::Values(BottleProportions{"Shipped", 0.035, 0.04, 0.02},
                                           BottleProportions{"Radius30Side50", 0.03, 0.05, 0.02}),
                         [](const ::testing::TestParamInfo<BottleProportions>& info) {
                           return std::string(info.param.name);
                         });

// The same mesh with its faces in another order gives the same surfaces: ties between equal
// costs go by the merged cluster's size and then its place (centroid along a fixed direction),
// never by face index. Measured on the demo object (exact ties everywhere: a generated mesh)
// and the YCB soup can (a scan), three shuffles each: the same partition of the faces, the
// same types, areas equal to 1e-9 relative (only the summation order of the moments differs).
TEST(Segment, IndependentOfTheFaceOrder) {
  const std::vector<TriangleMesh> meshes{
      make_flattened_bottle(),
      load_mesh(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl")).mesh};
  for (const TriangleMesh& mesh : meshes) {
    const Segmentation reference = run(mesh);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      std::vector<int> order(mesh.faces.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
      std::mt19937 random(seed);
      std::shuffle(order.begin(), order.end(), random);
      TriangleMesh shuffled = mesh;
      for (size_t i = 0; i < order.size(); ++i)
        shuffled.faces[i] = mesh.faces[static_cast<size_t>(order[i])];
      const Segmentation s = run(shuffled);
      ASSERT_EQ(s.surfaces.size(), reference.surfaces.size()) << seed << ": " << describe(s);
      for (size_t i = 0; i < s.surfaces.size(); ++i) {
        EXPECT_EQ(s.surfaces[i].type, reference.surfaces[i].type) << seed << " surface " << i;
        EXPECT_NEAR(s.surfaces[i].area, reference.surfaces[i].area,
                    1e-9 * reference.surfaces[i].area)
            << seed << " surface " << i;
      }
      for (size_t i = 0; i < order.size(); ++i) {
        ASSERT_EQ(s.face_surface[i], reference.face_surface[static_cast<size_t>(order[i])])
            << "seed " << seed << " face " << order[i];
      }
    }
  }
}

// The screening test's half ellipsoid (48 slices, 12 stacks): its flat base is a plane, not a
// hyperboloid of two sheets over the base and the lowest ring of the dome.
TEST(HalfEllipsoid, CoarseBaseIsAPlane) {
  const Eigen::Vector3d radii(0.04, 0.03, 0.025);
  const Segmentation s = run(make_half_ellipsoid(radii, 48, 12));
  int base = 0;
  for (const Surface& f : s.surfaces)
    if (f.type == SurfaceType::kPlane && f.plane().normal.z() < -0.99 &&
        std::abs(f.plane().offset) < 1e-3)
      ++base;
  EXPECT_EQ(base, 1) << describe(s);
  const auto counts = type_counts(s);
  EXPECT_EQ(counts.count(SurfaceType::kHyperboloidTwoSheets), 0u) << describe(s);
  EXPECT_EQ(counts.count(SurfaceType::kEllipsoid), 1u) << describe(s);
}

// A 200 x 150 mm sheet bent to R = 0.8 m (a bent box face: plane RMS 1.9 mm, just above the
// tolerance; its normal turns 0.25 rad, sagitta 6.25 mm) is a plane; a 40 mm wide arc of
// R = 30 mm (plane RMS 2.0 mm too, but turning 1.33 rad) stays a cylinder.
TEST(NearlyFlat, BentSheetIsAPlaneButANarrowArcStaysACylinder) {
  const SegmentationOptions options;
  const Segmentation sheet = run(bent_sheet(0.8, 0.2, 0.15, 40, 30));
  ASSERT_EQ(sheet.surfaces.size(), 1u) << describe(sheet);
  const Surface& plane = sheet.surfaces[0];
  EXPECT_EQ(plane.type, SurfaceType::kPlane) << describe(sheet);
  EXPECT_NEAR(plane.plane().normal.z(), 1.0, 1e-6);
  // The plane's own errors, honestly: above the tolerance, within the rule's bound.
  EXPECT_GT(plane.rms_error, options.tolerance);
  EXPECT_LE(plane.rms_error, options.flat_plane_error_ratio * options.tolerance);
  EXPECT_NEAR(plane.max_error, 0.5 * 0.1 * 0.1 / 0.8 * 2.0 / 3.0, 1e-3);  // ~ 2/3 of the sagitta

  const Segmentation arc = run(bent_sheet(0.03, 0.04, 0.1, 24, 20));
  ASSERT_EQ(arc.surfaces.size(), 1u) << describe(arc);
  const Surface& cylinder = arc.surfaces[0];
  EXPECT_EQ(cylinder.type, SurfaceType::kEllipticCylinder) << describe(arc);
  EXPECT_NEAR(cylinder.radii()[0], 0.03, 0.02 * 0.03);
  EXPECT_NEAR(cylinder.radii()[1], 0.03, 0.02 * 0.03);
}
