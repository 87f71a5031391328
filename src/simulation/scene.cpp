// Building the validation scene: MJCF text and a binary STL of the object, both in a MuJoCo
// virtual file system, compiled once per object.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/core/hash.hpp"
#include "quadgrasp/mesh/hash.hpp"
#include "quadgrasp/simulation/local_parts.hpp"
#include "scene_impl.hpp"

namespace quadgrasp {
namespace {

constexpr double kFingerMass = 0.05;          // kg per finger (slide body)
constexpr double kFingerInertia = 1e-5;       // kg m^2, each principal axis
constexpr double kHandMass = 10.0;            // kg; the hand is driven kinematically anyway
constexpr double kHandInertia = 0.1;          // kg m^2
constexpr double kContactDampingRatio = 1.0;  // solref damping ratio: critically damped
constexpr int kMaxContacts = 200;             // nconmax: a few per pad with multiccd
constexpr int kMaxConstraintRows = 600;       // njmax: 4 rows per contact (condim 4) + equality
// mjData stack, in mjtNums: MuJoCo 2.2.2's default sizes it from njmax^2 (hundreds of MB);
// 2M (16 MB) covers the dense solver matrices for njmax x nv here with a wide margin.
constexpr int kStackSize = 2000000;
constexpr const char* kSceneFile = "scene.xml";
constexpr int kErrorBufferSize = 1000;
constexpr int kObjectCollisionType = 1;  // contype/conaffinity bits: object vs hand only
constexpr int kHandCollisionType = 2;

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}
std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}
std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string box_geom(const GripperBox& box, const Eigen::Vector3d& body_origin,
                     const std::string& contact) {
  return "<geom name=\"" + box.part + "\" type=\"box\" pos=\"" +
         vec(box.pose.translation() - body_origin) + "\" quat=\"" + quat(box.pose.linear()) +
         "\" size=\"" + vec(box.half_extents) + "\" " + contact + "/>\n";
}

void check_settings(const Gripper& g, const ValidationSettings& s) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw ConfigError(std::string("validation setting ") + name + " must be positive");
  };
  positive(s.timestep, "timestep");
  positive(s.light_mass_per_newton, "light_mass_per_newton");
  if (!(s.min_timestep_fraction > 0.0) || !(s.min_timestep_fraction <= 1.0))
    throw ConfigError("validation setting min_timestep_fraction must be in (0, 1]");
  positive(s.impratio, "impratio");
  positive(s.close_speed, "close_speed");
  positive(s.close_duration, "close_duration");
  positive(s.lift_duration, "lift_duration");
  positive(s.shake_frequency, "shake_frequency");
  // max_displacement and max_rotation: <= 0 selects the default (held_displacement).
  if (!std::isfinite(s.max_displacement) || !std::isfinite(s.max_rotation))
    throw ConfigError("validation settings max_displacement and max_rotation must be finite");
  positive(s.part_tolerance, "part_tolerance");
  if (!(s.tug_factor >= 0.0) || !(s.tug_duration > 0.0) || !(s.tug_hold_duration >= 0.0))
    throw ConfigError("validation tug settings: factor and hold >= 0, tug duration > 0");
  positive(g.pad_width, "gripper pad_width");
  positive(g.pad_height, "gripper pad_height");
  positive(g.pad_thickness, "gripper pad_thickness");
  positive(g.pad_modulus, "gripper pad_modulus");
  positive(g.finger_thickness, "gripper finger_thickness");
  positive(g.finger_length, "gripper finger_length");
  if (s.noslip_iterations < 0)
    throw ConfigError("validation setting noslip_iterations must be >= 0");
  if (s.solref_min_steps < 2) throw ConfigError("validation setting solref_min_steps must be >= 2");
  if (!(g.max_width > g.min_width) || g.min_width < 0.0)
    throw ConfigError("gripper max_width must exceed min_width >= 0");
  if (!(g.friction > 0.0)) throw ConfigError("gripper friction must be positive");
}

}  // namespace

double simulation_timestep(const ValidationSettings& settings, double mass, double grip_force) {
  const double light = settings.light_mass_per_newton * grip_force;
  if (!(mass < light)) return settings.timestep;
  return settings.timestep *
         std::max(settings.min_timestep_fraction, std::sqrt(std::max(mass, 0.0) / light));
}

