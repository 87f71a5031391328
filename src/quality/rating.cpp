#include "quadgrasp/quality/rating.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "contact_setup.hpp"
#include "quadgrasp/core/parallel.hpp"
#include "quadgrasp/quality/curvature.hpp"
#include "quadgrasp/quality/mesh_contact.hpp"
#include "quadgrasp/quality/weight.hpp"

namespace quadgrasp {
namespace {

void check_finite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) throw std::invalid_argument(std::string(what) + " is not finite");
}

long long quantise(double x, double quantum) { return std::llround(x / quantum); }

// A unit vector as a line direction: the sign that makes its largest component positive.
Eigen::Vector3d line_direction(const Eigen::Vector3d& d) {
  Eigen::Index i = 0;
  d.cwiseAbs().maxCoeff(&i);
  return d(i) < 0.0 ? Eigen::Vector3d(-d) : d;
}

}  // namespace

std::array<PadFrame, 2> pad_frames(const Gripper& gripper, const Eigen::Isometry3d& tcp,
                                   double opening) {
  std::array<PadFrame, 2> pads;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    PadFrame& p = pads[static_cast<size_t>(i)];
    p.center = tcp * Eigen::Vector3d(side * 0.5 * opening, 0.0, 0.0);
    p.axis_u = tcp.linear().col(1).normalized();
    p.axis_v = tcp.linear().col(2).normalized();
    p.closing = -side * tcp.linear().col(0).normalized();
    p.half_u = 0.5 * gripper.pad_width;
    p.half_v = 0.5 * gripper.pad_height;
  }
  return pads;
}

PressureModel pressure_model_for(SurfaceType type, const Eigen::Vector2d& curvatures) {
  switch (type) {
    case SurfaceType::kPlane:
      return PressureModel::kUniform;
    case SurfaceType::kEllipsoid:
      return PressureModel::kParaboloid;
    case SurfaceType::kEllipticCylinder:
      return PressureModel::kParabolicCylinder;
    case SurfaceType::kHyperboloidOneSheet:
      return PressureModel::kHyperbolicParaboloid;
    default:
      return pressure_model_from_curvatures(curvatures);
  }
}

namespace detail {

ContactSetup contact_setup(const GraspContact& contact, const PadFrame& pad,
                           const Gripper& gripper) {
  if (contact.surface == nullptr) throw std::invalid_argument("grasp contact has no surface");
  check_finite(contact.position, "contact position");
  check_finite(contact.normal, "contact normal");
  check_finite(pad.center, "pad centre");
  if (!(pad.half_u > 0.0) || !(pad.half_v > 0.0))
    throw std::invalid_argument("pad half-sides must be positive");
  if (!(gripper.pad_thickness > 0.0) || !(gripper.pad_modulus > 0.0) || !(gripper.grip_force > 0.0))
    throw std::invalid_argument("gripper pad thickness, modulus and grip force must be positive");
  const Surface& s = *contact.surface;
  ContactSetup setup;
  RatedContact& r = setup.contact;
  r.surface_id = s.id;
  r.surface_type = s.type;
  r.position = contact.position;
  r.normal = contact.normal.normalized();
  const LocalShape shape = surface_local_shape(s, r.position, r.normal, pad.axis_u, pad.axis_v);
  r.tangent_u = shape.tangent_u;
  r.tangent_v = shape.tangent_v;
  // The pad rectangle in the contact's tangent coordinates (the pad's axes, projected on the
  // tangent plane; the half-sides follow the axis each tangent came from).
  const Eigen::Vector3d offset = pad.center - r.position;
  const bool swapped =
      std::abs(shape.tangent_u.dot(pad.axis_u)) < std::abs(shape.tangent_u.dot(pad.axis_v));
  const double hu = swapped ? pad.half_v : pad.half_u;
  const double hv = swapped ? pad.half_u : pad.half_v;
  const double ou = offset.dot(r.tangent_u), ov = offset.dot(r.tangent_v);
  r.pad = PadRectangle{ou - hu, ou + hu, ov - hv, ov + hv};
  setup.model = pressure_model_for(s.type, shape.curvatures);
  setup.hessian = shape.hessian;
  return setup;
}

RatedContact with_pressure(ContactSetup setup, const Gripper& gripper) {
  RatedContact& r = setup.contact;
  r.pressure = winkler_pressure(setup.model, setup.hessian, r.pad,
                                gripper.pad_modulus / gripper.pad_thickness, gripper.grip_force);
  r.center_of_pressure =
      r.position + r.pressure.center(0) * r.tangent_u + r.pressure.center(1) * r.tangent_v;
  return r;
}

}  // namespace detail

