#include "quadgrasp/simulation/local_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include <Eigen/Eigenvalues>

#include "quadgrasp/geometry/closest_point_mesh.hpp"
#include "quadgrasp/geometry/convex_hull.hpp"
#include "quadgrasp/geometry/line_hits.hpp"
#include "quadgrasp/geometry/ray_convex.hpp"
#include "quadgrasp/geometry/ray_mesh.hpp"

namespace quadgrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A piece holds at most this many mesh vertices (twice as many once swept): V-HACD's default
// m_maxNumVerticesPerCH, a size MuJoCo's convex collision handles quickly.
constexpr size_t kMaxPieceVertices = 64;
// Rays for the wall thickness start this far inside the face (m), so they do not meet it.
constexpr double kRayStart = 1e-6;
// Thinner pieces are left out (m): below this a swept piece is numerically a sheet, which
// MuJoCo's mesh compiler rejects (the pad check then reports the uncovered pad).
constexpr double kMinPartThickness = 2e-4;
// Spacing of the rays that find base parts standing out near the fingers (m): finer than the
// smallest part a 32-part decomposition of a hand-sized object makes.
constexpr double kStandOutRaySpacing = 0.001;
// Hull vertices within this distance of a facet's plane belong to that facet (m).
constexpr double kOnPlane = 1e-7;
constexpr double kDegenerateArea = 1e-14;  // m^2 (twice the area): a face without a normal
// At most this many pieces under one pad once split to follow the mesh (faithful_pieces). A
// slab of chord c on a curve of radius R stands out by its sagitta c^2 / (8 R); 8 x 8 pieces
// over the franka footprint (29 x 27 mm with the held displacement) have c ~ 3.6 mm, so at
// half the part tolerance (0.75 mm) they follow radii down to ~2.2 mm in both directions,
// far tighter than a wall a 20 mm pad grips. Past it the pieces stay as they are and the pad
// check reports the distance.
constexpr int kMaxPiecesPerPad = 64;
// Spread of the pieces' face normals (squared sine) below which a piece is flat: it is then
// split along the spread of its faces instead.
constexpr double kFlatNormalSpread = 1e-12;

struct PadFrame {
  Eigen::Vector3d origin_plane_normal;  // d, from the pad toward the object (unit)
  double pad_x = 0.0;                   // the pad surface's TCP-frame x
  int side = 1;
};

// Candidate faces under one pad, sorted by their nearest depth from the pad, then index.
std::vector<int> faces_under_pad(const TriangleMesh& mesh, const Eigen::Isometry3d& tcp,
                                 const Gripper& g, const PadFrame& pad, double depth_limit,
                                 double margin) {
  const Eigen::Isometry3d to_tcp = tcp.inverse();
  const double half_y = 0.5 * g.pad_width + margin, half_z = 0.5 * g.pad_height + margin;
  std::vector<std::pair<double, int>> found;
  for (int f = 0; f < mesh.face_count(); ++f) {
    const Eigen::Vector3d area = face_area_vector(mesh, f);
    if (area.norm() < kDegenerateArea) continue;
    if (area.dot(pad.origin_plane_normal) >= 0.0) continue;  // faces away from the pad
    double min_depth = kInf, max_depth = -kInf;
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf), hi = -lo;
    for (const Eigen::Vector3d& p : mesh.corners(f)) {
      const Eigen::Vector3d q = to_tcp * p;
      const double depth = pad.side * (pad.pad_x - q.x());
      min_depth = std::min(min_depth, depth);
      max_depth = std::max(max_depth, depth);
      lo = lo.cwiseMin(q.tail<2>());
      hi = hi.cwiseMax(q.tail<2>());
    }
    if (max_depth < 0.0 || min_depth > depth_limit) continue;
    if (hi.x() < -half_y || lo.x() > half_y || hi.y() < -half_z || lo.y() > half_z) continue;
    found.emplace_back(min_depth, f);
  }
  std::sort(found.begin(), found.end());
  std::vector<int> faces;
  for (const auto& [depth, f] : found) faces.push_back(f);
  return faces;
}

