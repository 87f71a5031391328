// The geometry toolbox against answers derived by hand: a unit cube (make_box), a sphere
// (make_uv_sphere), single triangles; and the BVH queries against a loop over every face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <vector>

#include "quadgrasp/geometry/closest_point_mesh.hpp"
#include "quadgrasp/geometry/closest_point_triangle.hpp"
#include "quadgrasp/geometry/convex_hull.hpp"
#include "quadgrasp/geometry/face_tree.hpp"
#include "quadgrasp/geometry/faces_in_box.hpp"
#include "quadgrasp/geometry/line_hits.hpp"
#include "quadgrasp/geometry/mesh_bvh.hpp"
#include "quadgrasp/geometry/point_in_mesh.hpp"
#include "quadgrasp/geometry/ray_convex.hpp"
#include "quadgrasp/geometry/ray_mesh.hpp"
#include "quadgrasp/geometry/ray_triangle.hpp"
#include "quadgrasp/mesh/primitives.hpp"

using namespace quadgrasp;

namespace {

const Eigen::Vector3d kA(0, 0, 0), kB(1, 0, 0), kC(0, 1, 0);  // right triangle in z = 0

std::vector<int> all_faces(const TriangleMesh& mesh) {
  std::vector<int> faces(static_cast<size_t>(mesh.face_count()));
  std::iota(faces.begin(), faces.end(), 0);
  return faces;
}

}  // namespace

TEST(RayTriangle, CrossingParameterAndMisses) {
  // From z = 2 down the z axis through (0.25, 0.25): t = 2 (unit direction), and t = -2 when
  // the direction is reversed (a line, not a ray).
  const Eigen::Vector3d o(0.25, 0.25, 2.0);
  EXPECT_NEAR(*line_triangle_intersection(o, {0, 0, -1}, kA, kB, kC), 2.0, 1e-15);
  EXPECT_NEAR(*line_triangle_intersection(o, {0, 0, 1}, kA, kB, kC), -2.0, 1e-15);
  // A direction of length 4: t in its units, 0.5.
  EXPECT_NEAR(*line_triangle_intersection(o, {0, 0, -4}, kA, kB, kC), 0.5, 1e-15);
  // Outside the hypotenuse (u + v = 1.2), and parallel to the plane.
  EXPECT_FALSE(line_triangle_intersection({0.6, 0.6, 2.0}, {0, 0, -1}, kA, kB, kC));
  EXPECT_FALSE(line_triangle_intersection(o, {1, 0, 0}, kA, kB, kC));
  // Exactly through a vertex: inside (the barycentric slack).
  EXPECT_NEAR(*line_triangle_intersection({1, 0, 1}, {0, 0, -1}, kA, kB, kC), 1.0, 1e-15);
}

TEST(LineHits, CubeCrossedTwiceAlongEveryAxis) {
  const TriangleMesh cube = make_box({1.0, 1.0, 1.0}, 3);  // centred, half-size 0.5
  const MeshBvh bvh = build_mesh_bvh(cube);
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d o(0.1, -0.2, 0.3);
    o[axis] = 0.0;
    const std::vector<LineHit> hits = intersect_line(bvh, o, Eigen::Vector3d::Unit(axis));
    ASSERT_EQ(hits.size(), 2u) << "axis " << axis;
    EXPECT_NEAR(hits[0].t, -0.5, 1e-12);
    EXPECT_NEAR(hits[1].t, 0.5, 1e-12);
    EXPECT_NEAR(hits[1].point[axis], 0.5, 1e-12);
  }
}

TEST(LineHits, BvhEqualsTheLoopOverEveryFace) {
  // Lines through a sphere's vertices (shared edges and vertices: merged) and generic ones.
  const TriangleMesh sphere = make_ellipsoid(Eigen::Vector3d::Constant(0.05), 24, 12);
  const MeshBvh bvh = build_mesh_bvh(sphere);
  const std::vector<int> faces = all_faces(sphere);
  int lines = 0;
  for (int i = 0; i < sphere.vertex_count(); i += 7) {
    const Eigen::Vector3d o = 0.3 * sphere.vertices[static_cast<size_t>(i)];
    const Eigen::Vector3d d = Eigen::Vector3d(0.3 + i, 1.0, -0.7 * i).normalized();
    const std::vector<LineHit> loop = intersect_line(sphere, faces, o, d);
    const std::vector<LineHit> tree = intersect_line(bvh, o, d);
    ASSERT_EQ(loop.size(), tree.size());
    for (size_t k = 0; k < loop.size(); ++k) {
      EXPECT_EQ(loop[k].t, tree[k].t);
      EXPECT_EQ(loop[k].face, tree[k].face);
    }
    // A line through the inside of a sphere meets it twice; its chord is 2 sqrt(r^2 - h^2).
    ASSERT_EQ(tree.size(), 2u);
    const double h = (o - o.dot(d) * d).norm();
    const double chord = 2.0 * std::sqrt(0.05 * 0.05 - h * h);
    EXPECT_NEAR(tree[1].t - tree[0].t, chord, 2e-3);  // the polygon lies inside the sphere
    ++lines;
  }
  EXPECT_GT(lines, 10);
}

