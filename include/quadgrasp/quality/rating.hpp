// Rating a two-finger grasp: per-contact Winkler pressure, the soft-finger grasp wrench space
// and its Ferrari-Canny epsilon, and what a person can act on (does it hold the weight, how
// far off the grasp line may the centre of mass be).
//
// Inputs (plain data, object frame, SI): the two contacts (gripped surface, contact point,
// outward normal), the two pads' frames, the gripper (pad size, rubber thickness h and
// modulus K, friction mu, grip force N per finger), the object's centre of mass, the torque
// scale rho (m) and the object's mass (kg). Output: a GraspRating value.
//
// Weight: each finger presses with a normal force of at most N, so the grasp resists every
// wrench in N times the per-finger wrench set (weight.hpp: the Minkowski sum of the two
// contacts' wrench sets with the origin; not the pooled L1 space, which lets one finger carry
// 2N). A contact's wrench set here is its soft-finger wrenches and, with patch_moments, its
// unit normal force at the farthest points of its pressure region (support_wrenches): a pad
// pressed on a patch resists a moment about its face's axes by moving its centre of pressure,
// which point contacts cannot (a thin wall taken at its rim, the object's weight hanging off
// the grasp line along the closing axis, is held by that moment). P and S below are built
// from these sets. Gravity on a mass m with its centre at q is the wrench m g [u ; (q - c) x u /
// rho] (about c, the frame of the hull) for the direction u of gravity in the object frame; the
// grasp holds it in every orientation iff that wrench lies in the scaled set for every unit
// u. Per facet (n_f, n_tau; d) of the per-finger hull this is
//   m g |n_f + n_tau x (q - c) / rho| <= N d.
// Approach down (the hand above the object, gravity along the approach axis z): the single
// direction u = z, max_mass_approach_down (weight.hpp max_weight_along). The hold class is
// every_orientation if it holds in every orientation, else approach_down if it holds so, else
// none. The score (epsilon) stays the paper's: the pooled L1 space P.
// Cost: the per-finger hull has ~3,000 facets in 6-D (81 points) against P's ~170, some 10x
// the time. Since P is in the per-finger set S and S in 2P (0 in P), N P gives lower and 2N P
// upper bounds of every figure. S is built only when RatingOptions::exact_weight asks for it
// (plan does for the grasps it reports, see plan.hpp); weight_exact says which: true, the
// figures and hold_class are S's; false, they are N P's (conservative, at most 2x low), and
// hold_class_bound is the class the upper bounds allow. With patch_moments, P is first that
// of the soft contacts alone (the wrench space's, already built: it lies in the pads' P, so
// it bounds from below too) and only where that does not hold the weight in every
// orientation the pads' P. Each facet of the soft contacts' P, moved out to the farthest of
// the pads' wrenches, bounds the pads' P from above; where those bounds and the soft
// contacts' figures put the mass on the same side of every class threshold (factor 1 and 2,
// both approach senses), the pads' P cannot change a class and need not be built
// (pads_hull_only_to_decide).
// holds_weight and max_mass evaluate it at q = c; max_com_offset is the largest s such that it
// holds for every q at distance <= s from the grasp line (the line through the two centres of
// pressure), in every orientation. (The paper reads its rating 0.0098 for 100 g as 1 cm: a
// torque m g s of 0.0098 N m, with unit force and torque scales; max_com_offset is that
// reading made exact for this gripper's force.)
//
// Contacts shared by several postures (a pair's postures differ only by the sense of the
// closing axis and of the approach) need not be rated twice: GraspRater caches contacts and
// grasps by a key of the contact's geometry.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/model/object_model.hpp"
#include "quadgrasp/quality/pressure.hpp"
#include "quadgrasp/quality/wrench_space.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2