// Edge-connected pieces of the faces, each convex within `bulge` (every vertex of a piece at
// most that far outside the plane of every face of it), grown breadth-first from the nearest
// unassigned face in the given order (deterministic).
std::vector<std::vector<int>> convex_pieces(const TriangleMesh& mesh, const std::vector<int>& faces,
                                            double bulge) {
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;  // edge -> positions in `faces`
  for (size_t i = 0; i < faces.size(); ++i) {
    const Eigen::Vector3i& t = mesh.faces[static_cast<size_t>(faces[i])];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(i));
    }
  }
  std::vector<Eigen::Vector4d> planes(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    const Eigen::Vector3d n = face_area_vector(mesh, faces[i]).normalized();
    planes[i] << n, -n.dot(mesh.corners(faces[i])[0]);
  }
  std::vector<bool> assigned(faces.size(), false);
  std::vector<std::vector<int>> pieces;
  for (size_t seed = 0; seed < faces.size(); ++seed) {
    if (assigned[seed]) continue;
    std::vector<int> members = {static_cast<int>(seed)};
    std::set<int> vertices;
    for (int k = 0; k < 3; ++k) vertices.insert(mesh.faces[static_cast<size_t>(faces[seed])][k]);
    assigned[seed] = true;
    std::deque<int> queue = {static_cast<int>(seed)};
    auto fits = [&](int candidate) {
      const Eigen::Vector3i& t =
          mesh.faces[static_cast<size_t>(faces[static_cast<size_t>(candidate)])];
      std::vector<int> fresh;
      for (int k = 0; k < 3; ++k)
        if (!vertices.count(t[k])) fresh.push_back(t[k]);
      if (vertices.size() + fresh.size() > kMaxPieceVertices) return false;
      const Eigen::Vector4d& own = planes[static_cast<size_t>(candidate)];
      for (int v : vertices)
        if (own.head<3>().dot(mesh.vertices[static_cast<size_t>(v)]) + own[3] > bulge) return false;
      for (int m : members)
        for (int v : fresh) {
          const Eigen::Vector4d& p = planes[static_cast<size_t>(m)];
          if (p.head<3>().dot(mesh.vertices[static_cast<size_t>(v)]) + p[3] > bulge) return false;
        }
      return true;
    };
    while (!queue.empty()) {
      const int current = queue.front();
      queue.pop_front();
      const Eigen::Vector3i& t =
          mesh.faces[static_cast<size_t>(faces[static_cast<size_t>(current)])];
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        for (int next : edge_faces[{std::min(a, b), std::max(a, b)}]) {
          if (assigned[static_cast<size_t>(next)] || !fits(next)) continue;
          assigned[static_cast<size_t>(next)] = true;
          members.push_back(next);
          const Eigen::Vector3i& u =
              mesh.faces[static_cast<size_t>(faces[static_cast<size_t>(next)])];
          for (int j = 0; j < 3; ++j) vertices.insert(u[j]);
          queue.push_back(next);
        }
      }
    }
    std::vector<int> piece;
    for (int m : members) piece.push_back(faces[static_cast<size_t>(m)]);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// The piece swept inward along d by the wall thickness under it (rays from its faces'
