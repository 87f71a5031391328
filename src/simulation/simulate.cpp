// One close-lift-shake or close-lift-tug test (validate.hpp describes the stages).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "scene_impl.hpp"

namespace quadgrasp {
namespace {

constexpr double kDerivativeStep = 1e-6;  // s, central differences of the hand trajectory
constexpr int kLostCheckInterval = 20;    // steps between early-drop checks

using RowMatrix3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Isometry3d body_pose(const mjData* d, int body) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Map<const RowMatrix3d>(d->xmat + 9 * body);
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  return pose;
}

// Minimum-jerk profile s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] (Flash & Hogan 1985): zero
// velocity and acceleration at both ends.
double min_jerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

constexpr int kTugCount = 5;

// The test's timeline, in seconds from the start of the close. Tug: no shake; the tugs
// start after the hold.
struct Timeline {
  bool tug;
  double release, lift, hold, shake, settle, end;
  Timeline(const ValidationSettings& s, bool tug_test)
      : tug(tug_test),
        release(s.close_duration),
        lift(release + s.release_duration),
        hold(lift + s.lift_duration),
        shake(hold + (tug ? s.tug_hold_duration : s.hold_duration)),
        settle(shake + (tug ? kTugCount * s.tug_duration : s.shake_duration)),
        end(settle + (tug ? 0.0 : s.settle_duration)) {}
};

// The prescribed hand motion: lift against gravity, then shake along and across gravity
// and about the grasp axis, under a smooth envelope so the motion starts and ends at rest.
struct HandTrajectory {
  Eigen::Isometry3d tcp;
  Eigen::Vector3d up, across;
  const ValidationSettings* s;
  Timeline times;

