// One close-lift-shake test (validate.hpp describes the stages).
#include <algorithm>
#include <cmath>
#include <numbers>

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

// The test's timeline, in seconds from the start of the close.
struct Timeline {
  double release, lift, hold, shake, settle, end;
  explicit Timeline(const ValidationSettings& s)
      : release(s.close_duration),
        lift(release + s.release_duration),
        hold(lift + s.lift_duration),
        shake(hold + s.hold_duration),
        settle(shake + s.shake_duration),
        end(settle + s.settle_duration) {}
};

// The prescribed hand motion: lift against gravity, then shake along and across gravity
// and about the grasp axis, under a smooth envelope so the motion starts and ends at rest.
struct HandTrajectory {
  Eigen::Isometry3d tcp;
  Eigen::Vector3d up, across;
  const ValidationSettings* s;
  Timeline times;

  double envelope(double tau) const {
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

bool is_hand_geom(const mjModel* m, int geom, const SceneIds& ids) {
  return m->geom_bodyid[geom] != ids.object_body;
}

struct ContactSummary {
  bool pad_left = false, pad_right = false;
  double deepest_hand_penetration = 0.0;  // m, >= 0
};

ContactSummary summarise_contacts(const mjModel* m, const mjData* d, const SceneIds& ids) {
  ContactSummary c;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& k = d->contact[i];
    const int other = k.geom1 == ids.object_geom   ? k.geom2
                      : k.geom2 == ids.object_geom ? k.geom1
                                                   : -1;
    if (other < 0 || !is_hand_geom(m, other, ids)) continue;
    c.pad_left |= other == ids.pad_left;
    c.pad_right |= other == ids.pad_right;
    c.deepest_hand_penetration = std::max(c.deepest_hand_penetration, -k.dist);
  }
  return c;
}

// For a concave object: every hand-object contact must lie on the mesh, not on a hull
// facet bridging a gap.
bool contacts_on_mesh(const ValidationScene::Impl& scene, const mjData* d) {
  const Eigen::Isometry3d object = body_pose(d, scene.ids.object_body);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& k = d->contact[i];
    if (k.geom1 != scene.ids.object_geom && k.geom2 != scene.ids.object_geom) continue;
    const Eigen::Vector3d p = object.inverse() * Eigen::Map<const Eigen::Vector3d>(k.pos);
    const double allowed = scene.settings.hull_tolerance + std::abs(k.dist);
    if (distance_to_mesh(scene.mesh, p) > allowed) return false;
  }
  return true;
}

bool unstable(const mjData* d) {
  return d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
         d->warning[mjWARN_BADQVEL].number > 0;
}

double closed_width(const ValidationScene::Impl& scene, const mjData* d) {
  const double inward =
      0.5 * (d->qpos[scene.ids.finger_left_qpos] + d->qpos[scene.ids.finger_right_qpos]);
  return scene.gripper.max_width - 2.0 * inward;
}

DirectionResult with(DirectionResult r, ValidationOutcome outcome, std::string reason) {
  r.result = outcome;
  r.reason = std::move(reason);
  return r;
}

}  // namespace