// centroids to the mesh's far side), at most max_depth.
std::optional<ConvexPart> swept_piece(const MeshBvh& bvh, const std::vector<int>& piece,
                                      const Eigen::Vector3d& d, double max_depth) {
  const TriangleMesh& mesh = bvh.mesh();
  double depth = max_depth;
  std::set<int> ids;
  for (int f : piece) {
    const auto c = mesh.corners(f);
    const Eigen::Vector3d centroid = (c[0] + c[1] + c[2]) / 3.0;
    if (const std::optional<LineHit> hit = first_ray_hit(bvh, centroid + kRayStart * d, d))
      depth = std::min(depth, hit->t + kRayStart);
    for (int k = 0; k < 3; ++k) ids.insert(mesh.faces[static_cast<size_t>(f)][k]);
  }
  // And from the vertices the sweep moves: where the wall thins toward a rim, a vertex's
  // swept copy would otherwise come out of the far side.
  for (int v : ids) {
    const Eigen::Vector3d& p = mesh.vertices[static_cast<size_t>(v)];
    if (const std::optional<LineHit> hit = first_ray_hit(bvh, p + kRayStart * d, d);
        hit && hit->t + kRayStart >= kMinPartThickness)
      depth = std::min(depth, hit->t + kRayStart);
  }
  if (depth < kMinPartThickness) return std::nullopt;
  std::vector<Eigen::Vector3d> points;
  for (int v : ids) {
    points.push_back(mesh.vertices[static_cast<size_t>(v)]);
    points.push_back(mesh.vertices[static_cast<size_t>(v)] + depth * d);
  }
  return convex_part_of(points);
}

// How far the part stands out of the object: on lines along d over its shadow (a grid at
// `spacing` m, cell centres), the largest distance to the mesh of a point of the part that
// lies outside the object (where the line is out of the mesh's solid: between crossing
// pairs, by parity). Lines crossing the mesh an odd number of times (a grazing line, an open
// mesh) say nothing and are skipped.
double part_stand_out(const MeshBvh& bvh, const ConvexPart& part, const Eigen::Vector3d& d,
                      double spacing) {
  const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf), hi = -lo;
  double t_lo = kInf, t_hi = -kInf;
  for (const Eigen::Vector3d& p : part.vertices) {
    const Eigen::Vector2d q(p.dot(u), p.dot(v));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    t_lo = std::min(t_lo, p.dot(d));
    t_hi = std::max(t_hi, p.dot(d));
  }
  const double reach = t_hi - t_lo + 1.0;  // m, origins this far outside the part along d
  const int nu = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / spacing)));
  const int nv = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / spacing)));
  double worst = 0.0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = lo.x() + (hi.x() - lo.x()) * (i + 0.5) / nu;
      const double b = lo.y() + (hi.y() - lo.y()) * (j + 0.5) / nv;
      const Eigen::Vector3d on_line = a * u + b * v + t_lo * d;  // t = 0 at the part's front
      const std::optional<double> entry = ray_convex_entry(part.planes, on_line - reach * d, d);
      const std::optional<double> back = ray_convex_entry(part.planes, on_line + reach * d, -d);
      if (!entry || !back) continue;
      const double t_in = *entry - reach, t_out = reach - *back;
      const std::vector<LineHit> hits = intersect_line(bvh, on_line, d);
      if (hits.size() % 2 != 0) continue;
      // Points of [t_in, t_out] outside the solid: its ends and the middles of the gaps
      // between solid intervals within it; each measured by its distance to the surface.
      std::vector<double> outside;
      auto in_solid = [&](double t) {
        for (size_t k = 0; k + 1 < hits.size(); k += 2)
          if (t >= hits[k].t && t <= hits[k + 1].t) return true;
        return false;
      };
      for (double t : {t_in, t_out})
        if (!in_solid(t)) outside.push_back(t);
      for (size_t k = 1; k + 1 < hits.size(); k += 2) {
        const double mid = 0.5 * (hits[k].t + hits[k + 1].t);
        if (mid > t_in && mid < t_out) outside.push_back(mid);
      }
      for (double t : outside)
        worst = std::max(worst, closest_point_on_mesh(bvh, on_line + t * d).distance);
    }
  return worst;
}

