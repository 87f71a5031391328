// Segmentation of real YCB scans, and the `segment` command.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/segment.hpp"
#include "test_support.hpp"

using namespace quadgrasp;
using quadgrasp::testing::run_cli;

namespace {

Segmentation segment_file(const std::string& path, const SegmentationOptions& options = {}) {
  const LoadedMesh loaded = load_mesh(path);
  return segment(loaded.mesh, compute_topology(loaded.mesh), options);
}

SegmentationOptions at_tolerance(double tolerance) {
  SegmentationOptions options;
  options.tolerance = tolerance;
  return options;
}

std::string describe(const Segmentation& s) {
  std::string text;
  for (const Surface& f : s.surfaces)
    text += to_string(f.type) + "(" + std::to_string(f.faces.size()) + ") ";
  return text;
}

}  // namespace

TEST(Ycb, SoupCanSideIsOneCylinderAlongTheLongAxis) {
  const Segmentation s = segment_file(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl"));
  ASSERT_FALSE(s.surfaces.empty());
  const Surface& side = s.surfaces[0];
  ASSERT_EQ(side.type, SurfaceType::kEllipticCylinder) << describe(s);
  // The can is 66 mm across (r = 33 mm). The orthogonal-distance fit of the side's vertices
  // gives 33.20 and 32.77 mm (mean 32.98): the scan is ~0.4 mm out of round. Bounds:
  // 33.2/32.9 mm +-0.2 mm
  // (the scan's lumps are +-0.4 mm around the axis).
  EXPECT_GT(side.radii()[0], 0.0330);
  EXPECT_LT(side.radii()[0], 0.0334);
  EXPECT_GT(side.radii()[1], 0.0327);
  EXPECT_LT(side.radii()[1], 0.0331);
  const double mean_radius = 0.5 * (side.radii()[0] + side.radii()[1]);
  EXPECT_GT(mean_radius, 0.0329);
  EXPECT_LT(mean_radius, 0.0332);
  // The fit agrees with the scan itself: the median distance of the side's vertices from the
  // fitted axis is within 0.1 mm of the mean radius (measured 0.04 mm).
  const LoadedMesh can = load_mesh(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl"));
  std::vector<double> distance;
  for (int f : side.faces)
    for (const Eigen::Vector3d& x : can.mesh.corners(f)) {
      const Eigen::Vector3d d = x - side.center;
      distance.push_back((d - d.dot(side.axis()) * side.axis()).norm());
    }
  std::nth_element(distance.begin(), distance.begin() + distance.size() / 2, distance.end());
  EXPECT_NEAR(distance[distance.size() / 2], mean_radius, 1e-4);
  EXPECT_NEAR(std::abs(side.axis().z()), 1.0, 0.01);  // the can stands along z
  EXPECT_GT(side.quadric_part().axis_max - side.quadric_part().axis_min,
            0.09);  // 101 mm tall, minus the rims
  EXPECT_TRUE(side.convex());
  EXPECT_GT(side.area, 0.018);
  // The two caps are planes with opposite normals along the axis.
  int caps = 0;
  for (const Surface& f : s.surfaces)
    if (f.type == SurfaceType::kPlane && f.area > 0.003 && std::abs(f.plane().normal.z()) > 0.99)
      ++caps;
  EXPECT_EQ(caps, 2) << describe(s);
}

TEST(Ycb, TennisBallIsOneSphere) {
  const std::string path = quadgrasp::testing::shared_mesh("ycb/056_tennis_ball/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  const Segmentation s = segment_file(path);
  ASSERT_EQ(s.surfaces.size(), 1u) << describe(s);
  ASSERT_EQ(s.surfaces[0].type, SurfaceType::kEllipsoid);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(s.surfaces[0].radii()[i], 0.032);
    EXPECT_LT(s.surfaces[0].radii()[i], 0.034);
  }
}

TEST(Ycb, CrackerBoxHasFourLargeOrthogonalPlanes) {
  const std::string path = quadgrasp::testing::shared_mesh("ycb/003_cracker_box/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  const Segmentation s = segment_file(path);
  std::vector<Eigen::Vector3d> normals;
  for (const Surface& f : s.surfaces)
    if (f.type == SurfaceType::kPlane && f.area > 0.008)
      normals.push_back(f.plane().normal);  // > 80 cm^2
  ASSERT_GE(normals.size(), 4u) << describe(s);
  constexpr double kParallel = 0.99, kPerpendicular = 0.1;  // |cos|: within ~8 and ~6 degrees
  for (size_t i = 0; i < normals.size(); ++i)
    for (size_t j = i + 1; j < normals.size(); ++j) {
      const double c = std::abs(normals[i].dot(normals[j]));
      EXPECT_TRUE(c > kParallel || c < kPerpendicular) << i << " " << j << " cos " << c;
    }
}

TEST(Ycb, MugSidesAreCylinders) {
  // YCB 025 mug: the outside is a cylinder although an ellipsoid 176/41/41 mm fits it better
  // (RMS 0.53 against 0.77 mm: a slight barrel); a long quadric within the tolerance of a
  // cylinder is a cylinder (SegmentationOptions::cylinder_min_axis_ratio). The inside is a
  // concave cylinder. Radii: the orthogonal-distance fits, measured 40.73/40.55 and
  // 39.99/39.72 mm; bounds +-0.3 mm. The two axes are parallel (within 2 degrees).
  const Segmentation s = segment_file(quadgrasp::testing::test_data("ycb/025_mug.obj"));
  ASSERT_GE(s.surfaces.size(), 2u);
  const Surface& outside = s.surfaces[0];
  const Surface& inside = s.surfaces[1];
  ASSERT_EQ(outside.type, SurfaceType::kEllipticCylinder) << describe(s);
  ASSERT_EQ(inside.type, SurfaceType::kEllipticCylinder) << describe(s);
  EXPECT_TRUE(outside.convex());
  EXPECT_FALSE(inside.convex());
  EXPECT_NEAR(outside.radii()[0], 0.04073, 0.0003);
  EXPECT_NEAR(outside.radii()[1], 0.04055, 0.0003);
  EXPECT_NEAR(inside.radii()[0], 0.03999, 0.0003);
  EXPECT_NEAR(inside.radii()[1], 0.03972, 0.0003);
  EXPECT_GT(std::abs(outside.axis().dot(inside.axis())), std::cos(2.0 * M_PI / 180.0));
  EXPECT_LE(outside.rms_error, kDefaultSegmentationTolerance);
}

TEST(Ycb, SpatulaBladeFacesStayTwoPlanesAtTwoMillimetres) {
  // YCB 033 spatula: the blade is about 2.7 mm thick, so at 2 mm both faces are within the
  // tolerance of its mid-plane; they face away from each other and stay two planes (the
  // folded-plane rule). Measured 79.1 and 78.1 cm^2, 0.39
  // degrees from opposite, 2.73 mm apart at the centroids.
  const std::string path = quadgrasp::testing::shared_mesh("ycb/033_spatula/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  const Segmentation s = segment_file(path, at_tolerance(0.002));
  std::vector<const Surface*> planes;
  for (const Surface& f : s.surfaces)
    if (f.type == SurfaceType::kPlane && f.area > 0.006) planes.push_back(&f);
  ASSERT_EQ(planes.size(), 2u) << describe(s);
  EXPECT_LT(planes[0]->plane().normal.dot(planes[1]->plane().normal),
            -std::cos(3.0 * M_PI / 180.0));
  const double gap = planes[0]->plane().offset - planes[0]->plane().normal.dot(planes[1]->center);
  EXPECT_GT(gap, 0.0015);
  EXPECT_LT(gap, 0.0045);
}

TEST(Ycb, CrackerBoxBroadFacesAreParallelPlanesAboutSixtyMillimetresApart) {
  const std::string path = quadgrasp::testing::shared_mesh("ycb/003_cracker_box/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(path);
  // One broad face (158 x 210 mm = 332 cm^2 each) is bent by several mm in the scan (plane RMS
  // 2.2 mm, max 5 mm). At 1.7 mm both come out whole: the two largest surfaces, planes (the
  // bent one a nearly flat quadric patch reported as its least-squares plane).
  const SegmentationOptions looser = at_tolerance(0.0017);
  const Segmentation s = segment_file(path, looser);
  ASSERT_GE(s.surfaces.size(), 2u);
  const Surface& a = s.surfaces[0];
  const Surface& b = s.surfaces[1];
  ASSERT_EQ(a.type, SurfaceType::kPlane) << describe(s);
  ASSERT_EQ(b.type, SurfaceType::kPlane) << describe(s);
  EXPECT_GT(a.area, 0.030);  // measured 335.8 and 323.1 cm^2
  EXPECT_GT(b.area, 0.030);
  // Opposite outward normals within 3 degrees (measured 1.64).
  EXPECT_LT(a.plane().normal.dot(b.plane().normal), -std::cos(3.0 * M_PI / 180.0));
  // The box is 60 mm thick; the scanned cardboard bulges out (71.8 mm at its widest): the
  // planes are 64.4 mm apart at their centroids. Bounds: 60 mm, -2/+10 mm.
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    const double gap = from->plane().offset - from->plane().normal.dot(to->center);
    EXPECT_GT(gap, 0.058);
    EXPECT_LT(gap, 0.070);
  }
  // The plane's errors are reported as they are, within the flatness rule's bound.
  for (const Surface* f : {&a, &b})
    EXPECT_LE(f->rms_error, looser.flat_plane_error_ratio * looser.tolerance);

  // At the default 1.5 mm the bent face does not fit one quadric within the tolerance (the
  // merge of its halves costs 1.58 mm): it is two planes, each within 4 degrees of opposite to
  // the flat face (measured 3.5 and 3.4: the halves of a bent roof), 300 cm^2 or more together.
  const Segmentation d = segment_file(path);
  ASSERT_FALSE(d.surfaces.empty());
  const Surface& flat = d.surfaces[0];
  ASSERT_EQ(flat.type, SurfaceType::kPlane) << describe(d);
  EXPECT_GT(flat.area, 0.030);
  double opposite_area = 0.0;
  int opposite_planes = 0;
  for (const Surface& f : d.surfaces) {
    if (f.area < 0.005 || f.plane().normal.dot(flat.plane().normal) > -std::cos(4.0 * M_PI / 180.0))
      continue;
    EXPECT_EQ(f.type, SurfaceType::kPlane) << describe(d);
    opposite_area += f.area;
    ++opposite_planes;
  }
  EXPECT_GT(opposite_area, 0.030) << describe(d);
  EXPECT_LE(opposite_planes, 2) << describe(d);
}

TEST(SegmentCommand, WritesDeterministicJsonAndAColouredMesh) {
  const std::string dir = quadgrasp::testing::temp_dir("segment_cli");
  const std::string mesh = quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl");
  const auto first =
      run_cli("segment " + mesh + " --out " + dir + "/a.json --colored " + dir + "/c.ply");
  ASSERT_EQ(first.exit_status, kExitOk) << first.err;
  const auto second = run_cli("segment " + mesh + " --out " + dir + "/b.json");
  ASSERT_EQ(second.exit_status, kExitOk) << second.err;
  const std::string a = quadgrasp::testing::read_file(dir + "/a.json");
  EXPECT_EQ(a, quadgrasp::testing::read_file(dir + "/b.json"));
  const nlohmann::json j = nlohmann::json::parse(a);
  EXPECT_EQ(j["mesh"]["faces"], 16380);
  EXPECT_DOUBLE_EQ(j["tolerance"].get<double>(), kDefaultSegmentationTolerance);
  ASSERT_GE(j["surfaces"].size(), 3u);
  const nlohmann::json& side = j["surfaces"][0];
  EXPECT_EQ(side["type"], "elliptic_cylinder");
  EXPECT_EQ(side["radii"].size(), 2u);
  EXPECT_EQ(side["axis"].size(), 3u);
  EXPECT_EQ(side["rotation"].size(), 3u);
  for (const char* key : {"id", "faces", "area", "rms_error", "max_error", "center", "convex",
                          "boundary_centroid", "neighbors"})
    EXPECT_TRUE(side.contains(key)) << key;
  for (const nlohmann::json& surface : j["surfaces"])
    if (surface["type"] == "plane") {
      EXPECT_TRUE(surface.contains("normal"));
      EXPECT_TRUE(surface.contains("offset"));
      EXPECT_FALSE(surface.contains("radii"));
    }
  const std::string ply = quadgrasp::testing::read_file(dir + "/c.ply");
  EXPECT_EQ(ply.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("element face 16380\n"), std::string::npos);
  EXPECT_NE(ply.find("element vertex 49140\n"), std::string::npos);
}

TEST(SegmentCommand, CutsAtASurfaceCount) {
  const std::string mesh = quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl");
  // 3: the cut at 2 joins a cap to the side, which does not fit where the pads go
  // (SegmentationOptions::misfit_*) and is reported as the two it joined; at 4 the tree's own
  // cut splits a cap, and every surface fits.
  const auto two = run_cli("segment " + mesh + " --surfaces 2");
  ASSERT_EQ(two.exit_status, kExitOk) << two.err;
  EXPECT_EQ(nlohmann::json::parse(two.out)["surfaces"].size(), 3u);
  const auto four = run_cli("segment " + mesh + " --surfaces 4");
  ASSERT_EQ(four.exit_status, kExitOk) << four.err;
  EXPECT_EQ(nlohmann::json::parse(four.out)["surfaces"].size(), 4u);
}

TEST(SegmentCommand, BadInputAndUsage) {
  const auto missing = run_cli("segment /nonexistent/mesh.stl");
  EXPECT_EQ(missing.exit_status, kExitInputError);
  EXPECT_NE(missing.err.find("/nonexistent/mesh.stl"), std::string::npos);
  const std::string mesh = quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl");
  EXPECT_EQ(run_cli("segment " + mesh + " --tolerance 0.001 --surfaces 3").exit_status, kExitUsage);
  EXPECT_EQ(run_cli("segment " + mesh + " --tolerance -1").exit_status, kExitUsage);
  EXPECT_EQ(run_cli("segment " + mesh + " --surfaces 0").exit_status, kExitUsage);
}