double grasp_effective_mass(const MassProperties& mass, const Eigen::Isometry3d& tcp,
                            double width) {
  const Eigen::Vector3d n = tcp.linear().col(0);
  const Eigen::Matrix3d inverse_inertia = mass.inertia.inverse();
  double least = mass.mass;
  for (const double side : {-0.5, 0.5}) {
    const Eigen::Vector3d r = tcp.translation() + side * width * n - mass.center_of_mass;
    const Eigen::Vector3d arm = r.cross(n);
    const double inverse = 1.0 / mass.mass + arm.dot(inverse_inertia * arm);
    if (inverse > 0.0 && std::isfinite(inverse)) least = std::min(least, 1.0 / inverse);
  }
  return least;
}

double contact_time_constant(const Gripper& g, double mass, const ValidationSettings& s,
                             double timestep) {
  // Pad softness: the pad's Winkler stiffness K A / h against the object's mass gives a
  // time constant sqrt(m / k); MuJoCo needs it at least a few time steps to stay stable.
  const double pad_stiffness = g.pad_modulus * g.pad_width * g.pad_height / g.pad_thickness;
  return std::max(s.solref_min_steps * timestep, std::sqrt(mass / pad_stiffness));
}

double default_torsion_radius(const Gripper& g, const ValidationSettings& s) {
  return s.torsion_radius > 0.0 ? s.torsion_radius
                                : kDefaultTorsionFraction * std::min(g.pad_width, g.pad_height);
}

std::string binary_stl(const TriangleMesh& mesh) {
  // 80-byte header, uint32 count, then per face: normal, 3 corners (float32), uint16 0.
  constexpr size_t kHeader = 80, kFaceBytes = 50;
  std::string bytes(kHeader + 4 + kFaceBytes * mesh.faces.size(), '\0');
  const char title[] = "quadgrasp validation object";
  std::memcpy(bytes.data(), title, sizeof(title) - 1);
  const auto count = static_cast<std::uint32_t>(mesh.faces.size());
  std::memcpy(bytes.data() + kHeader, &count, 4);
  char* out = bytes.data() + kHeader + 4;
  for (int f = 0; f < mesh.face_count(); ++f) {
    std::array<float, 12> values{};
    const Eigen::Vector3d n = face_normal(mesh, f);
    const auto corners = mesh.corners(f);
    for (int k = 0; k < 3; ++k) values[static_cast<size_t>(k)] = static_cast<float>(n[k]);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        values[static_cast<size_t>(3 + 3 * c + k)] =
            static_cast<float>(corners[static_cast<size_t>(c)][k]);
    std::memcpy(out, values.data(), 48);
    out += kFaceBytes;  // the trailing attribute count stays 0
  }
  return bytes;
}