/// One pad's contact face in the object frame.
struct PadFrame {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();    ///< centre of the pad's contact face, m
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitY();   ///< unit, along the pad's width (TCP y)
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitZ();   ///< unit, along its height (TCP z)
  Eigen::Vector3d closing = Eigen::Vector3d::UnitX();  ///< unit, toward the object (+-TCP x)
  double half_u = 0.01;                                ///< m, pad_width / 2
  double half_v = 0.01;                                ///< m, pad_height / 2
};

/// The two pads' faces for a TCP pose (object frame) and opening (m): [0] the left pad at
/// TCP x = -opening/2, [1] the right pad at +opening/2 (gripper.hpp's frame convention).
std::array<PadFrame, 2> pad_frames(const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                   double opening);

/// A finger's contact: where its pad touches the gripped surface.
struct GraspContact {
  const Surface* surface = nullptr;  ///< the gripped surface (not owned; outlives the call)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, on the surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< outward unit normal there
};

/// A contact with its pressure distribution.
struct RatedContact {
  int surface_id = -1;
  SurfaceType surface_type = SurfaceType::kDegenerate;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    ///< m, the contact point
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     ///< outward unit normal
  Eigen::Vector3d tangent_u = Eigen::Vector3d::UnitY();  ///< the pressure's u axis (object frame)
  Eigen::Vector3d tangent_v = Eigen::Vector3d::UnitZ();  ///< its v axis
  Eigen::Vector3d center_of_pressure = Eigen::Vector3d::Zero();  ///< m, where the wrench acts
  PadRectangle pad;          ///< the pad in (u, v) about the contact point
  ContactPressure pressure;  ///< model, delta, region, area, torsion radius e, clipped
};

struct RatingOptions {
  LimitSurfaceSampling sampling;      ///< limit-surface directions per contact
  double gravity = kStandardGravity;  ///< m/s^2
  /// Directions about the grasp line sampled (then refined) for max_com_offset.
  int offset_directions = 36;
  /// Always build the per-finger hull (exact weight figures), not only where the bounds
  /// cannot decide the hold class (see the top).
  bool exact_weight = false;
  /// The weight figures let each pad's centre of pressure move within its contact region
  /// (wrench_space.hpp support_wrenches), so a pad resists moments about its face's axes;
  /// false: the soft-finger point contacts of the wrench space alone. Epsilon is not affected.
  bool patch_moments = true;
  /// With patch_moments: build the pads' P only where the soft contacts' figures (lower
  /// bounds) and the pads' upper bounds (weight.hpp weight_upper_bounds, from the soft
  /// contacts' hull) leave hold_class or hold_class_bound open, for either sense of the
  /// approach; elsewhere the figures stay the soft contacts' (GraspRating::weight_from_soft).
  /// The classes are the same either way; the hull costs some 3x the soft contacts' (see the
  /// top). Plan sets it, and gives the grasps it reports the pads' figures.
  bool pads_hull_only_to_decide = false;
};

/// Which orientations of the hand a grasp holds the object's weight in (see the top).
enum class HoldClass { kEveryOrientation, kApproachDown, kNone };

/// "every_orientation", "approach_down", "none".
std::string to_string(HoldClass hold_class);