RatedContact rate_contact(const GraspContact& contact, const PadFrame& pad,
                          const Gripper& gripper) {
  return detail::with_pressure(detail::contact_setup(contact, pad, gripper), gripper);
}

std::string to_string(HoldClass hold_class) {
  switch (hold_class) {
    case HoldClass::kEveryOrientation:
      return "every_orientation";
    case HoldClass::kApproachDown:
      return "approach_down";
    case HoldClass::kNone:
      return "none";
  }
  return "unknown";
}

namespace {

// The class from the rating's figures scaled by `factor` (1: as they are; 2: the upper bounds
// of conservative figures, rating.hpp).
HoldClass hold_class_of(const GraspRating& g, double mass, double factor) {
  if (mass <= factor * g.max_mass) return HoldClass::kEveryOrientation;
  if (g.approach.squaredNorm() > 0.0 && mass <= factor * g.max_mass_approach_down)
    return HoldClass::kApproachDown;
  return HoldClass::kNone;
}

// Relative margin on the class thresholds for deciding them by bounds: far above the
// rounding of Qhull's facet offsets (about 1e-13 relative for these unit-scaled 6-D sets),
// so a bound decides a threshold only where the figure it bounds is on the same side too.
constexpr double kBoundDecisionMargin = 1e-6;

// Whether the pads' figures, known to lie between the soft contacts' (g's) and `upper` (kg),
// put the mass on the same side of every threshold of hold_class (factor 1) and
// hold_class_bound (factor 2) as both bounds do: for the rating's approach and for the
// approach reversed (with_reversed_approach).
struct ClassesDecided {
  bool as_made = false;
  bool reversed = false;
};
ClassesDecided classes_decided(const GraspRating& g, const WeightUpperBounds& upper_kg,
                               double mass) {
  const bool with_approach = g.approach.squaredNorm() > 0.0;
  ClassesDecided d{true, true};
  for (const double factor : {1.0, 2.0}) {
    const double need = mass / factor;
    auto decided = [&](double lower, double upper) {
      return need <= lower * (1.0 - kBoundDecisionMargin) ||
             need > upper * (1.0 + kBoundDecisionMargin);
    };
    if (need <= g.max_mass * (1.0 - kBoundDecisionMargin)) continue;  // every orientation
    if (!decided(g.max_mass, upper_kg.max_weight)) return ClassesDecided{};
    if (with_approach) {
      d.as_made = d.as_made && decided(g.max_mass_approach_down, upper_kg.along_down);
      d.reversed = d.reversed && decided(g.max_mass_approach_up, upper_kg.along_up);
    }
  }
  return d;
}

void set_hold_classes(GraspRating& g, double mass) {
  g.hold_class = hold_class_of(g, mass, 1.0);
  g.hold_class_bound = g.weight_exact ? g.hold_class : hold_class_of(g, mass, 2.0);
}

// A pair's cache key: its two contacts' keys in ascending order; swapped says whether the
// second contact's comes first.
struct PairKey {
  std::array<ContactKey, 2> contacts;
  bool swapped = false;
  std::pair<ContactKey, ContactKey> key;
};
PairKey pair_key(const std::array<GraspContact, 2>& contacts, const std::array<PadFrame, 2>& pads) {
  PairKey p;
  p.contacts = {contact_key(contacts[0], pads[0]), contact_key(contacts[1], pads[1])};
  p.swapped = p.contacts[1] < p.contacts[0];
  p.key =
      p.swapped ? std::pair{p.contacts[1], p.contacts[0]} : std::pair{p.contacts[0], p.contacts[1]};
  return p;
}

}  // namespace

GraspRating with_reversed_approach(GraspRating g, double mass) {
  g.approach = -g.approach;
  std::swap(g.max_mass_approach_down, g.max_mass_approach_up);
  set_hold_classes(g, mass);
  return g;
}