// The two halves of a piece, split across the direction (normal to d) in which its faces'
// normals turn most (where a curved patch's hull leaves the surface), or, for a flat piece,
// in which its faces spread most: at the median of the faces' centroids along it (ties by
// face index).
std::array<std::vector<int>, 2> split_piece(const TriangleMesh& mesh, const std::vector<int>& piece,
                                            const Eigen::Vector3d& d) {
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - d * d.transpose();
  auto principal = [&](auto value_of) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double total = 0.0;
    for (int f : piece) {
      const double w = face_area_vector(mesh, f).norm();
      mean += w * value_of(f);
      total += w;
    }
    mean /= total;
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (int f : piece) {
      const Eigen::Vector3d r = value_of(f) - mean;
      c += face_area_vector(mesh, f).norm() * r * r.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c / total);
    return std::pair<double, Eigen::Vector3d>(eig.eigenvalues()(2), eig.eigenvectors().col(2));
  };
  auto centroid = [&](int f) {
    const auto c = mesh.corners(f);
    return Eigen::Vector3d(across * (c[0] + c[1] + c[2]) / 3.0);
  };
  auto [spread, axis] = principal(
      [&](int f) { return Eigen::Vector3d(across * face_area_vector(mesh, f).normalized()); });
  if (spread < kFlatNormalSpread) axis = principal(centroid).second;
  std::vector<std::pair<double, int>> order;
  for (int f : piece) order.emplace_back(centroid(f).dot(axis), f);
  std::sort(order.begin(), order.end());
  std::array<std::vector<int>, 2> halves;
  for (size_t k = 0; k < order.size(); ++k)
    halves[2 * k < order.size() ? 0 : 1].push_back(order[k].second);
  return halves;
}

// The pieces swept (swept_piece), each split in two (split_piece) while its part stands out
// of the object by more than `stand_out` (part_stand_out), breadth-first, until at most
// kMaxPiecesPerPad: a concave patch, whose hull bridges it, becomes slabs that follow it, and
// a convex one swept through a thin wall stops bridging the wall's concave far side.
std::vector<ConvexPart> faithful_pieces(const MeshBvh& bvh,
                                        const std::vector<std::vector<int>>& pieces,
                                        const Eigen::Vector3d& d, double max_depth,
                                        double stand_out) {
  std::deque<std::vector<int>> pending(pieces.begin(), pieces.end());
  int count = static_cast<int>(pieces.size());
  std::vector<ConvexPart> out;
  while (!pending.empty()) {
    std::vector<int> piece = std::move(pending.front());
    pending.pop_front();
    std::optional<ConvexPart> part = swept_piece(bvh, piece, d, max_depth);
    if (!part) continue;
    if (piece.size() > 1 && count < kMaxPiecesPerPad &&
        part_stand_out(bvh, *part, d, kStandOutRaySpacing) > stand_out) {
      for (std::vector<int>& half : split_piece(bvh.mesh(), piece, d))
        pending.push_back(std::move(half));
      ++count;
      continue;
    }
    out.push_back(std::move(*part));
  }
  return out;
}

struct StandOutRay {
  Eigen::Vector3d origin;
  double t_mesh = kInf;    // where it meets the mesh (m along d; +inf: misses)
  bool under_pad = false;  // within the pad's footprint plus the margin (where pieces are)
};

// Whether the base part is left out: it stands out of the mesh by more than `tolerance` on a
// ray from the pad's or the finger's face toward the object, or it reaches into the layer
// the pieces stand for under a pad (within `depth` behind the mesh), where it would only add
// a second, less faithful set of contacts.
bool left_out(const ConvexPart& part, const std::vector<StandOutRay>& rays,
              const Eigen::Vector3d& d, double tolerance, double depth) {
  for (const StandOutRay& r : rays) {
    const std::optional<double> t = ray_convex_entry(part.planes, r.origin, d);
    if (!t) continue;
    if (*t < r.t_mesh - tolerance) return true;
    if (r.under_pad && *t < r.t_mesh + depth) return true;
  }
  return false;
}