struct GraspRating {
  std::array<RatedContact, 2> contacts;
  double epsilon = 0.0;        ///< Ferrari-Canny, L1, unit total normal force, torque / rho
  double score = 0.0;          ///< the rating in [0, 1]: epsilon clamped to [0, 1]
  bool force_closure = false;  ///< epsilon > 0
  int hull_facets = 0;
  int wrench_count = 0;             ///< sampled contact wrenches in the hull
  double torque_scale = 0.0;        ///< rho, m
  double total_normal_force = 0.0;  ///< N, both fingers (2 x grip force)
  double weight = 0.0;              ///< N, m g
  bool holds_weight = false;        ///< holds the weight in every orientation (CoM where it is)
  double max_mass = 0.0;  ///< kg, the largest mass it holds so in every orientation (per finger)
  /// Unit, object frame: the approach axis (TCP z) the approach-down figures refer to; zero
  /// when the rating was made without one.
  Eigen::Vector3d approach = Eigen::Vector3d::Zero();
  /// kg, the largest mass held with gravity along +approach (the hand above the object).
  double max_mass_approach_down = 0.0;
  /// kg, the same with gravity along -approach (so a rating can be turned for the opposite
  /// approach sense without the hull).
  double max_mass_approach_up = 0.0;
  HoldClass hold_class = HoldClass::kNone;  ///< from the figures (see weight_exact)
  /// The best class the figures' upper bounds allow: hold_class when weight_exact.
  HoldClass hold_class_bound = HoldClass::kNone;
  /// True: max_mass, max_com_offset and the approach figures are the per-finger set's; false:
  /// the conservative lower bounds N P (the class was decided without the per-finger set).
  bool weight_exact = false;
  /// True: the figures are the soft contacts' N P alone, lower bounds of the pads' (the
  /// classes are the pads' all the same; RatingOptions::pads_hull_only_to_decide).
  bool weight_from_soft = false;
  /// With weight_from_soft: those figures decide the classes for this approach only, not with
  /// it reversed (with_reversed_approach then needs the pads' figures; GraspRater makes them).
  bool reversed_classes_open = false;
  double com_offset = 0.0;      ///< m, distance of the centre of mass from the grasp line
  double max_com_offset = 0.0;  ///< m, the largest such distance it tolerates (see top)
};

/// The contact's pressure: the local shape of its surface (curvature.hpp) in the pad's axes,
/// the pad rectangle about the contact point, the model the surface type calls for, k = K/h
/// and the grip force from the gripper. Throws std::invalid_argument (null surface, ...).
RatedContact rate_contact(const GraspContact& contact, const PadFrame& pad, const Gripper& gripper);

/// The model the paper's table assigns to a surface type (plane: uniform; ellipsoid:
/// paraboloid; elliptic cylinder: parabolic cylinder; hyperboloid of one sheet: hyperbolic
/// paraboloid); other types by their curvature at the contact.
PressureModel pressure_model_for(SurfaceType type, const Eigen::Vector2d& curvatures);

/// Rates a grasp whose contacts are already rated (the wrench space and the weight checks).
/// approach: the TCP's approach axis (unit, object frame) for the approach-down check; zero
/// leaves it out (then hold_class is every_orientation or none).
GraspRating rate_rated_contacts(const std::array<RatedContact, 2>& contacts, const Gripper& gripper,
                                const Eigen::Vector3d& center_of_mass, double torque_scale,
                                double mass, const RatingOptions& options = {},
                                const Eigen::Vector3d& approach = Eigen::Vector3d::Zero());

/// The rating as seen with the approach axis reversed (swaps the approach-down figures and
/// re-derives the hold class for the object's mass, kg). Not for a rating whose
/// reversed_classes_open is set (its figures do not decide the reversed classes).
GraspRating with_reversed_approach(GraspRating rating, double mass);

/// Rates a grasp (the approach axis from the pads' axis_v). See the top of this header. Throws
/// std::invalid_argument on bad input (null surface, torque_scale <= 0, mass <= 0, non-finite
/// values).
GraspRating rate_grasp(const std::array<GraspContact, 2>& contacts,
                       const std::array<PadFrame, 2>& pads, const Gripper& gripper,
                       const Eigen::Vector3d& center_of_mass, double torque_scale, double mass,
                       const RatingOptions& options = {});

/// The same for the object: its centre of mass, torque scale and mass from the model.
GraspRating rate_grasp(const ObjectModel& object, const std::array<GraspContact, 2>& contacts,
                       const std::array<PadFrame, 2>& pads, const Gripper& gripper,
                       const RatingOptions& options = {});

/// Lengths (m) and unit-vector components are rounded to these quanta in cache keys.
inline constexpr double kContactKeyLength = 1e-9;
inline constexpr double kContactKeyDirection = 1e-9;