  double envelope(double tau) const {
    if (times.tug) return 0.0;
    const double ramp = std::min(s->shake_ramp, 0.5 * s->shake_duration);
    if (tau <= 0.0 || tau >= s->shake_duration) return 0.0;
    if (ramp <= 0.0) return 1.0;
    return min_jerk(tau / ramp) * min_jerk((s->shake_duration - tau) / ramp);
  }
  Eigen::Vector3d position(double t) const {
    const double lift = s->lift_height * min_jerk((t - times.lift) / s->lift_duration);
    const double tau = t - times.shake;
    const double phase = 2.0 * std::numbers::pi * s->shake_frequency * tau;
    const double e = s->shake_amplitude * envelope(tau);
    return tcp.translation() + up * (lift + e * std::sin(phase)) + across * (e * std::cos(phase));
  }
  double angle(double t) const {
    const double tau = t - times.shake;
    const double phase = 2.0 * std::numbers::pi * s->shake_frequency * tau;
    return s->shake_angle * envelope(tau) * std::sin(phase);
  }
  // Writes the hand's free-joint position and velocity (linear in the world frame, angular
  // in the body frame, MuJoCo's convention) at time t.
  void apply(double t, mjData* d, const SceneIds& ids) const {
    const Eigen::Vector3d p = position(t);
    const Eigen::Quaterniond q(tcp.linear() *
                               Eigen::AngleAxisd(angle(t), Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d v =
        (position(t + kDerivativeStep) - position(t - kDerivativeStep)) / (2 * kDerivativeStep);
    const double w =
        (angle(t + kDerivativeStep) - angle(t - kDerivativeStep)) / (2 * kDerivativeStep);
    mjtNum* qpos = d->qpos + ids.hand_qpos;
    mjtNum* qvel = d->qvel + ids.hand_qvel;
    qpos[0] = p.x(), qpos[1] = p.y(), qpos[2] = p.z();
    qpos[3] = q.w(), qpos[4] = q.x(), qpos[5] = q.y(), qpos[6] = q.z();
    qvel[0] = v.x(), qvel[1] = v.y(), qvel[2] = v.z();
    qvel[3] = w, qvel[4] = 0.0, qvel[5] = 0.0;
  }
};

bool is_object_geom(const mjModel* m, int geom, const SceneIds& ids) {
  return m->geom_bodyid[geom] == ids.object_body;
}

struct ContactSummary {
  bool pad_left = false, pad_right = false, palm = false;
  double deepest_hand_penetration = 0.0;                   // m, >= 0
  double indentation_left = 0.0, indentation_right = 0.0;  // m, deepest per pad, >= 0
};

ContactSummary summarise_contacts(const mjModel* m, const mjData* d, const SceneIds& ids) {
  ContactSummary c;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& k = d->contact[i];
    const bool first = is_object_geom(m, k.geom1, ids), second = is_object_geom(m, k.geom2, ids);
    if (first == second) continue;  // not a hand-object pair
    const int other = first ? k.geom2 : k.geom1;
    const double depth = std::max(0.0, -k.dist);
    if (other == ids.pad_left) {
      c.pad_left = true;
      c.indentation_left = std::max(c.indentation_left, depth);
    }
    if (other == ids.pad_right) {
      c.pad_right = true;
      c.indentation_right = std::max(c.indentation_right, depth);
    }
    c.palm |= other == ids.palm;
    c.deepest_hand_penetration = std::max(c.deepest_hand_penetration, depth);
  }
  return c;
}

// For a decomposed object: the largest distance from a hand-object contact to the mesh,
// beyond the contact's own depth (a contact on a part bridging a gap lies off the mesh).
double contacts_off_mesh(const ValidationScene::Impl& scene, const SceneIds& ids, const mjModel* m,
                         const mjData* d, bool deep_only = false, double min_depth = 0.0) {
  const Eigen::Isometry3d object = body_pose(d, ids.object_body);
  double worst = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& k = d->contact[i];
    if (is_object_geom(m, k.geom1, ids) == is_object_geom(m, k.geom2, ids)) continue;
    if (deep_only && -k.dist <= min_depth) continue;
    const Eigen::Vector3d p = object.inverse() * Eigen::Map<const Eigen::Vector3d>(k.pos);
    worst = std::max(worst, distance_to_mesh(scene.mesh, p) - std::abs(k.dist));
  }
  return worst;
}

bool unstable(const mjData* d) {
  return d->warning[mjWARN_BADQACC].number > kArmedWarningCount ||
         d->warning[mjWARN_BADQPOS].number > kArmedWarningCount ||
         d->warning[mjWARN_BADQVEL].number > kArmedWarningCount;
}

double closed_width(const ValidationScene::Impl& scene, const SceneIds& ids, const mjData* d) {
  const double inward = 0.5 * (d->qpos[ids.finger_left_qpos] + d->qpos[ids.finger_right_qpos]);
  return scene.gripper.max_width - 2.0 * inward;
}

DirectionResult with(DirectionResult r, ValidationOutcome outcome, std::string reason) {
  r.result = outcome;
  r.reason = std::move(reason);
  return r;
}

std::string millimetres(double metres) {
  const double mm = std::round(metres * 1e4) / 10.0;  // 0.1 mm
  std::string text = std::to_string(mm);
  text.erase(text.find('.') + 2);
  return text + " mm";
}

// The test at one collision level. `off_mesh` is set when a contact lies off the mesh (the
// caller may retry on a finer level).
// A hand contact farther than the part tolerance from the mesh: the collision parts are not
// the object there, so the test says nothing (not_validated, with the distance).
std::optional<DirectionResult> off_mesh_result(const ValidationScene::Impl& scene,
                                               const SceneIds& ids, const mjModel* m,
                                               const mjData* d, const ValidationSettings& s,
                                               DirectionResult& result, bool& off_mesh) {
  const double off = contacts_off_mesh(scene, ids, m, d);
  if (!(off > s.part_tolerance)) return std::nullopt;
  off_mesh = true;
  result.pad_part_distance = std::max(result.pad_part_distance, off);
  return with(result, ValidationOutcome::kNotValidated,
              "concave: a contact lies " + millimetres(off) + " off the mesh");
}

DirectionResult run_test(const ValidationScene::Impl& scene, const CollisionLevel& level,
                         mjModel* m, mjData* d, const GraspPose& grasp, DirectionResult result,
                         double opening, bool& off_mesh) {
  const ValidationSettings& s = scene.settings;
  const Gripper& g = scene.gripper;
  const SceneIds& ids = level.ids;
  const bool tug = result.protocol == ValidationProtocol::kTug;
  off_mesh = false;
  // Each pad's torsional friction from its contact's planned torsion radius (geom
  // friction[1]; the object's is 0, and MuJoCo takes the larger of a pair's two).
  for (int side = 0; side < 2; ++side) {
    const double planned_e = grasp.torsion_radius[static_cast<size_t>(side)];
    const double e = planned_e > 0.0 ? planned_e : scene.default_torsion_radius;
    const int pad = side == 0 ? ids.pad_left : ids.pad_right;
    m->geom_friction[3 * pad + 1] = g.friction * e;
  }
  // The step of this grasp (a light effective mass at the pads: a finer one), and the
  // contacts' time constant that goes with it (scene_xml's, at this step).
  const double dt = simulation_timestep(s, grasp_effective_mass(scene.mass, grasp.tcp, grasp.width),
                                        scene.grip_force);
  m->opt.timestep = dt;
  const double timeconst = contact_time_constant(g, scene.mass.mass, s, dt);
  for (int i = 0; i < m->ngeom; ++i) m->geom_solref[mjNREF * i] = timeconst;
  result.timestep = dt;

  // 1. Pre-grasp: the open hand at the TCP pose.
  reset_quietly(m, d);
  const double start = 0.5 * (g.max_width - opening);
  d->qpos[ids.finger_left_qpos] = start;
  d->qpos[ids.finger_right_qpos] = start;
  Eigen::Vector3d up = -result.gravity;
  Eigen::Vector3d across = grasp.tcp.linear().col(1) - up * up.dot(grasp.tcp.linear().col(1));
  if (across.norm() < 0.5)
    across = grasp.tcp.linear().col(0) - up * up.dot(grasp.tcp.linear().col(0));
  const HandTrajectory hand{grasp.tcp, up, across.normalized(), &s, Timeline(s, tug)};
  hand.apply(0.0, d, ids);
  mj_forward(m, d);
  const ContactSummary pre = summarise_contacts(m, d, ids);
  if (pre.deepest_hand_penetration > s.penetration_tolerance) {
    // A penetration counts only where the collision geometry is the mesh.
    {
      const double off = contacts_off_mesh(scene, ids, m, d, true, s.penetration_tolerance);
      if (off > s.part_tolerance) {
        off_mesh = true;
        result.pad_part_distance = std::max(result.pad_part_distance, off);
        return with(
            result, ValidationOutcome::kNotValidated,
            "concave: the open gripper penetrates a part " + millimetres(off) + " off the mesh");
      }
    }
    return with(result, ValidationOutcome::kCollision, "the open gripper penetrates the object");
  }

  // 2. Close on the weightless object.
  d->ctrl[ids.actuator_left] = scene.grip_force;
  d->ctrl[ids.actuator_right] = scene.grip_force;
  const Timeline& times = hand.times;
  const int close_steps = static_cast<int>(std::lround(times.release / dt));
  for (int k = 0; k < close_steps; ++k) {
    hand.apply(d->time, d, ids);
    mj_step(m, d);
  }
  hand.apply(d->time, d, ids);
  mj_forward(m, d);
  result.simulated_time = d->time;
  result.closed_width = closed_width(scene, ids, d);
  if (unstable(d))
    return with(result, ValidationOutcome::kNotValidated, "the simulation went unstable");
  const ContactSummary closed = summarise_contacts(m, d, ids);
  // How far the close moved the object (it started at rest at the identity). The collision
  // geometry is the mesh under the pads within part_tolerance (checked before the test), so
  // a motion beyond that is the pads pushing the object as they would a real one.
  result.displacement = (Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * ids.object_body) -
                         scene.mass.center_of_mass)
                            .norm();
  result.rotation = Eigen::AngleAxisd(body_pose(d, ids.object_body).linear()).angle();
  const bool pushed =
      result.displacement > s.part_tolerance || result.rotation > scene.max_rotation;
  if (!closed.pad_left || !closed.pad_right) {
    if (pushed)
      return with(result, ValidationOutcome::kDropped,
                  "the pads pushed the object out while closing (moved " +
                      millimetres(result.displacement) + ")");
    return with(result, ValidationOutcome::kShapeMismatch,
                "a pad does not touch the object after closing");
  }
  if (auto off = off_mesh_result(scene, ids, m, d, s, result, off_mesh)) return *off;
  // Where the object's surface is: the pads' gap plus how deep each pad sank in, so the
  // check does not depend on the contact softness.
  result.contact_width = *result.closed_width + closed.indentation_left + closed.indentation_right;
  if (std::abs(*result.contact_width - grasp.width) > s.width_tolerance) {
    // A width off the plan with the object pushed aside: the planned grasp slipped while
    // the pads closed. Unmoved, the pads met another surface.
    if (pushed)
      return with(result, ValidationOutcome::kSlipped,
                  "the object moved " + millimetres(result.displacement) +
                      " while the pads closed (contact width " +
                      millimetres(*result.contact_width) + ", planned " + millimetres(grasp.width) +
                      ")");
    return with(result, ValidationOutcome::kShapeMismatch,
                "the contact width differs from the planned width");
  }

