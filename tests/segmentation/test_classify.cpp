// classify_surface on analytic patches, and the rule that a surface fits where the pads go
// (SegmentationOptions::misfit_*) on a generated rounded box.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "analytic_patches.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/classify.hpp"
#include "quadgrasp/segmentation/segment.hpp"

using namespace quadgrasp;
using namespace quadgrasp::segmentation;
using quadgrasp::testing::add_grid_faces;
using quadgrasp::testing::bent_sheet;

namespace {

QuadricMoments moments_of(const TriangleMesh& mesh, const FitFrame& frame) {
  QuadricMoments m;
  for (int f = 0; f < mesh.face_count(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    m += triangle_moments(frame.to_normalised(a), frame.to_normalised(b), frame.to_normalised(c),
                          face_normal(mesh, f));
  }
  return m;
}

Classification classify_whole(const TriangleMesh& mesh, bool merged_as_quadric = true,
                              const SegmentationOptions& options = {}) {
  const FitFrame frame = fit_frame(mesh);
  std::vector<int> faces(static_cast<size_t>(mesh.face_count()));
  for (size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  return classify_surface(mesh, faces, moments_of(mesh, frame), frame, merged_as_quadric, options);
}

// An open patch of the ellipsoid with these radii over |longitude| <= half_u about +x and
// |latitude| <= half_v: a long ellipsoid's side looks like a barrel-shaped cylinder.
TriangleMesh ellipsoid_patch(const Eigen::Vector3d& radii, double half_u, double half_v, int n) {
  TriangleMesh mesh;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = (2.0 * i / n - 1.0) * half_u;  // about z
      const double v = (2.0 * j / n - 1.0) * half_v;  // towards z
      mesh.vertices.emplace_back(radii.x() * std::cos(v) * std::cos(u),
                                 radii.y() * std::cos(v) * std::sin(u), radii.z() * std::sin(v));
    }
  add_grid_faces(mesh, n, n);
  return mesh;
}

}  // namespace

// Merged as a plane: a plane, without a quadric solve.
TEST(Classify, PlaneMergeIsAPlane) {
  const Classification c = classify_whole(bent_sheet(0.03, 0.04, 0.1, 24, 20), false);
  EXPECT_TRUE(c.plane);
  EXPECT_FALSE(c.nearly_flat);
}

// A quadric merge whose plane fits within the tolerance is a plane (a 100 mm sheet bent to
// R = 2 m: sagitta 0.05^2 / (2 * 2) = 0.6 mm, plane RMS ~0.2 mm).
TEST(Classify, QuadricMergeThatAPlaneFitsIsAPlane) {
  const Classification c = classify_whole(bent_sheet(2.0, 0.1, 0.1, 20, 20));
  EXPECT_TRUE(c.plane);
  EXPECT_FALSE(c.nearly_flat);
}

// 200 x 150 mm bent to R = 0.8 m: plane RMS ~1.9 mm (above the tolerance), bending
// 0.2 / 0.8 = 0.25 rad, sagitta 0.2^2 / (8 * 0.8) = 6.25 mm: nearly flat, a plane.
TEST(Classify, BentSheetIsNearlyFlat) {
  const Classification c = classify_whole(bent_sheet(0.8, 0.2, 0.15, 40, 30));
  EXPECT_TRUE(c.plane);
  EXPECT_TRUE(c.nearly_flat);
}

// A 40 mm arc of R = 30 mm turns 1.33 rad: an elliptic cylinder of radius 30 mm along y.
TEST(Classify, NarrowArcIsACylinder) {
  const Classification c = classify_whole(bent_sheet(0.03, 0.04, 0.1, 48, 20));
  ASSERT_FALSE(c.plane);
  ASSERT_EQ(c.form.type, SurfaceType::kEllipticCylinder);
  EXPECT_NEAR(std::abs(c.form.rotation.col(2).y()), 1.0, 1e-6);
  // The chords lie at most R (1 - cos(1.33 rad / 96)) = 3 um inside the arc; the algebraic
  // fit's own bias (refine.hpp) is larger: within 0.2% of the radius (measured 0.14%); the
  // refinement in segment() makes it exact (test NearlyFlat.*).
  EXPECT_NEAR(c.form.radii[0], 0.03, 0.002 * 0.03);
  EXPECT_NEAR(c.form.radii[1], 0.03, 0.002 * 0.03);
}

// The side of a long ellipsoid (radii 30/30/200 mm, +-1.2 rad about its long axis, +-0.45
// rad of latitude: the cross-section's radius varies by 30 (1 - cos 0.45) = 3 mm): semi-axis
// ratio 6.7 >= cylinder_min_axis_ratio, so it is reported as a cylinder along z while the
// cylinder fits within the tolerance, and as the ellipsoid it is when that ratio is raised.
TEST(Classify, LongEllipsoidSideIsACylinder) {
  const TriangleMesh mesh = ellipsoid_patch({0.03, 0.03, 0.2}, 1.2, 0.45, 32);
  const Classification c = classify_whole(mesh);
  ASSERT_FALSE(c.plane);
  EXPECT_EQ(c.form.type, SurfaceType::kEllipticCylinder);
  EXPECT_NEAR(std::abs(c.form.rotation.col(2).z()), 1.0, 1e-3);
  SegmentationOptions no_long_rule;
  no_long_rule.cylinder_min_axis_ratio = 8.0;
  const Classification e0 = classify_whole(mesh, true, no_long_rule);
  ASSERT_FALSE(e0.plane);
  EXPECT_EQ(e0.form.type, SurfaceType::kEllipsoid) << "a near tie without the long-axis rule";
}

namespace {

// Grid coordinates along one axis of a rounded box of half size h and edge radius r: n_flat
// intervals across the flat part, n_band samples in each rounded band, placed so that the
// fillet's angle steps uniformly (t = r tan(phi), phi up to 45 degrees from each side).
std::vector<double> axis_coordinates(double h, double r, int n_flat, int n_band) {
  const double inner = h - r;
  std::vector<double> band;
  for (int k = 1; k <= n_band; ++k) band.push_back(r * std::tan(std::numbers::pi / 4 * k / n_band));
  std::vector<double> coordinates;
  for (auto it = band.rbegin(); it != band.rend(); ++it) coordinates.push_back(-inner - *it);
  for (int k = 0; k <= n_flat; ++k) coordinates.push_back(-inner + 2.0 * inner * k / n_flat);
  for (double t : band) coordinates.push_back(inner + t);
  return coordinates;
}

// A closed box of the given size whose edges and corners are rounded with radius r (the
// Minkowski sum of a smaller box and a ball: each cube-grid vertex p moves to q + r (p - q) /
// |p - q|, q = p clamped to the inner box), its top face (+z) bulged outward by `bulge` at
// its centre: z += bulge (1 - (x/hx)^2) (1 - (y/hy)^2) z / hz for z > 0.
TriangleMesh rounded_box(const Eigen::Vector3d& size, double r, double bulge) {
  const Eigen::Vector3d h = size / 2;
  const Eigen::Vector3d inner = h - Eigen::Vector3d::Constant(r);
  constexpr double kGridStep = 0.005;  // m, across the flat parts
  constexpr int kBandSamples = 6;      // per 45 degrees of fillet
  std::array<std::vector<double>, 3> grid;
  for (int a = 0; a < 3; ++a)
    grid[static_cast<size_t>(a)] = axis_coordinates(
        h[a], r, std::max(2, static_cast<int>(std::lround(2 * inner[a] / kGridStep))),
        kBandSamples);
  TriangleMesh mesh;
  std::map<std::array<long, 3>, int> index;
  auto vertex = [&](const Eigen::Vector3d& p) {
    const std::array<long, 3> key{std::lround(p.x() * 1e9), std::lround(p.y() * 1e9),
                                  std::lround(p.z() * 1e9)};
    const auto [it, fresh] = index.emplace(key, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(p);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const auto& gu = grid[static_cast<size_t>(u)];
    const auto& gv = grid[static_cast<size_t>(v)];
    for (double sign : {-1.0, 1.0}) {
      std::vector<int> ids;
      for (double a : gu)
        for (double b : gv) {
          Eigen::Vector3d p;
          p[axis] = sign * h[axis];
          p[u] = a;
          p[v] = b;
          ids.push_back(vertex(p));
        }
      const auto at = [&](size_t i, size_t j) { return ids[i * gv.size() + j]; };
      for (size_t i = 0; i + 1 < gu.size(); ++i)
        for (size_t j = 0; j + 1 < gv.size(); ++j) {
          const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
          if (sign > 0) {
            mesh.faces.emplace_back(a, b, c);
            mesh.faces.emplace_back(a, c, d);
          } else {
            mesh.faces.emplace_back(a, c, b);
            mesh.faces.emplace_back(a, d, c);
          }
        }
    }
  }
  for (Eigen::Vector3d& p : mesh.vertices) {
    const Eigen::Vector3d q = p.cwiseMax(-inner).cwiseMin(inner);
    p = q + r * (p - q).normalized();
    if (p.z() > 0.0)
      p.z() += bulge * (1 - std::pow(p.x() / h.x(), 2)) * (1 - std::pow(p.y() / h.y(), 2)) * p.z() /
               h.z();
  }
  return mesh;
}

// Fraction of the surface's area (vertex weights: a third of each face's area) whose
// first-order distance |f| / |grad f| to its fit exceeds `limit`: an estimate independent of
// the segmentation's own quadrature.
double misfit_fraction(const TriangleMesh& mesh, const Surface& s, double limit) {
  double beyond = 0.0, total = 0.0;
  for (int f : s.faces) {
    const double third = face_area(mesh, f) / 3.0;
    for (const Eigen::Vector3d& x : mesh.corners(f)) {
      const double distance = std::abs(s.quadric.value(x)) / s.quadric.gradient(x).norm();
      if (distance > limit) beyond += third;
      total += third;
    }
  }
  return total > 0.0 ? beyond / total : 0.0;
}

// The area-weighted share of the surface's faces facing +z or -z (cos > 0.9).
double broad_face_share(const TriangleMesh& mesh, const Surface& s, double sign) {
  double share = 0.0, total = 0.0;
  for (int f : s.faces) {
    const double area = face_area(mesh, f);
    if (sign * face_normal(mesh, f).z() > 0.9) share += area;
    total += area;
  }
  return total > 0.0 ? share / total : 0.0;
}

}  // namespace

// A 130 x 100 x 30 mm box, edges rounded with 8 mm, its top face bulged by 3 mm, scan noise
// of +-0.3 mm. At the defaults each broad face's largest surface is a plane facing +-z and
// every surface of at least a pad's area (3 cm^2) fits where the pads go (no more than 5% of
// it beyond 3 tolerances; the old rules gave the same here). Cut at 3 surfaces (--surfaces 3),
// the merge tree's clusters straddle faces and rounded edges: without the rule
// (misfit_area_fraction = 1, the old acceptance) a surface has 10% or more of its area beyond
// 3 tolerances; with it, each such cluster is replaced by the clusters its last merge joined
// until every surface fits.
class RoundedBox : public ::testing::TestWithParam<int> {
};  // parameter: surface count, 0: tolerance

TEST_P(RoundedBox, BroadFacesArePlanesAndEverySurfaceFits) {
  const TriangleMesh mesh = with_vertex_noise(rounded_box({0.13, 0.1, 0.03}, 0.008, 0.003), 0.0003);
  const Topology topology = compute_topology(mesh);
  ASSERT_TRUE(topology.boundary_edges.empty());
  constexpr double kPadArea = 3e-4;  // m^2
  // The estimate here samples vertices, the segmentation's the degree-4 rule: 1% apart.
  constexpr double kEstimateSlack = 0.01;
  SegmentationOptions options;
  options.surface_count = GetParam();
  const double limit = options.misfit_error_factor * options.tolerance;

  SegmentationOptions old_rules = options;
  old_rules.misfit_area_fraction = 1.0;
  const Segmentation before = segment(mesh, topology, old_rules);
  double worst_before = 0.0;
  for (const Surface& s : before.surfaces)
    if (s.area >= kPadArea) worst_before = std::max(worst_before, misfit_fraction(mesh, s, limit));
  if (options.surface_count > 0)
    EXPECT_GT(worst_before, 0.1) << "the old rules accepted no surface that misfits";
  else
    EXPECT_LE(worst_before, options.misfit_area_fraction + kEstimateSlack);

  const Segmentation after = segment(mesh, topology, options);
  for (const Surface& s : after.surfaces) {
    if (s.area < kPadArea) continue;
    EXPECT_LE(misfit_fraction(mesh, s, limit), options.misfit_area_fraction + kEstimateSlack)
        << to_string(s.type) << " of " << s.area * 1e4 << " cm^2, max error " << s.max_error * 1e3
        << " mm";
  }
  for (double sign : {-1.0, 1.0}) {
    const Surface* broad = nullptr;
    for (const Surface& s : after.surfaces)
      if (broad_face_share(mesh, s, sign) > 0.5 && (!broad || s.area > broad->area)) broad = &s;
    ASSERT_NE(broad, nullptr) << sign;
    EXPECT_EQ(broad->type, SurfaceType::kPlane) << sign;
    EXPECT_NEAR(broad->plane().normal.z(), sign, 0.02) << sign;
    // At least half the broad face's 114 x 84 mm flat part.
    EXPECT_GT(broad->area, 0.5 * 0.114 * 0.084) << sign;
  }
}

INSTANTIATE_TEST_SUITE_P(Cuts, RoundedBox, ::testing::Values(0, 3));
