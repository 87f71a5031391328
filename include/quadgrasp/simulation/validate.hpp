// Physics validation of grasps in MuJoCo 2.2.2: a close-lift-shake test and a tug test.
//
// Input: the object (TriangleMesh in metres, object frame; its MassProperties at the chosen
// density or mass), the Gripper (the same model planning uses: pads, stroke, fingers, grip
// force, friction, pad softness), grasps (TCP pose in the object frame, planned width) and
// ValidationSettings. Output: one DirectionResult per grasp, gravity direction and protocol.
//
// The scene is built once per object (build_validation_scene: an MJCF model whose object
// meshes are written as binary STL into a MuJoCo virtual file system, so nothing touches the
// disk) and every test resets one SimulationState (mjData) per thread.
//
// Collision geometry. MuJoCo 2.2.2 collides a mesh geom as its convex hull. A convex object
// (hull / mesh volume <= concave_volume_ratio) is its own mesh. A concave object is one body
// with one mesh geom per part of a convex decomposition (decomposition.hpp; the coarse
// level, then, for a grasp the coarse parts misrepresent, parts built around the grasp:
// local_parts.hpp), mass and inertia always the mesh's (explicit inertial). A grasp is
// simulated on the first level whose parts lie within part_tolerance of the mesh under both
// pads (rays over each pad, concavity.hpp) and whose contacts lie on the mesh; else
// `not_validated`, with the reason and the distance.
//
// The test, in the object frame (the object starts at rest at the identity pose):
//  1. pre-grasp: the open gripper at the TCP pose; a hand-object penetration deeper than
//     penetration_tolerance, on the mesh, is `collision`;
//  2. close: both fingers (slide joints, coupled by an equality constraint, each driven by a
//     motor whose force is the grip force) close on the weightless object for close_duration;
//     both pads must touch and the contact width (the fingers' gap plus each pad's
//     indentation, i.e. where the object's surface is) must be within width_tolerance of the
//     planned width, else `shape_mismatch`;
//  3. weight: the object's weight m g along the test's gravity direction is applied (as an
//     external force at its centre of mass, so one model serves every direction) over
//     release_duration;
//  4. lift: the hand rises lift_height against gravity (minimum-jerk profile), then
//     - shake: shake_amplitude along and across gravity and shake_angle about the grasp axis
//       at shake_frequency for shake_duration (smooth envelope), then settles;
//     - tug (as NVIDIA's GraspDataGen): hold tug_hold_duration, then five tugs of
//       tug_duration each, a force tug_factor x m g along (0,0,1), (0,2,1), (0,-2,1), (2,0,1),
//       (-2,0,1) normalised, in the TCP frame (z = approach);
//  5. judge: a pad lost contact: `dropped`; the object touches the palm: `on_palm`; tug:
//     else `held`; shake: relative to the pads, the object's centre of mass moved less than
//     max_displacement and it turned less than max_rotation since the close: `held`,
//     otherwise `slipped`.
// The hand is driven kinematically: its free joint's position and velocity are prescribed
// every step, so contacts see the hand's true velocity (a mocap body's motion is invisible
// to the contact solver's friction).
//
// No process-wide MuJoCo hook is installed: warnings are read from mjData (reset_quietly in
// the implementation keeps MuJoCo from printing them) and model errors from mj_loadXML's
// error buffer.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadgrasp/core/units.hpp"
#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/mass.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/model/object_model.hpp"
#include "quadgrasp/quality/rating.hpp"  // kStandardGravity (one definition for both stages)
#include "quadgrasp/simulation/concavity.hpp"
#include "quadgrasp/simulation/decomposition.hpp"