GraspRating rate_rated_contacts(const std::array<RatedContact, 2>& contacts, const Gripper& gripper,
                                const Eigen::Vector3d& center_of_mass, double torque_scale,
                                double mass, const RatingOptions& options,
                                const Eigen::Vector3d& approach) {
  check_finite(center_of_mass, "centre of mass");
  if (!(torque_scale > 0.0) || !std::isfinite(torque_scale))
    throw std::invalid_argument("torque scale must be positive");
  if (!(mass > 0.0) || !std::isfinite(mass)) throw std::invalid_argument("mass must be positive");
  if (!(gripper.friction >= 0.0)) throw std::invalid_argument("friction must be non-negative");
  GraspRating g;
  g.contacts = contacts;
  std::vector<SoftContact> soft;
  for (const RatedContact& c : contacts) {
    SoftContact s;
    s.position = c.center_of_pressure;
    s.normal = c.normal;
    s.tangent_u = c.tangent_u;
    s.friction = gripper.friction;
    s.torsion_radius = c.pressure.torsion_radius;
    for (const Eigen::Vector2d& x : c.pressure.support)
      s.region_support.push_back(c.position + x(0) * c.tangent_u + x(1) * c.tangent_v);
    soft.push_back(s);
  }
  const WrenchSpace ws = grasp_wrench_space(soft, center_of_mass, torque_scale, options.sampling);
  g.epsilon = ws.epsilon;
  g.score = std::clamp(ws.epsilon, 0.0, 1.0);
  g.force_closure = ws.epsilon > 0.0;
  g.hull_facets = ws.hull.facet_count();
  g.wrench_count = static_cast<int>(ws.wrenches.cols());
  g.torque_scale = torque_scale;
  g.total_normal_force = 2.0 * gripper.grip_force;
  g.weight = mass * options.gravity;
  const Eigen::Vector3d a = contacts[0].center_of_pressure, b = contacts[1].center_of_pressure;
  if ((b - a).norm() > 0.0) {
    const Eigen::Vector3d z =
        approach.squaredNorm() > 0.0 ? Eigen::Vector3d(approach.normalized()) : approach;
    // Lower bounds from N P (see the top); 2N P bounds from above.
    const double n = gripper.grip_force;
    // Each contact's wrench set for the weight (see the top).
    std::array<Eigen::Matrix<double, 6, Eigen::Dynamic>, 2> sets;
    for (size_t i = 0; i < 2; ++i) {
      sets[i] = contact_wrenches(soft[i], center_of_mass, torque_scale, options.sampling);
      if (options.patch_moments) {
        const auto extra = support_wrenches(soft[i], center_of_mass, torque_scale);
        sets[i].conservativeResize(Eigen::NoChange, sets[i].cols() + extra.cols());
        sets[i].rightCols(extra.cols()) = extra;
      }
    }
    auto figures = [&](const HalfspaceHull& hull, bool exact) {
      const WeightCheck w = check_weight(hull, n, g.weight, center_of_mass, a, b, torque_scale,
                                         options.offset_directions);
      g.weight_exact = exact;
      g.holds_weight = w.holds_weight;
      g.max_mass = w.max_weight / options.gravity;
      g.com_offset = w.com_offset;
      g.max_com_offset = w.max_com_offset;
      if (z.squaredNorm() > 0.0) {
        g.approach = z;
        g.max_mass_approach_down = max_weight_along(hull, n, z) / options.gravity;
        g.max_mass_approach_up = max_weight_along(hull, n, -z) / options.gravity;
      }
    };
    // Without force closure the soft contacts' sets hold nothing; the pads' may.
    if (options.exact_weight && (g.force_closure || options.patch_moments)) {
      figures(per_finger_hull(sets[0], sets[1]), true);
    } else {
      // N P of the soft contacts bounds either model's figures from below; where it does not
      // already hold the weight in every orientation, the pads' P (its 6-D hull costs some 3x
      // more) bounds them closer.
      figures(ws.hull, false);
      if (options.patch_moments && hold_class_of(g, mass, 1.0) != HoldClass::kEveryOrientation) {
        Eigen::Matrix<double, 6, Eigen::Dynamic> both(6, sets[0].cols() + sets[1].cols());
        both << sets[0], sets[1];
        bool decided = false;
        if (options.pads_hull_only_to_decide) {
          WeightUpperBounds upper = weight_upper_bounds(ws.hull, both, n, z);
          upper.max_weight /= options.gravity;
          upper.along_down /= options.gravity;
          upper.along_up /= options.gravity;
          const ClassesDecided d = classes_decided(g, upper, mass);
          decided = d.as_made;
          g.reversed_classes_open = !d.reversed;
        }
        if (decided)
          g.weight_from_soft = true;
        else {
          g.reversed_classes_open = false;
          figures(convex_hull(both), false);
        }
      }
    }
  }
  set_hold_classes(g, mass);
  return g;
}