DirectionResult simulate_grasp(const ValidationScene& scene_handle, SimulationState& state,
                               const GraspPose& grasp, const Eigen::Vector3d& gravity) {
  const ValidationScene::Impl& scene = scene_handle.impl();
  const ValidationSettings& s = scene.settings;
  const Gripper& g = scene.gripper;
  const SceneIds& ids = scene.ids;
  mjModel* m = state.impl().model.get();
  mjData* d = state.impl().data.get();
  // Each pad's torsional friction from its contact's planned torsion radius (geom
  // friction[1]; the object's is 0, and MuJoCo takes the larger of a pair's two).
  for (int side = 0; side < 2; ++side) {
    const double planned_e = grasp.torsion_radius[static_cast<size_t>(side)];
    const double e = planned_e > 0.0 ? planned_e : scene.default_torsion_radius;
    const int pad = side == 0 ? ids.pad_left : ids.pad_right;
    m->geom_friction[3 * pad + 1] = g.friction * e;
  }

  DirectionResult result;
  result.gravity = gravity.normalized();
  const double planned = grasp.width;
  if (planned > g.max_width + s.width_tolerance || planned < g.min_width - s.width_tolerance)
    return with(result, ValidationOutcome::kNotValidated,
                "the planned width is outside the stroke");
  const double opening = std::clamp(planned + 2.0 * s.pregrasp_clearance, g.min_width, g.max_width);
  const bool concave = scene.convexity.concave;
  if (concave) {
    const HullAgreement agreement = pad_region_on_hull(
        scene.mesh, scene.convexity, g, grasp.tcp, opening, s.width_tolerance, s.hull_tolerance);
    if (!agreement.agrees) return with(result, ValidationOutcome::kNotValidated, agreement.reason);
  }

  // 1. Pre-grasp: the open hand at the TCP pose.
  mj_resetData(m, d);
  const double start = 0.5 * (g.max_width - opening);
  d->qpos[ids.finger_left_qpos] = start;
  d->qpos[ids.finger_right_qpos] = start;
  Eigen::Vector3d up = -result.gravity;
  Eigen::Vector3d across = grasp.tcp.linear().col(1) - up * up.dot(grasp.tcp.linear().col(1));
  if (across.norm() < 0.5)
    across = grasp.tcp.linear().col(0) - up * up.dot(grasp.tcp.linear().col(0));
  const HandTrajectory hand{grasp.tcp, up, across.normalized(), &s, Timeline(s)};
  hand.apply(0.0, d, ids);
  mj_forward(m, d);
  const ContactSummary pre = summarise_contacts(m, d, ids);
  if (pre.deepest_hand_penetration > s.penetration_tolerance) {
    return concave ? with(result, ValidationOutcome::kNotValidated,
                          "concave: the open gripper penetrates the convex hull")
                   : with(result, ValidationOutcome::kCollision,
                          "the open gripper penetrates the object");
  }

  // 2. Close on the weightless object.
  d->ctrl[ids.actuator_left] = scene.grip_force;
  d->ctrl[ids.actuator_right] = scene.grip_force;
  const Timeline& times = hand.times;
  const int close_steps = static_cast<int>(std::lround(times.release / s.timestep));
  for (int k = 0; k < close_steps; ++k) {
    hand.apply(d->time, d, ids);
    mj_step(m, d);
  }
  hand.apply(d->time, d, ids);
  mj_forward(m, d);
  result.simulated_time = d->time;
  result.closed_width = closed_width(scene, d);
  if (unstable(d))
    return with(result, ValidationOutcome::kNotValidated, "the simulation went unstable");
  const ContactSummary closed = summarise_contacts(m, d, ids);
  if (!closed.pad_left || !closed.pad_right)
    return with(result, ValidationOutcome::kShapeMismatch,
                "a pad does not touch the object after closing");
  if (std::abs(*result.closed_width - planned) > s.width_tolerance)
    return with(result, ValidationOutcome::kShapeMismatch,
                "the closed width differs from the planned width");
  if (concave && !contacts_on_mesh(scene, d))
    return with(result, ValidationOutcome::kNotValidated,
                "concave: a contact lies on the convex hull, off the mesh");

  const Eigen::Isometry3d hand0 = body_pose(d, ids.hand_body);
  const Eigen::Isometry3d object0 = body_pose(d, ids.object_body);
  const Eigen::Isometry3d relative0 = hand0.inverse() * object0;
  const Eigen::Vector3d com0 =
      hand0.inverse() * Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * ids.object_body);

  // 3-4. Weight, lift, shake, settle.
  const int end_steps = static_cast<int>(std::lround(times.end / s.timestep));
  const Eigen::Vector3d weight = scene.object_mass * kStandardGravity * result.gravity;
  mjtNum* force = d->xfrc_applied + 6 * ids.object_body;
  bool lost = false;
  for (int k = close_steps; k < end_steps; ++k) {
    const double ramp = s.release_duration > 0.0
                            ? std::clamp((d->time - times.release) / s.release_duration, 0.0, 1.0)
                            : 1.0;
    for (int i = 0; i < 3; ++i) force[i] = ramp * weight[i];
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

  // 5. Judge, relative to the hand.
  const Eigen::Isometry3d hand1 = body_pose(d, ids.hand_body);
  const Eigen::Isometry3d relative1 = hand1.inverse() * body_pose(d, ids.object_body);
  const Eigen::Vector3d com1 =
      hand1.inverse() * Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * ids.object_body);
  result.displacement = (com1 - com0).norm();
  result.rotation =
      Eigen::AngleAxisd(relative0.linear().transpose() * relative1.linear()).angle();
  const ContactSummary after = summarise_contacts(m, d, ids);
  if (lost || !after.pad_left || !after.pad_right)
    return with(result, ValidationOutcome::kDropped, "the object left a pad");
  if (concave && !contacts_on_mesh(scene, d))
    return with(result, ValidationOutcome::kNotValidated,
                "concave: a contact lies on the convex hull, off the mesh");
  if (result.displacement > s.max_displacement)
    return with(result, ValidationOutcome::kSlipped, "the object moved in the hand");
  if (result.rotation > s.max_rotation)
    return with(result, ValidationOutcome::kSlipped, "the object turned in the hand");
  result.result = ValidationOutcome::kHeld;
  return result;
}

}  // namespace quadgrasp
