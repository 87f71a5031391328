#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/mesh/weld.hpp"
#include "quadgrasp/output/mesh_export.hpp"
#include "test_support.hpp"

using namespace quadgrasp;
using quadgrasp::testing::shared_mesh;
using quadgrasp::testing::temp_dir;
using quadgrasp::testing::test_data;

namespace {

MeshReport report_of(const std::string& path, const LoadOptions& options = {}) {
  const LoadedMesh loaded = load_mesh(path, options);
  return describe_mesh(loaded, compute_topology(loaded.mesh));
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

TEST(LoadMesh, SoupCanStlAndPlyGiveIdenticalResults) {
  const MeshReport stl = report_of(test_data("ycb/005_tomato_soup_can.stl"));
  const MeshReport ply = report_of(test_data("ycb/005_tomato_soup_can.ply"));
  // The binary STL repeats every vertex per face: 3 x 16384 corners weld to ~8k vertices.
  EXPECT_EQ(stl.load.input_faces, 16384);
  EXPECT_EQ(stl.load.input_vertices, 3 * 16384);
  EXPECT_EQ(stl.vertices, ply.vertices);
  EXPECT_EQ(stl.faces, ply.faces);
  // The scan has two degenerate faces and one face-reverse fin; dropping them closes it.
  EXPECT_EQ(stl.load.degenerate_faces, 2);
  EXPECT_EQ(stl.load.duplicate_faces, 2);
  EXPECT_EQ(stl.faces, 16384 - 4);
  EXPECT_TRUE(stl.closed);
  EXPECT_TRUE(stl.watertight);
  EXPECT_EQ(stl.components, 1);
  EXPECT_EQ(stl.boundary_edges, 0);
  EXPECT_EQ(stl.nonmanifold_edges, 0);
  EXPECT_NEAR(stl.mass.volume, ply.mass.volume, 1e-12);
  EXPECT_LT((stl.mass.center_of_mass - ply.mass.center_of_mass).norm(), 1e-9);
  // A can of about 67.8 mm diameter and 101.9 mm height: a cylinder's volume
  // pi (0.0339)^2 0.1019 = 368 cm^3 less the rims and the scan's rounding; measured 319.4 cm^3.
  EXPECT_NEAR(stl.mass.volume, 319.36e-6, 0.05e-6);
  // The centre of mass sits on the can's axis, at half its height.
  const Eigen::Vector3d center = stl.bounding_box.center();
  EXPECT_NEAR(stl.mass.center_of_mass.z(), center.z(), 0.002);
  EXPECT_NEAR(stl.mass.center_of_mass.x(), center.x(), 0.002);
  EXPECT_NEAR(stl.mass.center_of_mass.y(), center.y(), 0.002);
  EXPECT_FALSE(stl.mass.approximate);
}

TEST(LoadMesh, MugObjWithMissingMtlMatchesItsStl) {
  const MeshReport obj = report_of(test_data("ycb/025_mug.obj"));
  EXPECT_EQ(obj.load.input_faces, 16384);
  EXPECT_TRUE(obj.watertight);
  EXPECT_EQ(obj.components, 1);
  EXPECT_GT(obj.mass.volume, 100e-6);
  EXPECT_LT(obj.mass.volume, 200e-6);
  const std::string stl_path = shared_mesh("ycb/025_mug/nontextured.stl");
  QUADGRASP_REQUIRE_SHARED(stl_path);
  const MeshReport stl = report_of(stl_path);
  EXPECT_EQ(obj.faces, stl.faces);
  EXPECT_EQ(obj.vertices, stl.vertices);
  EXPECT_NEAR(obj.mass.volume, stl.mass.volume, 1e-3 * stl.mass.volume);
  EXPECT_LT((obj.mass.center_of_mass - stl.mass.center_of_mass).norm(), 1e-5);
}

TEST(LoadMesh, EveryExportFormatRoundTripsABox) {
  const Eigen::Vector3d size(0.05, 0.03, 0.09);
  const TriangleMesh box = make_box(size, 2);
  const std::string dir = temp_dir("formats");
  for (const MeshFormat format :
       {MeshFormat::kStlBinary, MeshFormat::kStlAscii, MeshFormat::kPlyBinary,
        MeshFormat::kPlyAscii, MeshFormat::kObj, MeshFormat::kGlb, MeshFormat::kGltf}) {
    const std::string path = dir + "/box." + extension_of(format);
    export_mesh(box, path, format);
    const MeshReport r = report_of(path);
    SCOPED_TRACE(path);
    EXPECT_EQ(r.faces, box.face_count());
    EXPECT_EQ(r.vertices, box.vertex_count());
    EXPECT_TRUE(r.watertight);
    EXPECT_NEAR(r.mass.volume, size.prod(), 1e-6 * size.prod());
    EXPECT_LT(r.mass.center_of_mass.norm(), 1e-7);
  }
}

TEST(LoadMesh, OffWithPolygonsIsTriangulated) {
  const std::string path = temp_dir("off") + "/cube.off";
  // A unit cube in millimetres with quad faces.
  write_text(path,
             "OFF\n8 6 0\n0 0 0\n10 0 0\n10 10 0\n0 10 0\n0 0 10\n10 0 10\n10 10 10\n0 10 10\n"
             "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  LoadOptions options;
  options.unit = LengthUnit::kMillimetre;
  const MeshReport r = report_of(path, options);
  EXPECT_EQ(r.faces, 12);
  EXPECT_EQ(r.vertices, 8);
  EXPECT_TRUE(r.watertight);
  EXPECT_NEAR(r.mass.volume, 1e-6, 1e-15);
  EXPECT_LT((r.mass.center_of_mass - Eigen::Vector3d::Constant(0.005)).norm(), 1e-12);
  EXPECT_FALSE(r.load.unit_assumed);
  EXPECT_DOUBLE_EQ(r.load.scale_to_metres, 0.001);
}

TEST(LoadMesh, InsideOutMeshIsTurnedOutward) {
  const std::string path = temp_dir("inverted") + "/cube.obj";
  // Every face wound clockwise seen from outside.
  write_text(path,
             "v 0 0 0\nv 0.1 0 0\nv 0.1 0.1 0\nv 0 0.1 0\nv 0 0 0.1\nv 0.1 0 0.1\nv 0.1 0.1 0.1\n"
             "v 0 0.1 0.1\nf 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n");
  const LoadedMesh loaded = load_mesh(path);
  EXPECT_EQ(loaded.report.inverted_components, 1);
  EXPECT_EQ(loaded.report.flipped_faces, 12);
  const MeshReport r = describe_mesh(loaded, compute_topology(loaded.mesh));
  EXPECT_NEAR(r.mass.volume, 1e-3, 1e-9);  // Assimp reads coordinates as float
}

TEST(LoadMesh, ObjWithMissingMtlReadsThroughAPathWithDotDot) {
  // The shared corpus's layout that failed: Assimp retries the missing banana.mtl under
  // pieces of the path as long as its name plus one, here "../bullet3/", and opened the
  // directory "dir/ycb/../bullet3//../bullet3/" (the names matter).
  const std::string dir = temp_dir("dotdot");
  std::filesystem::create_directories(dir + "/ycb");
  std::filesystem::create_directories(dir + "/bullet3");
  write_text(dir + "/bullet3/banana.obj",
             "mtllib banana.mtl\nv 0 0 0\nv 0.1 0 0\nv 0.1 0.1 0\nv 0 0.1 0\nv 0 0 0.1\n"
             "v 0.1 0 0.1\nv 0.1 0.1 0.1\nv 0 0.1 0.1\nusemtl skin\nf 4 3 2 1\nf 5 6 7 8\n"
             "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const std::string dotted = dir + "/ycb/../bullet3/banana.obj";
  const LoadedMesh direct = load_mesh(dir + "/bullet3/banana.obj");
  const LoadedMesh through = load_mesh(dotted);
  EXPECT_EQ(through.mesh.face_count(), 12);
  EXPECT_EQ(through.mesh.vertices, direct.mesh.vertices);
  EXPECT_EQ(through.mesh.faces, direct.mesh.faces);
}

TEST(LoadMesh, OpenMeshGivesApproximateMassWithWarning) {
  const std::string path = temp_dir("open") + "/open_box.obj";
  // A cube missing its top face.
  write_text(path,
             "v 0 0 0\nv 0.1 0 0\nv 0.1 0.1 0\nv 0 0.1 0\nv 0 0 0.1\nv 0.1 0 0.1\nv 0.1 0.1 0.1\n"
             "v 0 0.1 0.1\nf 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const MeshReport r = report_of(path);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 4);
  EXPECT_TRUE(r.mass.approximate);
  bool warned = false;
  for (const std::string& w : r.warnings) warned |= w.find("open") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(LoadMesh, ImplausibleSizeWarnsAboutTheUnit) {
  const std::string path = temp_dir("mm") + "/box.stl";
  export_mesh(make_box({50, 30, 90}), path, MeshFormat::kStlBinary);  // millimetres as metres
  // No unit: refused, naming millimetres (the diagonal 0.11 m is the nearest to 0.2 m).
  try {
    load_mesh(path);
    ADD_FAILURE() << "a 111 m object without a unit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--unit mm"), std::string::npos) << e.what();
  }
  LoadOptions metres;
  metres.unit = LengthUnit::kMetre;
  const LoadedMesh as_metres = load_mesh(path, metres);
  ASSERT_FALSE(as_metres.report.warnings.empty());
  EXPECT_NE(as_metres.report.warnings.back().find("implausible"), std::string::npos);
  LoadOptions mm;
  mm.unit = LengthUnit::kMillimetre;
  const LoadedMesh as_mm = load_mesh(path, mm);
  EXPECT_TRUE(as_mm.report.warnings.empty());
  EXPECT_NEAR(bounding_box(as_mm.mesh).size().z(), 0.09, 1e-9);
}

TEST(LoadMesh, TopologyCountsNonManifoldAndComponents) {
  // Three triangles sharing one edge (a fan) plus a separate triangle.
  const std::vector<Eigen::Vector3d> p = {{0, 0, 0},   {0.1, 0, 0}, {0, 0.1, 0}, {0, -0.1, 0},
                                          {0, 0, 0.1}, {1, 1, 1},   {1.1, 1, 1}, {1, 1.1, 1}};
  const std::vector<Eigen::Vector3i> f = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {5, 6, 7}};
  LoadReport report;
  const TriangleMesh mesh = clean_mesh(p, f, false, report);
  const Topology topo = compute_topology(mesh);
  EXPECT_EQ(topo.nonmanifold_edges.size(), 1u);
  EXPECT_EQ(topo.component_count, 2);
  EXPECT_EQ(topo.boundary_edges.size(), 3u * 2 + 3);
  for (int face = 0; face < 3; ++face) {
    // Faces meeting at the non-manifold edge are not neighbours.
    EXPECT_EQ(topo.face_neighbors[static_cast<size_t>(face)][0], kNoNeighbor);
  }
}

TEST(LoadMesh, BadInputsThrowInputErrorNamingTheProblem) {
  const std::string dir = temp_dir("bad");
  auto expect_error = [](const std::string& path, const std::string& needle) {
    try {
      load_mesh(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error(dir + "/missing.stl", "no such file");
  expect_error(dir, "directory");
  write_text(dir + "/empty.stl", "");
  expect_error(dir + "/empty.stl", "empty");
  write_text(dir + "/mesh.foo", "hello");
  expect_error(dir + "/mesh.foo", "unknown mesh format");
  // A binary STL (its header does not name the format) under a name without an extension.
  std::filesystem::copy_file(quadgrasp::testing::test_data("ycb/005_tomato_soup_can.stl"),
                             dir + "/soup_can", std::filesystem::copy_options::overwrite_existing);
  expect_error(dir + "/soup_can", "no extension to say its format");
  write_text(dir + "/nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  expect_error(dir + "/nan.obj", "non-finite");
  write_text(dir + "/inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\ninf 1 0\n3 0 1 2\n");
  expect_error(dir + "/inf.off", "non-finite");
  write_text(dir + "/index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  expect_error(dir + "/index.obj", "index out of range");
  write_text(dir + "/degenerate.obj", "v 0 0 0\nv 1 0 0\nf 1 2 2\nf 1 1 1\n");
  expect_error(dir + "/degenerate.obj", "every face is degenerate");
  write_text(dir + "/lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  expect_error(dir + "/lines.obj", "no triangles");
  // A binary STL header claiming 10^9 triangles with none behind it.
  std::string stl(80, ' ');
  const unsigned count = 1000000000u;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  write_text(dir + "/huge.stl", stl);
  expect_error(dir + "/huge.stl", "cannot read mesh");
  write_text(dir + "/negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -5\n");
  expect_error(dir + "/negative.obj", "index out of range");
  // A PLY header promising 100 vertices and 50 faces, with two vertices behind it.
  write_text(dir + "/lying.ply",
             "ply\nformat ascii 1.0\nelement vertex 100\nproperty float x\nproperty float y\n"
             "property float z\nelement face 50\nproperty list uchar int vertex_indices\n"
             "end_header\n0 0 0\n1 0 0\n");
  expect_error(dir + "/lying.ply", "PLY header promises 100 vertex, 50 face");
}

TEST(LoadMesh, FaceLimitRefusesBigMeshesBeforeConverting) {
  auto limit_error = [](const std::string& path, long limit) -> std::string {
    LoadOptions options;
    options.max_faces = limit;
    try {
      load_mesh(path, options);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e.what();
    }
    return "";
  };
  // The soup can STL is binary with 16 384 triangles (16 380 after cleaning; the limit is on
  // the file's): refused from its header.
  const std::string can = test_data("ycb/005_tomato_soup_can.stl");
  EXPECT_NE(limit_error(can, 16383).find("16384 faces, more than the limit of 16383"),
            std::string::npos);
  EXPECT_EQ(limit_error(can, 16384), "");  // at the limit: loads
  EXPECT_EQ(limit_error(can, 0), "");      // 0: no limit
  // The mug OBJ is refused from the imported scene.
  const std::string mug = test_data("ycb/025_mug.obj");
  EXPECT_NE(limit_error(mug, 1000).find("more than the limit of 1000"), std::string::npos);
}

// The loader hands over the topology orienting computed only when no face was flipped, and
// then it is the mesh's own.
TEST(LoadMesh, TopologyFromTheLoaderIsTheMeshs) {
  const std::string dir = temp_dir("loader_topology");
  write_text(dir + "/inside_out.obj",
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 1 3 4\n");
  for (const std::string& path : {test_data("ycb/005_tomato_soup_can.stl"),
                                  test_data("ycb/025_mug.obj"), test_data("bad/open_sheet.obj"),
                                  test_data("bad/nonmanifold_fan.obj"), dir + "/inside_out.obj"}) {
    SCOPED_TRACE(path);
    LoadOptions options;
    options.unit = LengthUnit::kMillimetre;
    const LoadedMesh loaded = load_mesh(path, options);
    const Topology expected = compute_topology(loaded.mesh);
    EXPECT_EQ(loaded.topology.has_value(), loaded.report.flipped_faces == 0);
    if (!loaded.topology) continue;
    const Topology& t = *loaded.topology;
    EXPECT_EQ(t.face_neighbors, expected.face_neighbors);
    EXPECT_EQ(t.boundary_edges, expected.boundary_edges);
    EXPECT_EQ(t.nonmanifold_edges, expected.nonmanifold_edges);
    EXPECT_EQ(t.inconsistent_edges, expected.inconsistent_edges);
    EXPECT_EQ(t.face_component, expected.face_component);
    EXPECT_EQ(t.component_count, expected.component_count);
  }
}

// drop_bad_faces against the rule it implements, written plainly (a map from each vertex set
// to its first face), on random faces over few vertices: many copies, reversed copies (fins)
// and degenerate faces, in every order.
TEST(LoadMesh, DropBadFacesKeepsTheFirstCopyAndDropsFins) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int vertices = 3 + trial % 6;
    TriangleMesh mesh;
    for (int v = 0; v < vertices; ++v)
      mesh.vertices.emplace_back(std::cos(v), std::sin(2 * v), 0.1 * v * v);
    std::uniform_int_distribution<int> pick(0, vertices - 1);
    for (int f = 0; f < 40; ++f) mesh.faces.emplace_back(pick(random), pick(random), pick(random));

    std::map<std::array<int, 3>, int> first;
    std::vector<char> keep(mesh.faces.size(), 0), fin(mesh.faces.size(), 0);
    int degenerate = 0, duplicate = 0;
    auto parity = [](const Eigen::Vector3i& t) {
      return ((t[0] > t[1]) + (t[0] > t[2]) + (t[1] > t[2])) % 2;
    };
    for (int f = 0; f < mesh.face_count(); ++f) {
      const Eigen::Vector3i& t = mesh.faces[static_cast<size_t>(f)];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++degenerate;
        continue;
      }
      std::array<int, 3> key = {t[0], t[1], t[2]};
      std::sort(key.begin(), key.end());
      const auto [it, inserted] = first.emplace(key, f);
      if (inserted) {
        keep[static_cast<size_t>(f)] = 1;
        continue;
      }
      ++duplicate;
      if (parity(t) != parity(mesh.faces[static_cast<size_t>(it->second)]))
        fin[static_cast<size_t>(it->second)] = 1;
    }
    std::vector<Eigen::Vector3i> kept_faces;
    for (int f = 0; f < mesh.face_count(); ++f) {
      if (!keep[static_cast<size_t>(f)]) continue;
      if (fin[static_cast<size_t>(f)]) {
        ++duplicate;
        continue;
      }
      kept_faces.push_back(mesh.faces[static_cast<size_t>(f)]);
    }

    const CleanFacesResult cleaned = drop_bad_faces(mesh);
    EXPECT_EQ(cleaned.degenerate_faces, degenerate);
    EXPECT_EQ(cleaned.duplicate_faces, duplicate);
    ASSERT_EQ(cleaned.mesh.faces.size(), kept_faces.size());
    for (size_t f = 0; f < kept_faces.size(); ++f) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(cleaned.mesh.vertices[static_cast<size_t>(cleaned.mesh.faces[f][k])],
                  mesh.vertices[static_cast<size_t>(kept_faces[f][k])]);
      }
    }
  }
}