GraspRating rate_grasp(const std::array<GraspContact, 2>& contacts,
                       const std::array<PadFrame, 2>& pads, const Gripper& gripper,
                       const Eigen::Vector3d& center_of_mass, double torque_scale, double mass,
                       const RatingOptions& options) {
  const std::array<RatedContact, 2> rated{rate_contact(contacts[0], pads[0], gripper),
                                          rate_contact(contacts[1], pads[1], gripper)};
  return rate_rated_contacts(rated, gripper, center_of_mass, torque_scale, mass, options,
                             pads[0].axis_v);
}

GraspRating rate_grasp(const ObjectModel& object, const std::array<GraspContact, 2>& contacts,
                       const std::array<PadFrame, 2>& pads, const Gripper& gripper,
                       const RatingOptions& options) {
  return rate_grasp(contacts, pads, gripper, object.center_of_mass(), object.torque_scale,
                    object.mass, options);
}

ContactKey contact_key(const GraspContact& contact, const PadFrame& pad) {
  ContactKey key;
  auto& v = key.values;
  v[0] = contact.surface ? contact.surface->id : -1;
  for (int i = 0; i < 3; ++i) {
    v[static_cast<size_t>(1 + i)] = quantise(contact.position(i), kContactKeyLength);
    v[static_cast<size_t>(4 + i)] = quantise(contact.normal.normalized()(i), kContactKeyDirection);
    v[static_cast<size_t>(7 + i)] = quantise(pad.center(i), kContactKeyLength);
  }
  // The rectangle is the same for +-axis_u and +-axis_v: key its axes as lines.
  const Eigen::Vector3d u = line_direction(pad.axis_u.normalized());
  const Eigen::Vector3d w = line_direction(pad.axis_v.normalized());
  for (int i = 0; i < 3; ++i) {
    v[static_cast<size_t>(10 + i)] = quantise(u(i), kContactKeyDirection);
    v[static_cast<size_t>(13 + i)] = quantise(w(i), kContactKeyDirection);
  }
  v[16] = quantise(pad.half_u, kContactKeyLength);
  v[17] = quantise(pad.half_v, kContactKeyLength);
  return key;
}

GraspRater::GraspRater(const Gripper& gripper, const Eigen::Vector3d& center_of_mass,
                       double torque_scale, double mass, const RatingOptions& options,
                       const MeshContactContext* mesh)
    : gripper_(gripper),
      center_of_mass_(center_of_mass),
      torque_scale_(torque_scale),
      mass_(mass),
      options_(options),
      mesh_(mesh) {}

GraspRater::GraspRater(const ObjectModel& object, const Gripper& gripper,
                       const RatingOptions& options, const MeshContactContext* mesh)
    : GraspRater(gripper, object.center_of_mass(), object.torque_scale, object.mass, options,
                 mesh) {}

const RatedContact& GraspRater::contact(const GraspContact& c, const PadFrame& pad,
                                        const ContactKey& key) {
  auto it = contacts_.find(key);
  if (it == contacts_.end()) it = contacts_.emplace(key, make_contact(c, pad)).first;
  return it->second;
}

RatedContact GraspRater::make_contact(const GraspContact& c, const PadFrame& pad) const {
  return mesh_ ? rate_contact_on_mesh(c, pad, gripper_, *mesh_) : rate_contact(c, pad, gripper_);
}

GraspRating GraspRater::rate(const std::array<GraspContact, 2>& contacts,
                             const std::array<PadFrame, 2>& pads) {
  return rate_with(contacts, pads, options_.exact_weight ? Figures::kExact : Figures::kAsOptions);
}

GraspRating GraspRater::rate_exact(const std::array<GraspContact, 2>& contacts,
                                   const std::array<PadFrame, 2>& pads) {
  return rate_with(contacts, pads, Figures::kExact);
}

GraspRating GraspRater::rate_with_pads_figures(const std::array<GraspContact, 2>& contacts,
                                               const std::array<PadFrame, 2>& pads) {
  return rate_with(contacts, pads, options_.exact_weight ? Figures::kExact : Figures::kPads);
}