TEST(LineHits, SelectedFacesOverBvhEqualTheLoopOverTheirList) {
  // The upper half of a sphere (faces whose centroid has z > 0) as the selection: each line
  // through the inside meets it as the list's loop does, and those are the whole mesh's hits
  // on the upper faces (one or two of them: a line leaves the upper half at most twice).
  const TriangleMesh sphere = make_ellipsoid(Eigen::Vector3d::Constant(0.05), 24, 12);
  const MeshBvh bvh = build_mesh_bvh(sphere);
  std::vector<int> upper;
  for (int f = 0; f < sphere.face_count(); ++f) {
    const auto [a, b, c] = sphere.corners(f);
    if ((a + b + c).z() > 0.0) upper.push_back(f);
  }
  const std::vector<bool> selected = face_selection(sphere.face_count(), upper);
  int lines = 0, hits = 0;
  for (int i = 0; i < sphere.vertex_count(); i += 7) {
    const Eigen::Vector3d o = 0.3 * sphere.vertices[static_cast<size_t>(i)];
    const Eigen::Vector3d d = Eigen::Vector3d(0.3 + i, 1.0, -0.7 * i).normalized();
    const std::vector<LineHit> loop = intersect_line(sphere, upper, o, d);
    const std::vector<LineHit> tree = intersect_line(bvh, selected, o, d);
    ASSERT_EQ(loop.size(), tree.size());
    for (size_t k = 0; k < loop.size(); ++k) {
      EXPECT_EQ(loop[k].t, tree[k].t);
      EXPECT_EQ(loop[k].face, tree[k].face);
      EXPECT_TRUE(selected[static_cast<size_t>(tree[k].face)]);
    }
    std::vector<LineHit> on_upper;
    for (const LineHit& h : intersect_line(bvh, o, d))
      if (selected[static_cast<size_t>(h.face)]) on_upper.push_back(h);
    ASSERT_EQ(on_upper.size(), tree.size());
    for (size_t k = 0; k < tree.size(); ++k) EXPECT_EQ(on_upper[k].t, tree[k].t);
    EXPECT_LE(tree.size(), 2u);
    hits += static_cast<int>(tree.size());
    ++lines;
  }
  EXPECT_GT(lines, 10);
  EXPECT_GT(hits, lines / 2);  // about half the crossings are on the upper half
}

TEST(RayMesh, FirstHitIsTheNearestInFront) {
  const MeshBvh bvh = build_mesh_bvh(make_box({1.0, 2.0, 4.0}, 2));
  // From inside, +z: the top face at z = 2.
  const std::optional<LineHit> up = first_ray_hit(bvh, {0.1, 0.2, 0.0}, {0, 0, 1});
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->t, 2.0, 1e-12);
  // From outside, toward the box along -x from x = 3: the face at x = 0.5, t = 2.5.
  const std::optional<LineHit> in = first_ray_hit(bvh, {3.0, 0.1, 0.1}, {-1, 0, 0});
  ASSERT_TRUE(in);
  EXPECT_NEAR(in->t, 2.5, 1e-12);
  // Pointing away: nothing.
  EXPECT_FALSE(first_ray_hit(bvh, {3.0, 0.1, 0.1}, {1, 0, 0}));
}