std::string scene_xml(const Gripper& g, const MassProperties& mass, const ValidationSettings& s,
                      double grip_force, const std::vector<std::string>& object_meshes) {
  const double timeconst = contact_time_constant(g, mass.mass, s, s.timestep);
  const double torsion_radius = default_torsion_radius(g, s);
  // MuJoCo 2.2.2 gives a geom pair the larger of the two geoms' friction coefficients
  // (mj_contactParam), so the object's torsional coefficient is 0 and each hand geom's is
  // its own: simulate_grasp sets each pad's per grasp (friction[1], in the state's model).
  auto contact = [&](double torsion) {
    return "condim=\"4\" friction=\"" + num(g.friction) + " " + num(torsion) + " 0\" solref=\"" +
           num(timeconst) + " " + num(kContactDampingRatio) + "\"";
  };
  const std::string object_contact = contact(0.0) + " contype=\"" +
                                     std::to_string(kObjectCollisionType) + "\" conaffinity=\"" +
                                     std::to_string(kHandCollisionType) + "\"";
  const std::string hand_contact = contact(g.friction * torsion_radius) + " contype=\"" +
                                   std::to_string(kHandCollisionType) + "\" conaffinity=\"" +
                                   std::to_string(kObjectCollisionType) + "\"";

  const Eigen::Matrix3d& I = mass.inertia;
  const double travel = 0.5 * (g.max_width - g.min_width);
  const double damping = grip_force / s.close_speed;
  const std::vector<GripperBox> boxes = gripper_boxes(g, g.max_width);
  auto find = [&](const std::string& part) {
    return *std::find_if(boxes.begin(), boxes.end(),
                         [&](const GripperBox& b) { return b.part == part; });
  };

  std::ostringstream x;
  x << "<mujoco model=\"quadgrasp_validation\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" boundinertia=\"0\"/>\n"
    << "<option timestep=\"" << num(s.timestep) << "\" gravity=\"0 0 0\" cone=\"elliptic\" "
    << "impratio=\"" << num(s.impratio) << "\" integrator=\"Euler\" noslip_iterations=\""
    << s.noslip_iterations << "\">\n"
    << "  <flag multiccd=\"enable\"/>\n</option>\n"
    << "<size nconmax=\"" << kMaxContacts << "\" njmax=\"" << kMaxConstraintRows << "\" nstack=\""
    << kStackSize << "\"/>\n"
    << "<asset>\n";
  for (size_t i = 0; i < object_meshes.size(); ++i)
    x << "<mesh name=\"object_" << i << "\" file=\"" << object_meshes[i] << "\"/>\n";
  x << "</asset>\n"
    << "<worldbody>\n"
    << "<body name=\"object\">\n<freejoint name=\"object\"/>\n"
    << "<inertial pos=\"" << vec(mass.center_of_mass) << "\" mass=\"" << num(mass.mass)
    << "\" fullinertia=\"" << num(I(0, 0)) << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " "
    << num(I(0, 1)) << " " << num(I(0, 2)) << " " << num(I(1, 2)) << "\"/>\n";
  // One geom per part (MuJoCo collides each as its convex hull); the explicit inertial above
  // is the mesh's, so the parts' overlaps and gaps never change the object's mass.
  for (size_t i = 0; i < object_meshes.size(); ++i)
    x << "<geom name=\"object_" << i << "\" type=\"mesh\" mesh=\"object_" << i << "\" "
      << object_contact << "/>\n";
  x << "</body>\n"
    // The hand's frame is the TCP frame (gripper.hpp); the fingers' zero is the widest opening.
    << "<body name=\"hand\">\n<freejoint name=\"hand\"/>\n"
    << "<inertial pos=\"0 0 0\" mass=\"" << num(kHandMass) << "\" diaginertia=\""
    << vec(Eigen::Vector3d::Constant(kHandInertia)) << "\"/>\n"
    << box_geom(find("palm"), Eigen::Vector3d::Zero(), hand_contact);
  for (int side : {-1, 1}) {
    const std::string name = side < 0 ? "left" : "right";
    const Eigen::Vector3d origin(side * 0.5 * g.max_width, 0.0, 0.0);
    x << "<body name=\"finger_" << name << "\" pos=\"" << vec(origin) << "\">\n"
      << "<joint name=\"finger_" << name << "\" type=\"slide\" axis=\"" << -side
      << " 0 0\" limited=\"true\" range=\"0 " << num(travel) << "\" damping=\"" << num(damping)
      << "\"/>\n"
      << "<inertial pos=\"0 0 0\" mass=\"" << num(kFingerMass) << "\" diaginertia=\""
      << vec(Eigen::Vector3d::Constant(kFingerInertia)) << "\"/>\n"
      << box_geom(find("pad_" + name), origin, hand_contact)
      << box_geom(find("finger_" + name), origin, hand_contact) << "</body>\n";
  }
  x << "</body>\n</worldbody>\n"
    // Coupled fingers (as in a parallel gripper's linkage), each pushed by its motor.
    << "<equality><joint joint1=\"finger_left\" joint2=\"finger_right\" polycoef=\"0 1 0 0 0\"/>"
    << "</equality>\n<actuator>\n";
  for (const char* name : {"left", "right"}) {
    x << "<motor name=\"finger_" << name << "\" joint=\"finger_" << name
      << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"0 " << num(grip_force) << "\"/>\n";
  }
  x << "</actuator>\n</mujoco>\n";
  return x.str();
}

ValidationScene::ValidationScene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ValidationScene::ValidationScene(ValidationScene&&) noexcept = default;
ValidationScene& ValidationScene::operator=(ValidationScene&&) noexcept = default;
ValidationScene::~ValidationScene() = default;
const ConvexityAnalysis& ValidationScene::convexity() const { return impl_->convexity; }
double ValidationScene::object_mass() const { return impl_->object_mass; }
double ValidationScene::grip_force() const { return impl_->grip_force; }
double ValidationScene::held_displacement() const { return impl_->max_displacement; }
double ValidationScene::held_rotation() const { return impl_->max_rotation; }
int ValidationScene::coarse_parts() const {
  const auto& parts = impl_->levels[kCoarseLevel].parts;
  return parts ? static_cast<int>(parts->parts.size()) : 0;
}
int ValidationScene::local_models() const {
  const std::lock_guard<std::mutex> lock(impl_->local_mutex);
  return static_cast<int>(impl_->local_levels.size());
}

SimulationState::SimulationState(const ValidationScene& scene) : impl_(std::make_unique<Impl>()) {
  impl_->scene = &scene.impl();
  if (scene.impl().first_level == kHullLevel) impl_->ensure(kHullLevel);
}
SimulationState::SimulationState(SimulationState&&) noexcept = default;
SimulationState& SimulationState::operator=(SimulationState&&) noexcept = default;
SimulationState::~SimulationState() = default;