namespace quadgrasp {

/// Default torsion radius over the smaller pad side: a uniform line contact across the pad
/// (a curved surface's contact, the common case) has mean radius L/4 about its centre.
inline constexpr double kDefaultTorsionFraction = 0.25;

/// Held: the largest centre-of-mass slide relative to the pads, as a fraction of the smaller
/// pad side. A quarter keeps the contact within the pad's central half, where the planned
/// contact (centred on the pad) and its torsion radius still describe it; a grasp that does
/// not slide moves far less (the soft contacts' elastic offset, well under 1 mm).
inline constexpr double kHeldSlideFraction = 0.25;

enum class ValidationProtocol { kShake, kTug, kBoth };

/// "shake", "tug", "both"; parse_protocol throws ConfigError for another name.
std::string to_string(ValidationProtocol protocol);
ValidationProtocol parse_protocol(const std::string& name);

/// Test settings; every field has a documented default (README.md, `quadgrasp validate`).
struct ValidationSettings {
  // MuJoCo solver (the measured settings under which two-finger grasps hold in 2.2.2).
  /// s, the largest step; 0.0005 is the accurate mode. A light object is simulated at a finer
  /// one (simulation_timestep).
  double timestep = 0.001;
  /// kg per newton of grip force: a grasp whose effective mass at the pads (grasp_effective_mass)
  /// is lighter than this times the grip force is simulated at timestep sqrt(m /
  /// (light_mass_per_newton F)), at least min_timestep_fraction of timestep. MuJoCo's contacts take
  /// a time constant of solref_min_steps steps (their stiffness scales with the mass the contact
  /// moves), so the pads sink into a light object by about F (solref_min_steps dt)^2 / m, and the
  /// finer step keeps that at its depth for a mass of light_mass_per_newton F at timestep. Measured
  /// at 1 ms and 20 N (docs/validation.md): a 10 mm cube of 10 g and a rod 8 mm across of 20 g,
  /// held near the pads' edge, are pushed out of the closing pads, and both hold at 0.7 ms.
  double light_mass_per_newton = 0.002;
  double min_timestep_fraction = 0.1;
  double impratio = 10.0;    ///< friction-to-normal impedance ratio (elliptic cones)
  int solref_min_steps = 3;  ///< contact time constant >= this many time steps
  /// MuJoCo's no-slip post-pass iterations: removes the creep soft friction shows under a
  /// steady load inside the friction cone (a held object turns slowly without it); it does
  /// not change the force at which grasps fail.
  int noslip_iterations = 3;
  /// Torsional friction radius e (m): MuJoCo's torsional coefficient is friction * e, the
  /// torque a pad's pressure patch resists per newton of grip (MuJoCo represents a patch by
  /// one to four points). Used for a pad whose grasp carries no planned radius
  /// (GraspPose::torsion_radius); <= 0: kDefaultTorsionFraction of the smaller pad side.
  double torsion_radius = 0.0;
  // Gripper motion.
  double pregrasp_clearance = 0.01;  ///< m per side: open width = planned + 2 x this (<= max)
  double close_speed = 0.1;          ///< m/s, finger speed while closing (sets joint damping)
  double close_duration = 0.3;       ///< s
  double release_duration = 0.1;     ///< s, the weight ramps in
  double lift_height = 0.10;         ///< m
  double lift_duration = 0.5;        ///< s
  double hold_duration = 0.1;        ///< s, between lift and shake
  double shake_amplitude = 0.02;     ///< m, along gravity and across it
  double shake_angle = 5.0 / kDegreesPerRadian;  ///< rad (5 degrees), about the closing axis
  double shake_frequency = 2.0;                  ///< Hz
  double shake_duration = 1.5;                   ///< s
  double shake_ramp = 0.25;      ///< s, envelope rise and fall within shake_duration
  double settle_duration = 0.2;  ///< s
  // Tug test.
  double tug_hold_duration = 1.0;  ///< s, after the lift
  double tug_duration = 0.5;       ///< s per tug
  double tug_factor = 1.0;         ///< tug force over the object's weight
  ValidationProtocol protocol = ValidationProtocol::kShake;
  // Judging.
  double penetration_tolerance = 0.001;  ///< m, pre-grasp
  double width_tolerance = 0.003;        ///< m, contact vs planned width
  /// m, object CoM relative to the pads; <= 0: kHeldSlideFraction x the smaller pad side.
  double max_displacement = 0.0;
  /// rad, relative to the pads; <= 0: half the friction cone's half-angle, atan(friction) / 2
  /// (a planned contact normal tilted that far stays well inside its cone).
  double max_rotation = 0.0;
  double lost_distance = 0.05;  ///< m, CoM this far from its held place: stop early, dropped
  // Concave objects.
  double concave_volume_ratio = kConcaveVolumeRatio;  ///< hull / mesh volume above: concave
  /// m, the parts stand in for the mesh under a pad within this: half the width tolerance,
  /// so the two pads' geometric error together stays within the width check.
  double part_tolerance = 0.0015;
  double grip_force = -1.0;  ///< N per finger; < 0: the gripper's grip_force
};

/// The displacement and rotation limits of `held` for this gripper (settings or defaults).
double held_displacement(const Gripper& gripper, const ValidationSettings& settings);
double held_rotation(const Gripper& gripper, const ValidationSettings& settings);  ///< rad

enum class ValidationOutcome {
  kHeld,
  kDropped,
  kSlipped,
  kCollision,
  kShapeMismatch,
  kNotValidated,
  kOnPalm
};

/// "held", "dropped", "slipped", "collision", "shape_mismatch", "not_validated", "on_palm".
std::string to_string(ValidationOutcome outcome);

/// A grasp to test: its rank in the plan, TCP pose (object frame, metres), planned width
/// and, optionally, each pad's planned torsion radius.
struct GraspPose {
  int rank = 0;
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  double width = 0.0;  ///< m, between the pad surfaces
  /// m, the planned torsion radius e of the contact under each pad: [0] the left pad (TCP -x
  /// side), [1] the right pad (TCP +x). The pad's torsional friction coefficient in the test
  /// is friction * e (MuJoCo geom friction[1]); <= 0: ValidationSettings::torsion_radius.
  std::array<double, 2> torsion_radius = {0.0, 0.0};
};

/// The pad (0 left, 1 right) a contact at `position` (object frame) belongs to: the side of
/// the TCP frame's y-z plane it lies on.
int pad_side(const Eigen::Isometry3d& tcp, const Eigen::Vector3d& position);

/// One test: one grasp under one gravity direction.
struct DirectionResult {
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< unit vector, object frame
  ValidationOutcome result = ValidationOutcome::kNotValidated;
  std::string reason;                  ///< why, for every result but held
  double displacement = 0.0;           ///< m, object CoM relative to the hand since the close
  double rotation = 0.0;               ///< rad, object relative to the pads since the close
  std::optional<double> closed_width;  ///< m, the fingers' pad gap after closing
  /// m, closed_width plus both pads' indentation: where the object's surface is (judged).
  std::optional<double> contact_width;
  double simulated_time = 0.0;  ///< s of simulated time
  double timestep = 0.0;  ///< s, the step simulated (simulation_timestep; 0 when not simulated)
  ValidationProtocol protocol = ValidationProtocol::kShake;  ///< kShake or kTug
  /// "mesh" (a convex object), "coarse" (decomposition parts) or "local" (parts built
  /// around the grasp); empty when the grasp was not simulated.
  std::string collision_model;
  /// m, the largest distance between the parts and the mesh under the pads (rays over each
  /// pad) at the level simulated, or at the finest level tried when not_validated.
  double pad_part_distance = 0.0;
};

struct GraspValidation {
  int rank = 0;
  std::vector<DirectionResult> directions;
  double held_fraction = 0.0;        ///< held tests / all tests (every protocol run)
  double shake_held_fraction = 0.0;  ///< over the shake tests (0 when none ran)
  double tug_held_fraction = 0.0;    ///< over the tug tests (0 when none ran)
  /// m, the torsion radius simulated at each pad ([0] left, [1] right): the planned one, or
  /// the settings' default where the grasp carries none.
  std::array<double, 2> torsion_radius = {0.0, 0.0};
};

/// The object's validation scene: the compiled MuJoCo model (opaque), built once per object.
class ValidationScene {
 public:
  struct Impl;
  explicit ValidationScene(std::unique_ptr<Impl> impl);
  ValidationScene(ValidationScene&&) noexcept;
  ValidationScene& operator=(ValidationScene&&) noexcept;
  ~ValidationScene();
  const Impl& impl() const { return *impl_; }

