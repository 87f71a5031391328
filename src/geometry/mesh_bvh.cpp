#include "quadgrasp/geometry/mesh_bvh.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace quadgrasp {

struct MeshBvh::Impl {
  std::shared_ptr<const TriangleMesh> mesh;
  BoundingBox bounds;
  FaceTree tree;         // the same faces, for queries that bound the boxes themselves
  double padding = 0.0;  // m, added to every box on each side
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// From this many faces on, Embree's Morton-code build (RTC_BUILD_QUALITY_LOW) instead of its
// SAH build: at 1M faces the plan's peak memory is 48 MB less (505 -> 457 MB). Its boxes cull
// a little less tightly, which only costs time (the queries' results do not depend on the
// hierarchy): about 3% of the 16k-face mug's plan. The SAH build's own cost grows faster: on
// 60k- and 100k-face ellipsoids the Morton build's plan takes 6% fewer instructions
// (docs/profile.md, branch speedB).
constexpr int kMortonBuildFaces = 50000;

// Embree's intersection context, extended by the query (Embree passes the context pointer
// through to the user callbacks unchanged; the standard way to carry per-query data).
struct RayQuery {
  RTCIntersectContext context;  // first member: the callbacks cast back from it
  const std::function<double(int, double)>* visit = nullptr;
  double shift = 0.0;  // the Embree ray starts at origin + shift * direction
  double t_max = 0.0;  // in the caller's t
};

struct PointQuery {
  const std::function<double(int, double)>* visit = nullptr;
  double radius = 0.0;
};

float lower(double x, double pad) {
  return std::nextafter(static_cast<float>(x - pad), -std::numeric_limits<float>::infinity());
}
float upper(double x, double pad) {
  return std::nextafter(static_cast<float>(x + pad), std::numeric_limits<float>::infinity());
}

void face_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* impl = static_cast<const MeshBvh::Impl*>(args->geometryUserPtr);
  const auto [a, b, c] = impl->mesh->corners(static_cast<int>(args->primID));
  const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c);
  const Eigen::Vector3d hi = a.cwiseMax(b).cwiseMax(c);
  RTCBounds* out = args->bounds_o;
  out->lower_x = lower(lo.x(), impl->padding);
  out->lower_y = lower(lo.y(), impl->padding);
  out->lower_z = lower(lo.z(), impl->padding);
  out->upper_x = upper(hi.x(), impl->padding);
  out->upper_y = upper(hi.y(), impl->padding);
  out->upper_z = upper(hi.z(), impl->padding);
}

void face_intersect(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  auto* query = reinterpret_cast<RayQuery*>(args->context);
  auto* rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const double t_max = (*query->visit)(static_cast<int>(args->primID), query->t_max);
  if (t_max < query->t_max) {
    query->t_max = t_max;
    // Only ever shrink Embree's ray, never below its start.
    const float embree_t = upper(std::max(t_max - query->shift, 0.0), 0.0);
    rayhit->ray.tfar = std::min(rayhit->ray.tfar, embree_t);
  }
}

bool face_near(RTCPointQueryFunctionArguments* args) {
  auto* query = static_cast<PointQuery*>(args->userPtr);
  const double radius = (*query->visit)(static_cast<int>(args->primID), query->radius);
  if (!(radius < query->radius)) return false;
  query->radius = radius;
  // Keep faces at exactly this distance (ties are broken by the caller, by face index).
  const float embree_radius = upper(radius * (1.0 + kBvhBoxPadding), 0.0);
  if (embree_radius >= args->query->radius) return false;
  args->query->radius = embree_radius;
  return true;
}

}  // namespace

MeshBvh::MeshBvh() : MeshBvh(build_mesh_bvh(std::make_shared<const TriangleMesh>())) {}

const TriangleMesh& MeshBvh::mesh() const { return *impl_->mesh; }
const BoundingBox& MeshBvh::bounds() const { return impl_->bounds; }
const FaceTree& MeshBvh::tree() const { return impl_->tree; }