  const Eigen::Isometry3d hand0 = body_pose(d, ids.hand_body);
  const Eigen::Isometry3d object0 = body_pose(d, ids.object_body);
  const Eigen::Isometry3d relative0 = hand0.inverse() * object0;
  const Eigen::Vector3d com0 =
      hand0.inverse() * Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * ids.object_body);

  // 3-4. Weight, lift, then shake and settle, or hold and tug.
  const int end_steps = static_cast<int>(std::lround(times.end / dt));
  const double weight_magnitude = scene.object_mass * kStandardGravity;
  const Eigen::Vector3d weight = weight_magnitude * result.gravity;
  const std::vector<Eigen::Vector3d> tugs = tug_directions();
  mjtNum* force = d->xfrc_applied + 6 * ids.object_body;
  bool lost = false;
  for (int k = close_steps; k < end_steps; ++k) {
    const double ramp = s.release_duration > 0.0
                            ? std::clamp((d->time - times.release) / s.release_duration, 0.0, 1.0)
                            : 1.0;
    Eigen::Vector3d load = ramp * weight;
    if (tug && d->time >= times.shake) {
      const int i =
          std::min(kTugCount - 1, static_cast<int>((d->time - times.shake) / s.tug_duration));
      // In the gripper's frame (z = approach), as it is now.
      const Eigen::Isometry3d hand_now = body_pose(d, ids.hand_body);
      load += s.tug_factor * weight_magnitude * (hand_now.linear() * tugs[static_cast<size_t>(i)]);
    }
    for (int i = 0; i < 3; ++i) force[i] = load[i];
    hand.apply(d->time, d, ids);
    mj_step(m, d);
    if (k % kLostCheckInterval == 0) {
      const Eigen::Vector3d com = body_pose(d, ids.hand_body).inverse() *
                                  Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * ids.object_body);
      if ((com - com0).norm() > s.lost_distance || unstable(d)) {
        lost = true;
        break;
      }
    }
  }
  hand.apply(d->time, d, ids);
  mj_forward(m, d);
  result.simulated_time = d->time;
  if (unstable(d))
    return with(result, ValidationOutcome::kNotValidated, "the simulation went unstable");

  // 5. Judge, relative to the pads (the hand carries them; the fingers only slide along x).
  const Eigen::Isometry3d hand1 = body_pose(d, ids.hand_body);
  const Eigen::Isometry3d relative1 = hand1.inverse() * body_pose(d, ids.object_body);
  const Eigen::Vector3d com1 =
      hand1.inverse() * Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * ids.object_body);
  result.displacement = (com1 - com0).norm();
  result.rotation = Eigen::AngleAxisd(relative0.linear().transpose() * relative1.linear()).angle();
  const ContactSummary after = summarise_contacts(m, d, ids);
  if (lost || !after.pad_left || !after.pad_right)
    return with(result, ValidationOutcome::kDropped, "the object left a pad");
  if (auto off = off_mesh_result(scene, ids, m, d, s, result, off_mesh)) return *off;
  if (after.palm) return with(result, ValidationOutcome::kOnPalm, "the object rests on the palm");
  if (!tug && result.displacement > scene.max_displacement)
    return with(result, ValidationOutcome::kSlipped, "the object moved on the pads");
  if (!tug && result.rotation > scene.max_rotation)
    return with(result, ValidationOutcome::kSlipped, "the object turned on the pads");
  result.result = ValidationOutcome::kHeld;
  return result;
}