/// A contact's identity for caching: surface, contact point, normal and the pad rectangle
/// (centre, axes up to sign, half-sides), rounded. Two postures that press the same pad on
/// the same spot share a key.
struct ContactKey {
  std::array<long long, 18> values{};
  auto operator<=>(const ContactKey&) const = default;
};
ContactKey contact_key(const GraspContact& contact, const PadFrame& pad);

/// Rates grasps of one object with one gripper, remembering every contact and every contact
/// pair it has rated, so that postures sharing contacts cost one rating. Not thread-safe; one
/// per planning run. Results are the same as rate_grasp's (up to the sign of the contact
/// axes, which the pressure and the wrench space do not depend on for an even number of
/// azimuths).
struct MeshContactContext;

class GraspRater {
 public:
  /// mesh: when given (not owned; outlives the rater), contacts are rated on the mesh under
  /// the pads (mesh_contact.hpp, rate_contact_on_mesh), else by the fitted closed forms.
  GraspRater(const Gripper& gripper, const Eigen::Vector3d& center_of_mass, double torque_scale,
             double mass, const RatingOptions& options = {},
             const MeshContactContext* mesh = nullptr);
  /// The rater of one object (its centre of mass, torque scale and mass) with one gripper.
  GraspRater(const ObjectModel& object, const Gripper& gripper, const RatingOptions& options = {},
             const MeshContactContext* mesh = nullptr);

  GraspRating rate(const std::array<GraspContact, 2>& contacts,
                   const std::array<PadFrame, 2>& pads);
  /// As rate, with the exact per-finger weight figures (RatingOptions::exact_weight).
  GraspRating rate_exact(const std::array<GraspContact, 2>& contacts,
                         const std::array<PadFrame, 2>& pads);

  /// As rate, with the pads' figures where rate left the soft contacts' (weight_from_soft;
  /// RatingOptions::pads_hull_only_to_decide): the rating rate_grasp gives without that option.
  GraspRating rate_with_pads_figures(const std::array<GraspContact, 2>& contacts,
                                     const std::array<PadFrame, 2>& pads);

  /// Rates ahead, on up to `jobs` threads, what rate() will be asked for these postures in
  /// this order: each contact and contact pair not yet rated, from the first posture that
  /// names it (as rate() would), so later rate() calls return exactly what they would have
  /// without it. A rating that throws is left for rate() to throw again.
  struct Request {
    std::array<GraspContact, 2> contacts;
    std::array<PadFrame, 2> pads;
  };
  void rate_ahead(const std::vector<Request>& requests, int jobs);

  std::size_t contacts_rated() const { return contacts_.size(); }  ///< distinct contacts
  std::size_t grasps_rated() const { return grasps_.size(); }      ///< distinct contact pairs
  std::size_t requests() const { return requests_; }

 private:
  const RatedContact& contact(const GraspContact& c, const PadFrame& pad, const ContactKey& key);
  RatedContact make_contact(const GraspContact& c, const PadFrame& pad) const;

  Gripper gripper_;
  Eigen::Vector3d center_of_mass_;
  double torque_scale_;
  double mass_;
  RatingOptions options_;
  const MeshContactContext* mesh_ = nullptr;
  std::map<ContactKey, RatedContact> contacts_;
  enum class Figures { kAsOptions, kPads, kExact };
  GraspRating rate_with(const std::array<GraspContact, 2>& contacts,
                        const std::array<PadFrame, 2>& pads, Figures figures);

  // A pair's rating with the approach axis it was made for (to make it again).
  struct PairRating {
    GraspRating rating;
    Eigen::Vector3d approach;
  };
  std::map<std::pair<ContactKey, ContactKey>, PairRating> grasps_;
  std::map<std::pair<ContactKey, ContactKey>, PairRating> exact_grasps_;
  std::size_t requests_ = 0;
};

}  // namespace quadgrasp