void SimulationState::Impl::ensure(int level) {
  const size_t i = static_cast<size_t>(level);
  if (models[i]) return;
  // An own copy of the model: each test sets its pads' torsional friction in it.
  models[i].reset(mj_copyModel(nullptr, scene->level(level).model.get()));
  if (!models[i]) throw std::runtime_error("MuJoCo could not copy the model");
  data[i].reset(mj_makeData(models[i].get()));
  if (!data[i]) throw std::runtime_error("MuJoCo could not allocate the simulation state");
}

void SimulationState::Impl::ensure_local(const CollisionLevel& level) {
  if (local_source == &level) return;
  local_model.reset(mj_copyModel(nullptr, level.model.get()));
  if (!local_model) throw std::runtime_error("MuJoCo could not copy the model");
  local_data.reset(mj_makeData(local_model.get()));
  if (!local_data) throw std::runtime_error("MuJoCo could not allocate the simulation state");
  local_source = &level;
}

void reset_quietly(const mjModel* m, mjData* d) {
  mj_resetData(m, d);
  for (int w = 0; w < mjNWARNING; ++w) d->warning[w].number = kArmedWarningCount;
}

namespace {

TriangleMesh part_mesh(const ConvexPart& part) {
  TriangleMesh mesh;
  mesh.vertices = part.vertices;
  mesh.faces = part.triangles;
  return mesh;
}

SceneIds find_ids(const mjModel* m) {
  SceneIds ids;
  ids.object_body = mj_name2id(m, mjOBJ_BODY, "object");
  ids.hand_body = mj_name2id(m, mjOBJ_BODY, "hand");
  ids.pad_left = mj_name2id(m, mjOBJ_GEOM, "pad_left");
  ids.pad_right = mj_name2id(m, mjOBJ_GEOM, "pad_right");
  ids.palm = mj_name2id(m, mjOBJ_GEOM, "palm");
  auto joint = [&](const char* name, int& qpos, int& qvel) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name);
    qpos = m->jnt_qposadr[j];
    qvel = m->jnt_dofadr[j];
  };
  joint("object", ids.object_qpos, ids.object_qvel);
  joint("hand", ids.hand_qpos, ids.hand_qvel);
  joint("finger_left", ids.finger_left_qpos, ids.finger_left_qvel);
  joint("finger_right", ids.finger_right_qpos, ids.finger_right_qvel);
  ids.actuator_left = mj_name2id(m, mjOBJ_ACTUATOR, "finger_left");
  ids.actuator_right = mj_name2id(m, mjOBJ_ACTUATOR, "finger_right");
  return ids;
}

// Compiles the scene with the object as `meshes` (one geom each), all in a MuJoCo virtual
// file system, so nothing touches the disk.
CollisionLevel compile_level(const ValidationScene::Impl& scene,
                             std::shared_ptr<const ConvexDecomposition> parts) {
  std::vector<std::pair<std::string, std::string>> files;  // name, bytes
  std::vector<std::string> names;
  if (parts) {
    for (size_t i = 0; i < parts->parts.size(); ++i) {
      names.push_back("part_" + std::to_string(i) + ".stl");
      files.emplace_back(names.back(), binary_stl(part_mesh(parts->parts[i])));
    }
  } else {
    names.push_back("object.stl");
    files.emplace_back(names.back(), binary_stl(scene.mesh.mesh()));
  }
  files.emplace_back(kSceneFile,
                     scene_xml(scene.gripper, scene.mass, scene.settings, scene.grip_force, names));
  // mjVFS holds fixed-size name tables (about 2 MB): on the heap, freed by mj_deleteVFS.
  struct VfsDeleter {
    void operator()(mjVFS* v) const {
      mj_deleteVFS(v);
      delete v;
    }
  };
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  for (const auto& [name, bytes] : files) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(bytes.size())) != 0)
      throw std::runtime_error("MuJoCo VFS: cannot add " + name);
    const int index = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[index], bytes.data(), bytes.size());
  }
  char error[kErrorBufferSize] = "";
  CollisionLevel level;
  level.parts = std::move(parts);
  {
    const std::lock_guard<std::mutex> lock(scene.compile_mutex);
    level.model.reset(mj_loadXML(kSceneFile, vfs.get(), error, kErrorBufferSize));
  }
  if (!level.model) throw InputError("", std::string("MuJoCo rejected the object: ") + error);
  level.ids = find_ids(level.model.get());
  return level;
}

}  // namespace