constexpr const char* kHullLevelName = "mesh";

// The pre-grasp opening: the planned width plus the clearance per side, within the stroke.
double simulated_opening(const Gripper& g, const ValidationSettings& s, double planned) {
  return std::clamp(planned + 2.0 * s.pregrasp_clearance, g.min_width, g.max_width);
}
constexpr const char* kLocalLevelName = "local";

}  // namespace

std::vector<Eigen::Vector3d> tug_directions() {
  return {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 2, 1).normalized(),
          Eigen::Vector3d(0, -2, 1).normalized(), Eigen::Vector3d(2, 0, 1).normalized(),
          Eigen::Vector3d(-2, 0, 1).normalized()};
}

double held_displacement(const Gripper& g, const ValidationSettings& s) {
  return s.max_displacement > 0.0 ? s.max_displacement
                                  : kHeldSlideFraction * std::min(g.pad_width, g.pad_height);
}

double held_rotation(const Gripper& g, const ValidationSettings& s) {
  return s.max_rotation > 0.0 ? s.max_rotation : 0.5 * std::atan(g.friction);
}

void build_grasp_collision_model(const ValidationScene& scene, const GraspPose& grasp) {
  const ValidationScene::Impl& impl = scene.impl();
  impl.local_level(grasp, simulated_opening(impl.gripper, impl.settings, grasp.width));
}