// Ray origins on the palm's front face (the fingers' root plane, gripper_boxes' palm), a
// grid at `spacing` over its x-y extent, in the object frame.
std::vector<Eigen::Vector3d> palm_ray_origins(const Gripper& g, const Eigen::Isometry3d& tcp,
                                              double spacing) {
  const double root_z = 0.5 * g.pad_height - g.finger_length;
  const double half_x = 0.5 * g.palm_size.x(), half_y = 0.5 * g.palm_size.y();
  const int nx = std::max(2, static_cast<int>(std::ceil(2 * half_x / spacing)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil(2 * half_y / spacing)) + 1);
  std::vector<Eigen::Vector3d> origins;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      origins.push_back(tcp * Eigen::Vector3d(-half_x + 2 * half_x * i / (nx - 1.0),
                                              -half_y + 2 * half_y * j / (ny - 1.0), root_z));
  return origins;
}

}  // namespace

PalmClearance palm_clearance(const MeshBvh& mesh, const ConvexDecomposition& parts,
                             const Gripper& g, const Eigen::Isometry3d& tcp, double spacing,
                             double tolerance) {
  PalmClearance out{kInf, kInf, 0.0, kInf};
  const Eigen::Vector3d d = tcp.linear().col(2);  // approach: from the palm toward the object
  for (const Eigen::Vector3d& origin : palm_ray_origins(g, tcp, spacing)) {
    const std::optional<LineHit> hit = first_ray_hit(mesh, origin, d);
    const double t_mesh = hit ? hit->t : kInf;
    const double t_parts = ray_parts_entry(parts, origin, d);
    out.mesh = std::min(out.mesh, t_mesh);
    out.parts = std::min(out.parts, t_parts);
    if (t_parts < t_mesh && t_mesh < kInf)
      out.stand_out = std::max(out.stand_out, t_mesh - t_parts);
    if (t_parts < t_mesh - tolerance)
      out.standing_out_gap = std::min(out.standing_out_gap, t_parts);
  }
  return out;
}