TEST(ClosestPointTriangle, VoronoiRegions) {
  // Above the face: the projection; beyond a vertex: the vertex; beside an edge: its foot.
  EXPECT_TRUE(closest_point_on_triangle({0.2, 0.3, 5.0}, kA, kB, kC)
                  .isApprox(Eigen::Vector3d(0.2, 0.3, 0.0), 1e-15));
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 1}, kA, kB, kC), kA);
  EXPECT_EQ(closest_point_on_triangle({3, -1, 0}, kA, kB, kC), kB);
  EXPECT_TRUE(closest_point_on_triangle({0.5, -2.0, 0.0}, kA, kB, kC)
                  .isApprox(Eigen::Vector3d(0.5, 0.0, 0.0), 1e-15));
  // Beyond the hypotenuse x + y = 1: the foot at (0.5, 0.5).
  EXPECT_TRUE(closest_point_on_triangle({1.0, 1.0, 0.0}, kA, kB, kC)
                  .isApprox(Eigen::Vector3d(0.5, 0.5, 0.0), 1e-15));
}

TEST(ClosestPointMesh, CubeDistancesAndTheLoop) {
  const TriangleMesh cube = make_box({0.04, 0.04, 0.04}, 2);
  const MeshBvh bvh = build_mesh_bvh(cube);
  EXPECT_NEAR(closest_point_on_mesh(bvh, {0.0, 0.0, 0.05}).distance, 0.03, 1e-12);
  EXPECT_NEAR(closest_point_on_mesh(bvh, {0.03, 0.03, 0.0}).distance, std::sqrt(2.0) * 0.01, 1e-12);
  EXPECT_NEAR(closest_point_on_mesh(bvh, {0.0, 0.0, 0.0}).distance, 0.02, 1e-12);
  const MeshPoint corner = closest_point_on_mesh(bvh, {1.0, 1.0, 1.0});
  EXPECT_TRUE(corner.point.isApprox(Eigen::Vector3d::Constant(0.02), 1e-12));
  EXPECT_NEAR(corner.distance, std::sqrt(3.0) * 0.98, 1e-12);
  // Against the loop over every face, on a sphere, face index included (ties: lowest).
  const TriangleMesh sphere = make_ellipsoid(Eigen::Vector3d::Constant(0.05), 20, 10);
  const MeshBvh tree = build_mesh_bvh(sphere);
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d p(0.003 * i - 0.06, 0.07 * std::sin(i), 0.05 * std::cos(3.0 * i));
    double best = std::numeric_limits<double>::infinity();
    int best_face = -1;
    for (int f = 0; f < sphere.face_count(); ++f) {
      const auto [a, b, c] = sphere.corners(f);
      const double d = (closest_point_on_triangle(p, a, b, c) - p).squaredNorm();
      if (d < best) best = d, best_face = f;
    }
    const MeshPoint q = closest_point_on_mesh(tree, p);
    EXPECT_EQ(q.distance, std::sqrt(best));
    EXPECT_EQ(q.face, best_face);
  }
  EXPECT_EQ(closest_point_on_mesh(MeshBvh(), {0, 0, 0}).face, -1);
}

TEST(PointInMesh, CubeAndSphere) {
  const MeshBvh cube = build_mesh_bvh(make_box({1.0, 1.0, 1.0}, 4));
  EXPECT_TRUE(point_in_mesh(cube, {0.0, 0.0, 0.0}));  // the centre: a grid vertex's line
  EXPECT_TRUE(point_in_mesh(cube, {0.49, -0.49, 0.3}));
  EXPECT_FALSE(point_in_mesh(cube, {0.51, 0.0, 0.0}));
  EXPECT_FALSE(point_in_mesh(cube, {-0.2, 0.0, 3.0}));  // outside the box: no ray cast
  const MeshBvh sphere = build_mesh_bvh(make_ellipsoid(Eigen::Vector3d::Constant(1.0), 32, 16));
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p(std::sin(1.3 * i), std::cos(0.7 * i), std::sin(2.1 * i + 1.0));
    const double r = p.norm();
    // The polygon lies between radius cos(pi/16) and 1: skip that shell.
    if (r > 0.97 && r < 1.0) continue;
    EXPECT_EQ(point_in_mesh(sphere, p), r < 0.97) << p.transpose();
  }
}