DirectionResult simulate_grasp(const ValidationScene& scene_handle, SimulationState& state,
                               const GraspPose& grasp, const Eigen::Vector3d& gravity,
                               ValidationProtocol protocol) {
  const ValidationScene::Impl& scene = scene_handle.impl();
  const ValidationSettings& s = scene.settings;
  const Gripper& g = scene.gripper;
  DirectionResult result;
  result.gravity = gravity.normalized();
  result.protocol = protocol == ValidationProtocol::kTug ? protocol : ValidationProtocol::kShake;
  const double planned = grasp.width;
  if (planned > g.max_width + s.width_tolerance || planned < g.min_width - s.width_tolerance)
    return with(result, ValidationOutcome::kNotValidated,
                "the planned width is outside the stroke");
  const double opening = simulated_opening(g, s, planned);

  // The coarsest collision level that is the mesh under the pads and at every contact, then
  // the parts built around the grasp; past those, not_validated with the reason and the
  // distance.
  DirectionResult last = with(result, ValidationOutcome::kNotValidated, "");
  auto attempt_on = [&](const CollisionLevel& level, const char* name, mjModel* m, mjData* d,
                        bool& done) {
    done = false;
    DirectionResult attempt = result;
    const HullAgreement agreement =
        level.parts ? pad_region_on_parts(scene.mesh, *level.parts, g, grasp.tcp, opening,
                                          s.width_tolerance, s.part_tolerance)
                    : pad_region_on_hull(scene.mesh, scene.convexity, g, grasp.tcp, opening,
                                         s.width_tolerance, s.part_tolerance);
    attempt.pad_part_distance = agreement.worst_gap;
    if (!agreement.agrees) {
      last = with(attempt, ValidationOutcome::kNotValidated,
                  agreement.reason + " (" +
                      (std::isfinite(agreement.worst_gap) ? millimetres(agreement.worst_gap)
                                                          : std::string("no surface")) +
                      ", " + name + " level)");
      return;
    }
    attempt.collision_model = name;
    bool off_mesh = false;
    DirectionResult r = run_test(scene, level, m, d, grasp, attempt, opening, off_mesh);
    if (!off_mesh) {
      last = r;
      done = true;
      return;
    }
    r.reason += std::string(" (") + name + " level)";
    last = r;
  };
  bool done = false;
  if (scene.first_level == kHullLevel) {
    state.impl().ensure(kHullLevel);
    attempt_on(scene.level(kHullLevel), kHullLevelName, state.impl().models[kHullLevel].get(),
               state.impl().data[kHullLevel].get(), done);
    if (done) return last;
  }
  const CollisionLevel& local = scene.local_level(grasp, opening);
  state.impl().ensure_local(local);
  attempt_on(local, kLocalLevelName, state.impl().local_model.get(), state.impl().local_data.get(),
             done);
  if (done) return last;
  last.collision_model.clear();
  return last;
}

}  // namespace quadgrasp