std::optional<ConvexPart> convex_part_of(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return std::nullopt;
  Eigen::MatrixXd m(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = points[i];
  HalfspaceHull hull;
  try {
    hull = convex_hull(m, /*with_volume=*/true);
  } catch (const HullError&) {
    return std::nullopt;
  }
  if (!hull.full_dimensional || hull.facet_count() < 4 || !(hull.volume > 0.0)) return std::nullopt;
  ConvexPart part;
  part.volume = hull.volume;
  std::map<int, int> index;  // point -> part vertex
  std::set<std::vector<int>> seen;
  for (int f = 0; f < hull.facet_count(); ++f) {
    const Eigen::Vector3d n = hull.normals.col(f);
    std::vector<int> on;
    for (size_t i = 0; i < points.size(); ++i)
      if (std::abs(n.dot(points[i]) - hull.offsets[f]) <= kOnPlane)
        on.push_back(static_cast<int>(i));
    if (on.size() < 3 || !seen.insert(on).second) continue;  // coplanar facets: one polygon
    part.planes.emplace_back(n.x(), n.y(), n.z(), -hull.offsets[f]);
    // The facet's polygon, counter-clockwise about n, as a fan.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int i : on) centre += points[static_cast<size_t>(i)];
    centre /= static_cast<double>(on.size());
    const Eigen::Vector3d u = (points[static_cast<size_t>(on[0])] - centre).normalized();
    const Eigen::Vector3d w = n.cross(u);
    std::vector<std::pair<double, int>> around;
    for (int i : on) {
      const Eigen::Vector3d r = points[static_cast<size_t>(i)] - centre;
      around.emplace_back(std::atan2(r.dot(w), r.dot(u)), i);
    }
    std::sort(around.begin(), around.end());
    for (const auto& [angle, i] : around)
      if (!index.count(i)) {
        index[i] = static_cast<int>(part.vertices.size());
        part.vertices.push_back(points[static_cast<size_t>(i)]);
      }
    for (size_t k = 1; k + 1 < around.size(); ++k)
      part.triangles.emplace_back(index[around[0].second], index[around[k].second],
                                  index[around[k + 1].second]);
  }
  if (part.planes.size() < 4) return std::nullopt;
  return part;
}

LocalParts grasp_local_parts(const MeshBvh& mesh, const ConvexDecomposition& base, const Gripper& g,
                             const Eigen::Isometry3d& tcp, double opening, double planned_width,
                             const LocalPartsSettings& s) {
  LocalParts out;
  out.parts.settings = base.settings;
  const Eigen::Vector3d x_axis = tcp.linear().col(0);
  // The rays of the stand-out test, per side: over the pad and finger faces (TCP z from the
  // finger root to the tip) widened by the margin, with where each meets the mesh.
  const double tip_z = 0.5 * g.pad_height, root_z = tip_z - g.finger_length;
  const double half_y = 0.5 * g.pad_width + s.footprint_margin;
  const int ny = std::max(2, static_cast<int>(std::ceil(2 * half_y / kStandOutRaySpacing)) + 1);
  const double z_lo = std::min(root_z, -tip_z - s.footprint_margin),
               z_hi = tip_z + s.footprint_margin;
  const int nz = std::max(2, static_cast<int>(std::ceil((z_hi - z_lo) / kStandOutRaySpacing)) + 1);
  std::vector<StandOutRay> rays[2];
  std::vector<ConvexPart> pieces;
  for (int side : {-1, 1}) {
    PadFrame pad;
    pad.side = side;
    pad.pad_x = side * 0.5 * opening;
    pad.origin_plane_normal = -side * x_axis;
    const Eigen::Vector3d& d = pad.origin_plane_normal;
    auto& side_rays = rays[side < 0 ? 0 : 1];
    for (int i = 0; i < ny; ++i)
      for (int j = 0; j < nz; ++j) {
        const double y = -half_y + 2 * half_y * i / (ny - 1.0);
        const double z = z_lo + (z_hi - z_lo) * j / (nz - 1.0);
        StandOutRay ray;
        ray.origin = tcp * Eigen::Vector3d(pad.pad_x, y, z);
        const std::optional<LineHit> hit = first_ray_hit(mesh, ray.origin, d);
        ray.t_mesh = hit ? hit->t : kInf;
        ray.under_pad = z >= -tip_z - s.footprint_margin;
        side_rays.push_back(ray);
      }
    const double planned_depth = 0.5 * (opening - planned_width);
    const std::vector<int> faces = faces_under_pad(
        mesh.mesh(), tcp, g, pad, planned_depth + s.contact_depth, s.footprint_margin);
    for (ConvexPart& part :
         faithful_pieces(mesh, convex_pieces(mesh.mesh(), faces, 0.5 * s.tolerance), d,
                         s.contact_depth, 0.5 * s.tolerance))
      pieces.push_back(std::move(part));
  }
  // The palm's front face, toward the object along the approach: a part standing out there
  // would meet the palm where the object is not (docs/validation.md: on the shared scans a
  // palm started inside such a part).
  const Eigen::Vector3d approach = tcp.linear().col(2);
  std::vector<StandOutRay> palm_rays;
  for (const Eigen::Vector3d& origin : palm_ray_origins(g, tcp, kStandOutRaySpacing)) {
    StandOutRay ray;
    ray.origin = origin;
    const std::optional<LineHit> hit = first_ray_hit(mesh, origin, approach);
    ray.t_mesh = hit ? hit->t : kInf;
    palm_rays.push_back(ray);
  }
  for (const ConvexPart& part : base.parts) {
    if (left_out(part, rays[0], x_axis, s.tolerance, s.contact_depth) ||
        left_out(part, rays[1], -x_axis, s.tolerance, s.contact_depth) ||
        left_out(part, palm_rays, approach, s.tolerance, s.contact_depth)) {
      ++out.base_removed;
      continue;
    }
    ++out.base_kept;
    out.parts.parts_volume += part.volume;
    out.parts.parts.push_back(part);
  }
  out.pad_pieces = static_cast<int>(pieces.size());
  for (ConvexPart& part : pieces) {
    out.parts.parts_volume += part.volume;
    out.parts.parts.push_back(std::move(part));
  }
  return out;
}

}  // namespace quadgrasp