void GraspRater::rate_ahead(const std::vector<Request>& requests, int jobs) {
  if (options_.exact_weight) return;  // rate() asks for the exact cache: left to it
  // Contacts first (a pair's rating reads its two), each from its first request.
  struct ContactJob {
    ContactKey key;
    const GraspContact* contact;
    const PadFrame* pad;
  };
  std::vector<PairKey> keys;
  keys.reserve(requests.size());
  for (const Request& r : requests) keys.push_back(pair_key(r.contacts, r.pads));
  std::vector<ContactJob> contact_jobs;
  std::set<ContactKey> queued;
  for (size_t q = 0; q < requests.size(); ++q)
    for (size_t i = 0; i < 2; ++i) {
      const ContactKey& k = keys[q].contacts[i];
      if (!contacts_.contains(k) && queued.insert(k).second)
        contact_jobs.push_back({k, &requests[q].contacts[i], &requests[q].pads[i]});
    }
  std::vector<std::optional<RatedContact>> rated(contact_jobs.size());
  parallel_for(contact_jobs.size(), jobs, [&](size_t j) {
    const ContactJob& job = contact_jobs[j];
    try {
      rated[j] = make_contact(*job.contact, *job.pad);
    } catch (const std::exception&) {
      // rate() meets it again, at the request that names it
    }
  });
  for (size_t j = 0; j < contact_jobs.size(); ++j)
    if (rated[j]) contacts_.emplace(contact_jobs[j].key, std::move(*rated[j]));
  // Then the pairs whose contacts are both rated.
  struct PairJob {
    std::pair<ContactKey, ContactKey> key;
    std::array<const RatedContact*, 2> ordered;
    Eigen::Vector3d approach;
  };
  std::vector<PairJob> pair_jobs;
  std::set<std::pair<ContactKey, ContactKey>> pairs_queued;
  for (size_t q = 0; q < requests.size(); ++q) {
    const PairKey& p = keys[q];
    const auto c0 = contacts_.find(p.contacts[0]), c1 = contacts_.find(p.contacts[1]);
    if (c0 == contacts_.end() || c1 == contacts_.end() || grasps_.contains(p.key) ||
        !pairs_queued.insert(p.key).second)
      continue;
    const RatedContact* first = &c0->second;
    const RatedContact* second = &c1->second;
    if (p.swapped) std::swap(first, second);
    pair_jobs.push_back({p.key, {first, second}, requests[q].pads[0].axis_v});
  }
  std::vector<std::optional<GraspRating>> made(pair_jobs.size());
  parallel_for(pair_jobs.size(), jobs, [&](size_t j) {
    const PairJob& job = pair_jobs[j];
    try {
      made[j] = rate_rated_contacts({*job.ordered[0], *job.ordered[1]}, gripper_, center_of_mass_,
                                    torque_scale_, mass_, options_, job.approach);
    } catch (const std::exception&) {
      // rate() meets it again
    }
  });
  for (size_t j = 0; j < pair_jobs.size(); ++j)
    if (made[j])
      grasps_.emplace(pair_jobs[j].key, PairRating{std::move(*made[j]), pair_jobs[j].approach});
}

GraspRating GraspRater::rate_with(const std::array<GraspContact, 2>& contacts,
                                  const std::array<PadFrame, 2>& pads, Figures figures) {
  ++requests_;
  const PairKey p = pair_key(contacts, pads);
  const bool swap = p.swapped;
  const bool exact = figures == Figures::kExact;
  auto& cache = exact ? exact_grasps_ : grasps_;
  auto it = cache.find(p.key);
  // A rating left with the soft contacts' figures is made again for the pads' from the same
  // contacts and approach, so it is the one made with them at first.
  const bool reversed = it != cache.end() && it->second.approach.dot(pads[0].axis_v) < 0.0;
  const bool remake =
      it != cache.end() && it->second.rating.weight_from_soft &&
      (figures == Figures::kPads || (reversed && it->second.rating.reversed_classes_open));
  if (it == cache.end() || remake) {
    const RatedContact& c0 = contact(contacts[0], pads[0], p.contacts[0]);
    const RatedContact& c1 = contact(contacts[1], pads[1], p.contacts[1]);
    const std::array<RatedContact, 2> ordered = swap ? std::array{c1, c0} : std::array{c0, c1};
    RatingOptions options = options_;
    options.exact_weight = exact;
    if (figures != Figures::kAsOptions || remake) options.pads_hull_only_to_decide = false;
    const Eigen::Vector3d approach = remake ? it->second.approach : pads[0].axis_v;
    PairRating made{rate_rated_contacts(ordered, gripper_, center_of_mass_, torque_scale_, mass_,
                                        options, approach),
                    approach};
    if (remake)
      it->second = std::move(made);
    else
      it = cache.emplace(p.key, std::move(made)).first;
  }
  // The key takes the pad axes as lines: a posture approaching from the other side shares
  // the rating with its approach-down figures turned round.
  const GraspRating& made = it->second.rating;
  GraspRating rating =
      made.approach.dot(pads[0].axis_v) < 0.0 ? with_reversed_approach(made, mass_) : made;
  if (swap) std::swap(rating.contacts[0], rating.contacts[1]);
  return rating;
}

}  // namespace quadgrasp