  const ConvexityAnalysis& convexity() const;
  double object_mass() const;        ///< kg
  double grip_force() const;         ///< N per finger, as simulated
  double held_displacement() const;  ///< m, the limit judged
  double held_rotation() const;      ///< rad, the limit judged
  /// Convex parts of the coarse decomposition; 0 for a convex object whose grasps all lay
  /// on its mesh (the coarse level is built for the first grasp that needs it).
  int coarse_parts() const;
  /// Collision models built around a grasp so far (local_parts.hpp).
  int local_models() const;

 private:
  std::unique_ptr<Impl> impl_;
};

/// One simulation state (an mjData) for one thread.
class SimulationState {
 public:
  struct Impl;
  explicit SimulationState(const ValidationScene& scene);
  SimulationState(SimulationState&&) noexcept;
  SimulationState& operator=(SimulationState&&) noexcept;
  ~SimulationState();
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// s, the step a grasp of effective mass `mass` (kg) held with `grip_force` (N per finger) is
/// simulated at (ValidationSettings::light_mass_per_newton).
double simulation_timestep(const ValidationSettings& settings, double mass, double grip_force);

/// kg, the mass a pad pushing along the closing axis moves at its contact: the lesser over
/// the two contacts (the TCP +- width / 2 along its x) of 1 / (1/m + (r x n)^T I^-1 (r x n)),
/// r from the centre of mass, I about it (Featherstone, Rigid Body Dynamics Algorithms, 2008,
/// the inverse inertia at a point). A glass held by its stem far below its bowl moves like a
/// third of its mass.
double grasp_effective_mass(const MassProperties& mass, const Eigen::Isometry3d& tcp, double width);

/// Builds the scene (a concave object: its coarse decomposition, from `cache` when given, so
/// scenes of one mesh at several grip forces decompose it once). `mass` must be the mesh's
/// mass properties (at the density or scaled to the given mass). Throws InputError when
/// MuJoCo rejects the mesh, ConfigError for invalid settings or gripper values. Not
/// concurrently with another MuJoCo model compile: MuJoCo 2.2.2's compiler swaps its
/// process-wide error handlers while it runs (the levels built around grasps compile inside
/// validate_grasps, one at a time per scene).
ValidationScene build_validation_scene(const TriangleMesh& mesh, const MassProperties& mass,
                                       const Gripper& gripper, const ValidationSettings& settings,
                                       std::shared_ptr<DecompositionCache> cache = nullptr);
/// The same for the object: its mesh and BVH, its hull and its mass properties at its mass.
ValidationScene build_validation_scene(const ObjectModel& object, const Gripper& gripper,
                                       const ValidationSettings& settings,
                                       std::shared_ptr<DecompositionCache> cache = nullptr);

/// Builds the collision model around the grasp (local_parts.hpp) now, as simulate_grasp does
/// on the first test of a grasp whose pads are off the mesh's hull (for benchmarks and
/// warm-up; once per grasp and scene, thread-safe).
void build_grasp_collision_model(const ValidationScene& scene, const GraspPose& grasp);

/// Runs one test (see the top of this header), resetting `state` first. `protocol` is
/// kShake or kTug.
DirectionResult simulate_grasp(const ValidationScene& scene, SimulationState& state,
                               const GraspPose& grasp, const Eigen::Vector3d& gravity,
                               ValidationProtocol protocol = ValidationProtocol::kShake);

/// The tug directions (unit, TCP frame): (0,0,1), (0,2,1), (0,-2,1), (2,0,1), (-2,0,1)
/// normalised.
std::vector<Eigen::Vector3d> tug_directions();

/// The gravity directions (unit, object frame) of a grasp: first the approach direction
/// (TCP +z) pointing down, then, for count <= 6, the TCP frame's +y, -y, +x, -x, -z in that
/// order; for count > 6, count - 1 further directions on a Fibonacci spiral over the sphere
/// (in the TCP frame). Deterministic.
std::vector<Eigen::Vector3d> gravity_directions(const Eigen::Isometry3d& tcp, int count);

/// Tests every grasp in every one of `directions` gravity directions with the settings'
/// protocol (both: shake then tug per direction) on `jobs` threads (one SimulationState
/// each). The result is the same for any jobs.
std::vector<GraspValidation> validate_grasps(const ValidationScene& scene,
                                             const std::vector<GraspPose>& grasps, int directions,
                                             int jobs = 1);

}  // namespace quadgrasp