const CollisionLevel& ValidationScene::Impl::level(int index) const {
  const size_t i = static_cast<size_t>(index);
  std::call_once(built[i], [&] {
    if (index == kHullLevel) {
      levels[i] = compile_level(*this, nullptr);
    } else {
      // Only the parts: no grasp is simulated on them alone (their split planes under a pad
      // make contacts across the pad, docs/validation.md), they are the base of the levels
      // built around the grasps.
      levels[i].parts = cache->get(mesh.mesh(), mesh_hash, coarse_decomposition());
    }
  });
  return levels[i];
}

const CollisionLevel& ValidationScene::Impl::local_level(const GraspPose& grasp,
                                                         double opening) const {
  const Eigen::Matrix4d pose = grasp.tcp.matrix();
  std::uint64_t key = fnv1a(pose.data(), sizeof(double) * 16);
  key = fnv1a(&opening, sizeof(opening), key);
  key = fnv1a(&grasp.width, sizeof(grasp.width), key);
  std::shared_ptr<LocalLevel> entry;
  {
    const std::lock_guard<std::mutex> lock(local_mutex);
    auto& slot = local_levels[key];
    if (!slot) slot = std::make_shared<LocalLevel>();
    entry = slot;
  }
  std::call_once(entry->built, [&] {
    const CollisionLevel& base = level(kCoarseLevel);
    LocalPartsSettings local;
    local.tolerance = settings.part_tolerance;
    local.contact_depth = settings.width_tolerance;
    local.footprint_margin = max_displacement;
    LocalParts parts =
        grasp_local_parts(mesh, *base.parts, gripper, grasp.tcp, opening, grasp.width, local);
    entry->level =
        compile_level(*this, std::make_shared<const ConvexDecomposition>(std::move(parts.parts)));
  });
  return entry->level;
}

namespace {

// The scene from the object's parts (the hull already built or built here).
ValidationScene build_scene(const MeshBvh& surface, const HalfspaceHull* hull,
                            const MassProperties& mass, const Gripper& gripper,
                            const ValidationSettings& settings,
                            std::shared_ptr<DecompositionCache> cache) {
  const TriangleMesh& mesh = surface.mesh();
  check_settings(gripper, settings);
  if (mesh.empty()) throw InputError("", "the object mesh is empty");
  if (!(mass.mass > 0.0) || !(mass.volume > 0.0))
    throw InputError("", "the object has no positive volume and mass (is the mesh closed?)");
  auto impl = std::make_unique<ValidationScene::Impl>();
  impl->grip_force = settings.grip_force >= 0.0 ? settings.grip_force : gripper.grip_force;
  if (!(impl->grip_force > 0.0)) throw ConfigError("the grip force must be positive");
  impl->mesh = surface;
  impl->mesh_hash = mesh_hash(mesh);
  impl->mass = mass;
  impl->gripper = gripper;
  impl->settings = settings;
  impl->object_mass = mass.mass;
  impl->finger_travel = 0.5 * (gripper.max_width - gripper.min_width);
  impl->default_torsion_radius = default_torsion_radius(gripper, settings);
  impl->max_displacement = held_displacement(gripper, settings);
  impl->max_rotation = held_rotation(gripper, settings);
  impl->convexity = hull ? analyse_convexity(*hull, mass.volume, settings.concave_volume_ratio)
                         : analyse_convexity(mesh, mass.volume, settings.concave_volume_ratio);
  impl->cache = cache ? std::move(cache) : std::make_shared<DecompositionCache>();
  impl->first_level = impl->convexity.concave ? kCoarseLevel : kHullLevel;
  impl->level(impl->first_level);  // built now: a bad mesh fails here, not in a worker
  return ValidationScene(std::move(impl));
}

}  // namespace

ValidationScene build_validation_scene(const TriangleMesh& mesh, const MassProperties& mass,
                                       const Gripper& gripper, const ValidationSettings& settings,
                                       std::shared_ptr<DecompositionCache> cache) {
  return build_scene(build_mesh_bvh(mesh), nullptr, mass, gripper, settings, std::move(cache));
}

ValidationScene build_validation_scene(const ObjectModel& object, const Gripper& gripper,
                                       const ValidationSettings& settings,
                                       std::shared_ptr<DecompositionCache> cache) {
  const HalfspaceHull* hull = object.hull ? &*object.hull : nullptr;  // else built there
  return build_scene(object.surface, hull, scaled_mass_properties(object), gripper, settings,
                     std::move(cache));
}

}  // namespace quadgrasp