void MeshBvh::visit_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                        double t_min, double t_max,
                        const std::function<double(int, double)>& visit) const {
  if (!impl_->scene || !(t_max >= t_min)) return;
  // Clip the parameter range to the padded bounding box (slabs), so that a line (infinite
  // t range) becomes a finite Embree ray starting at the box.
  for (int i = 0; i < 3; ++i) {
    const double lo = impl_->bounds.min[i] - 2.0 * impl_->padding;
    const double hi = impl_->bounds.max[i] + 2.0 * impl_->padding;
    if (direction[i] == 0.0) {
      if (origin[i] < lo || origin[i] > hi) return;
      continue;
    }
    double t0 = (lo - origin[i]) / direction[i];
    double t1 = (hi - origin[i]) / direction[i];
    if (t0 > t1) std::swap(t0, t1);
    t_min = std::max(t_min, t0);
    t_max = std::min(t_max, t1);
    if (t_min > t_max) return;
  }
  RayQuery query;
  rtcInitIntersectContext(&query.context);
  query.visit = &visit;
  query.shift = t_min;
  query.t_max = t_max;
  const Eigen::Vector3d start = origin + t_min * direction;
  RTCRayHit rayhit{};
  rayhit.ray.org_x = static_cast<float>(start.x());
  rayhit.ray.org_y = static_cast<float>(start.y());
  rayhit.ray.org_z = static_cast<float>(start.z());
  rayhit.ray.dir_x = static_cast<float>(direction.x());
  rayhit.ray.dir_y = static_cast<float>(direction.y());
  rayhit.ray.dir_z = static_cast<float>(direction.z());
  rayhit.ray.tnear = 0.0f;
  rayhit.ray.tfar = upper(t_max - t_min, 0.0);
  rayhit.ray.mask = std::numeric_limits<unsigned>::max();
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &query.context, &rayhit);
}

void MeshBvh::visit_near(const Eigen::Vector3d& point, double radius,
                         const std::function<double(int, double)>& visit) const {
  if (!impl_->scene) return;
  PointQuery query{&visit, radius};
  RTCPointQuery q{};
  q.x = static_cast<float>(point.x());
  q.y = static_cast<float>(point.y());
  q.z = static_cast<float>(point.z());
  q.time = 0.0f;
  q.radius = std::isfinite(radius) ? upper(radius * (1.0 + kBvhBoxPadding), 0.0)
                                   : std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene, &q, &context, face_near, &query);
}

MeshBvh build_mesh_bvh(std::shared_ptr<const TriangleMesh> mesh) {
  auto impl = std::make_shared<MeshBvh::Impl>();
  impl->mesh = std::move(mesh);
  impl->bounds = bounding_box(*impl->mesh);
  double magnitude = impl->bounds.diagonal();
  for (const Eigen::Vector3d& v : {impl->bounds.min, impl->bounds.max})
    magnitude = std::max(magnitude, v.cwiseAbs().maxCoeff());
  impl->padding = kBvhBoxPadding * magnitude;
  if (impl->mesh->empty()) return MeshBvh(std::move(impl));
  impl->tree = FaceTree(*impl->mesh);
  // One build thread: deterministic, and frugal where the planner shares the machine.
  impl->device = rtcNewDevice("threads=1");
  if (!impl->device) throw std::runtime_error("Embree device cannot be created");
  impl->scene = rtcNewScene(impl->device);
  rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT);
  rtcSetSceneBuildQuality(impl->scene, impl->mesh->face_count() >= kMortonBuildFaces
                                           ? RTC_BUILD_QUALITY_LOW
                                           : RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(impl->mesh->face_count()));
  rtcSetGeometryUserData(geometry, impl.get());
  rtcSetGeometryBoundsFunction(geometry, face_bounds, nullptr);
  rtcSetGeometryIntersectFunction(geometry, face_intersect);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl->scene);
  if (rtcGetDeviceError(impl->device) != RTC_ERROR_NONE)
    throw std::runtime_error("Embree cannot build the mesh's hierarchy");
  return MeshBvh(std::move(impl));
}

MeshBvh build_mesh_bvh(const TriangleMesh& mesh) {
  return build_mesh_bvh(std::make_shared<const TriangleMesh>(mesh));
}

}  // namespace quadgrasp