TEST(ConvexHull, CubeVolumeAndFacets) {
  // The 8 corners of a 1 x 2 x 3 box and its centre: volume 6, every facet's offset the
  // half-size along its normal.
  Eigen::MatrixXd points(3, 9);
  int k = 0;
  for (double x : {-0.5, 0.5})
    for (double y : {-1.0, 1.0})
      for (double z : {-1.5, 1.5}) points.col(k++) = Eigen::Vector3d(x, y, z);
  points.col(8).setZero();
  const HalfspaceHull hull = convex_hull(points, /*with_volume=*/true);
  ASSERT_TRUE(hull.full_dimensional);
  EXPECT_NEAR(hull.volume, 6.0, 1e-12);
  for (int f = 0; f < hull.facet_count(); ++f) {
    const Eigen::Vector3d n = hull.normals.col(f);
    const double expected = 0.5 * std::abs(n.x()) + 1.0 * std::abs(n.y()) + 1.5 * std::abs(n.z());
    EXPECT_NEAR(hull.offsets[f], expected, 1e-12);
  }
  EXPECT_EQ(convex_hull(points).volume, 0.0);  // not asked for
}

TEST(RayConvex, EntersACubeWhereItsFaceIs) {
  // The cube |x|, |y|, |z| <= 0.5 as six half-spaces n . x - 0.5 <= 0.
  std::vector<Eigen::Vector4d> cube;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector4d p = Eigen::Vector4d::Zero();
      p[axis] = sign;
      p[3] = -0.5;
      cube.push_back(p);
    }
  const std::optional<double> hit =
      ray_convex_entry(cube, Eigen::Vector3d(-2.0, 0.1, 0.2), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 1.5, 1e-15);
  EXPECT_EQ(ray_convex_entry(cube, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 0.0);
  // Parallel to the faces it crosses, outside the slab of x: a miss; pointing away: a miss.
  EXPECT_FALSE(ray_convex_entry(cube, Eigen::Vector3d(0.6, 0.0, -2.0), Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(ray_convex_entry(cube, Eigen::Vector3d(-2.0, 0.0, 0.0), -Eigen::Vector3d::UnitX()));
}

TEST(FacesInBox, NearKeepsEveryFaceMeetingBothTheBoxAndTheBall) {
  // Pad-sized boxes about points spread over the 50 mm sphere, each with a ball half its own
  // circumscribed one: the result lies within the box's faces, holds every face of it that
  // comes within the ball (closest point, a second method), and the ball prunes some.
  const TriangleMesh sphere = make_ellipsoid(Eigen::Vector3d::Constant(0.05), 24, 12);
  const MeshBvh bvh = build_mesh_bvh(sphere);
  const Eigen::Vector3d half(0.010, 0.009, 0.003);
  const double radius = 0.5 * half.norm();
  int pruned = 0;
  for (int i = 0; i < sphere.vertex_count(); i += 5) {
    const Eigen::Vector3d p = sphere.vertices[static_cast<size_t>(i)];
    const std::vector<int> box = faces_in_box(bvh, p - half, p + half);
    const std::vector<int> near = faces_in_box_near(bvh, p - half, p + half, p, radius);
    EXPECT_TRUE(std::includes(box.begin(), box.end(), near.begin(), near.end())) << i;
    EXPECT_TRUE(std::is_sorted(near.begin(), near.end())) << i;
    for (int f : box) {
      const auto [a, b, c] = sphere.corners(f);
      if ((closest_point_on_triangle(p, a, b, c) - p).norm() <= radius) {
        EXPECT_TRUE(std::binary_search(near.begin(), near.end(), f)) << i << " face " << f;
      }
    }
    pruned += near.size() < box.size() ? 1 : 0;
  }
  EXPECT_GT(pruned, 10);
}

TEST(FacesInBox, BvhEqualsTheLoopOverEveryFace) {
  // A sphere of radius 50 mm (24 x 12 UV): boxes of pad size (20 x 18 x 6 mm) and long
  // prisms (20 x 18 x 60 mm) about points spread over and beyond it, boxes touching a face's
  // box at a single coordinate, an empty box and one around everything.
  const TriangleMesh sphere = make_ellipsoid(Eigen::Vector3d::Constant(0.05), 24, 12);
  const MeshBvh bvh = build_mesh_bvh(sphere);
  auto loop = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    std::vector<int> out;
    for (int f = 0; f < sphere.face_count(); ++f) {
      const auto [a, b, c] = sphere.corners(f);
      const Eigen::Vector3d flo = a.cwiseMin(b).cwiseMin(c), fhi = a.cwiseMax(b).cwiseMax(c);
      if ((flo.array() <= hi.array()).all() && (fhi.array() >= lo.array()).all()) out.push_back(f);
    }
    return out;
  };
  int nonempty = 0;
  for (int i = 0; i < sphere.vertex_count(); i += 5) {
    const Eigen::Vector3d p = (0.8 + 0.1 * (i % 5)) * sphere.vertices[static_cast<size_t>(i)];
    for (const Eigen::Vector3d& half :
         {Eigen::Vector3d(0.010, 0.009, 0.003), Eigen::Vector3d(0.010, 0.009, 0.030)}) {
      const std::vector<int> tree = faces_in_box(bvh, p - half, p + half);
      EXPECT_EQ(tree, loop(p - half, p + half)) << "vertex " << i;
      nonempty += tree.empty() ? 0 : 1;
    }
  }
  EXPECT_GT(nonempty, 10);
  // A box whose lower x is exactly a face's largest x still meets it (closed boxes).
  const auto [a, b, c] = sphere.corners(7);
  const double x_max = std::max({a.x(), b.x(), c.x()});
  const Eigen::Vector3d lo(x_max, -1.0, -1.0), hi(x_max + 0.001, 1.0, 1.0);
  const std::vector<int> touching = faces_in_box(bvh, lo, hi);
  EXPECT_EQ(touching, loop(lo, hi));
  EXPECT_TRUE(std::binary_search(touching.begin(), touching.end(), 7));
  // Nothing in an inverted box; every face in a box around the mesh.
  EXPECT_TRUE(faces_in_box(bvh, Eigen::Vector3d::Constant(0.01), Eigen::Vector3d::Zero()).empty());
  EXPECT_EQ(faces_in_box(bvh, Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Constant(1.0)),
            all_faces(sphere));
}

// The face tree holds every face once, in leaves of at most kFaceTreeLeaf, each node's box and
// normal box bounding its faces' corners and unit normals; a branch-and-bound search for the
// face nearest a point (bound: the box's distance) finds the loop's nearest corner.
TEST(FaceTree, LeavesPartitionTheFacesAndBoxesBoundThem) {
  const TriangleMesh mesh = make_ellipsoid(Eigen::Vector3d(0.04, 0.03, 0.05), 40, 20);
  const FaceTree tree(mesh);
  std::vector<int> seen(static_cast<size_t>(mesh.face_count()), 0);
  // Each node's faces: a leaf's own, an inner node's its children's (children come later).
  const auto& nodes = tree.nodes();
  for (size_t i = nodes.size(); i-- > 0;) {
    const FaceTree::Node& n = nodes[i];
    if (n.count == 0) continue;
    EXPECT_LE(n.count, kFaceTreeLeaf);
    for (int k = n.first; k < n.first + n.count; ++k) {
      const int f = tree.faces()[static_cast<size_t>(k)];
      ++seen[static_cast<size_t>(f)];
      for (const Eigen::Vector3d& p : mesh.corners(f)) {
        EXPECT_TRUE((p.array() >= n.lo.array()).all() && (p.array() <= n.hi.array()).all());
      }
      const Eigen::Vector3d normal = face_normal(mesh, f);
      EXPECT_TRUE((normal.array() >= n.normal_lo.array()).all() &&
                  (normal.array() <= n.normal_hi.array()).all());
    }
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    const FaceTree::Node& n = nodes[i];
    if (n.count > 0) continue;
    for (int c : {n.first, n.first + 1}) {
      const FaceTree::Node& child = nodes[static_cast<size_t>(c)];
      EXPECT_TRUE((child.lo.array() >= n.lo.array()).all() &&
                  (child.hi.array() <= n.hi.array()).all());
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  const Eigen::Vector3d point(0.05, 0.01, -0.02);
  double loop = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.face_count(); ++f)
    for (const Eigen::Vector3d& p : mesh.corners(f)) loop = std::min(loop, (p - point).norm());
  double best = std::numeric_limits<double>::infinity();
  int visited = 0;
  tree.search(
      [&](const FaceTree::Node& n) {
        return (point.cwiseMax(n.lo).cwiseMin(n.hi) - point).norm();  // the box's distance
      },
      [&](int f) {
        ++visited;
        for (const Eigen::Vector3d& p : mesh.corners(f)) best = std::min(best, (p - point).norm());
        return best;
      },
      std::numeric_limits<double>::infinity());
  EXPECT_EQ(best, loop);
  EXPECT_LT(visited, mesh.face_count() / 10);  // the bound pruned most of the tree
}
