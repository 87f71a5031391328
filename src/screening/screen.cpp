#include "quadgrasp/screening/screen.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "quadgrasp/candidates/antipodal.hpp"

namespace quadgrasp {

class PadTouchCache {
 public:
  // A pad's mirrors are named by the in-plane axes they reverse (bit 0: axis_u, bit 1: axis_v):
  // 1 the other closing sense's pad (y = z x (-x)), 3 the approach reversed's (y and z), 2 both.
  // A set of mirrors has bit m set for mirror m.
  static constexpr unsigned kSenseReversed = 1u << 1;
  static constexpr unsigned kApproachReversed = 1u << 3;
  static constexpr unsigned kAllMirrors = (1u << 1) | (1u << 2) | (1u << 3);

  // pad_first_touch(bvh, pad, behind, ahead), bit for bit (see the header); on a miss, the
  // pad's mirrors in `mirrors` (a set, above) are searched with it and kept for later.
  std::optional<PadTouch> touch(const MeshBvh& bvh, const PadPlane& pad, double behind,
                                double ahead, unsigned mirrors) {
    // The prism's key: the axes signed so that their first non-zero component is positive (a
    // reversed axis gets the same key: negation is exact); which signs the pad has, its variant.
    const auto sign = [](const Eigen::Vector3d& axis) {
      for (int k = 0; k < 3; ++k)
        if (axis[k] != 0.0) return axis[k] < 0.0 ? -1.0 : 1.0;
      return 1.0;
    };
    const double su = sign(pad.axis_u), sv = sign(pad.axis_v);
    Key key{};
    size_t n = 0;
    const auto put = [&](double x) { key[n++] = std::bit_cast<std::uint64_t>(x); };
    for (const Eigen::Vector3d& x : {pad.center, pad.closing, Eigen::Vector3d(su * pad.axis_u),
                                     Eigen::Vector3d(sv * pad.axis_v)})
      for (int k = 0; k < 3; ++k) put(x[k]);
    for (double x : {pad.half_u, pad.half_v, behind, ahead}) put(x);
    const size_t variant = (su < 0.0 ? 1u : 0u) | (sv < 0.0 ? 2u : 0u);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto it = entries_.find(key);
      if (it != entries_.end() && it->second.known[variant]) return it->second.touch[variant];
    }
    // The pad and its mirrors in one search; outside the lock, so that threads search at once
    // (the same pad gives the same touches, whichever thread stores them).
    std::vector<size_t> masks = {0};
    std::vector<PadPlane> pads = {pad};
    for (size_t m = 1; m < kVariants; ++m)
      if (((mirrors >> m) & 1u) != 0) {
        PadPlane mirrored = pad;
        if ((m & 1u) != 0) mirrored.axis_u = -pad.axis_u;
        if ((m & 2u) != 0) mirrored.axis_v = -pad.axis_v;
        masks.push_back(m);
        pads.push_back(mirrored);
      }
    const std::vector<std::optional<PadTouch>> found = pad_first_touches(bvh, pads, behind, ahead);
    const std::lock_guard<std::mutex> lock(mutex_);
    Entry& e = entries_[key];
    for (size_t q = 0; q < masks.size(); ++q) {
      e.touch[variant ^ masks[q]] = found[q];
      e.known[variant ^ masks[q]] = true;
    }
    return e.touch[variant];
  }

 private:
  // center, closing, the two signed axes, half_u, half_v, behind, ahead: their bits.
  using Key = std::array<std::uint64_t, 16>;
  static constexpr size_t kVariants = 4;  // each axis as keyed or reversed
  struct Entry {
    std::array<std::optional<PadTouch>, kVariants> touch;  // per variant (bit 0: axis_u
    std::array<bool, kVariants> known{};                   // reversed, bit 1: axis_v reversed)
  };
  std::mutex mutex_;
  std::map<Key, Entry> entries_;
};

MeshUnderPads mesh_under_pads(const MeshBvh& bvh) {
  return MeshUnderPads{&bvh, std::make_shared<PadTouchCache>()};
}

SupportPlane lowest_support(const TriangleMesh& mesh) {
  SupportPlane plane;
  plane.offset = mesh.vertices.empty() ? 0.0 : bounding_box(mesh).min.z();
  return plane;
}

SupportPlane support_plane(const Eigen::Vector3d& normal, double offset) {
  if (!normal.allFinite() || !std::isfinite(offset) || !(normal.norm() > 0.0))
    throw std::invalid_argument("the support plane needs a non-zero normal and finite numbers");
  // n . x = D with n scaled to unit length: D scales with it.
  return SupportPlane{normal / normal.norm(), offset / normal.norm()};
}

double support_clearance(const Gripper& gripper, const Eigen::Isometry3d& tcp, double opening,
                         const SupportPlane& support) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const GripperBox& box : gripper_boxes(gripper, opening)) {
    const Eigen::Isometry3d pose = tcp * box.pose;
    // The lowest corner: the centre's height less the half-extents along the normal.
    const Eigen::Vector3d n_box = pose.linear().transpose() * support.normal;
    lowest = std::min(lowest,
                      support.height(pose.translation()) - n_box.cwiseAbs().dot(box.half_extents));
  }
  return lowest;
}

namespace {

bool is_pad(const std::string& part) { return part.rfind("pad", 0) == 0; }

// Turns a gripper box into the one the collision test takes: a pad without the inner layer
// the soft rubber may indent (kept: [w/2 + allowance, w/2 + t]); false when the allowance
// takes all of it.
bool collision_box(GripperBox& box, const Gripper& gripper, double opening,
                   double contact_allowance) {
  if (!is_pad(box.part)) return true;
  const double kept = gripper.pad_thickness - contact_allowance;
  if (kept <= 0.0) return false;
  const double side = box.pose.translation().x() < 0.0 ? -1.0 : 1.0;
  box.half_extents.x() = 0.5 * kept;
  box.pose.translation().x() = side * (0.5 * opening + contact_allowance + 0.5 * kept);
  return true;
}

// Tests one group of `boxes` (gripper_boxes' at this opening), the pads or the other parts,
// in the boxes' order: whether any collides, each colliding part appended to `parts` when
// given; with first_only, stops at the first. Each box is turned into its collision box in
// place, so a group is tested once.
bool test_group(std::vector<GripperBox>& boxes, bool pads, bool first_only,
                const CollisionModel& object, const Gripper& gripper, const Eigen::Isometry3d& tcp,
                double opening, double contact_allowance, std::vector<std::string>* parts) {
  bool any = false;
  for (GripperBox& box : boxes)
    if (is_pad(box.part) == pads && collision_box(box, gripper, opening, contact_allowance) &&
        box_intersects_solid(object, tcp * box.pose, box.half_extents)) {
      any = true;
      if (parts) parts->push_back(box.part);
      if (first_only) break;
    }
  return any;
}

// Whether colliding_parts would be non-empty, stopping at the first part that collides; the
// pads first, the parts the touching opening's bisection mostly finds colliding.
bool any_part_collides(const CollisionModel& object, const Gripper& gripper,
                       const Eigen::Isometry3d& tcp, double opening, double contact_allowance) {
  std::vector<GripperBox> boxes = gripper_boxes(gripper, opening);
  for (const bool pads : {true, false})
    if (test_group(boxes, pads, true, object, gripper, tcp, opening, contact_allowance, nullptr))
      return true;
  return false;
}

}  // namespace

std::vector<std::string> colliding_parts(const CollisionModel& object, const Gripper& gripper,
                                         const Eigen::Isometry3d& tcp, double opening,
                                         double contact_allowance) {
  std::vector<std::string> parts;
  for (GripperBox box : gripper_boxes(gripper, opening))
    if (collision_box(box, gripper, opening, contact_allowance) &&
        box_intersects_solid(object, tcp * box.pose, box.half_extents))
      parts.push_back(box.part);
  return parts;
}

namespace {

// colliding_parts, except that when a part other than a pad collides, that part alone: those
// parts are tested first (in gripper_boxes' order), then the pads (in theirs).
std::vector<std::string> colliding_parts_or_one(const CollisionModel& object,
                                                const Gripper& gripper,
                                                const Eigen::Isometry3d& tcp, double opening,
                                                double contact_allowance) {
  std::vector<std::string> parts;
  std::vector<GripperBox> boxes = gripper_boxes(gripper, opening);
  if (!test_group(boxes, false, true, object, gripper, tcp, opening, contact_allowance, &parts))
    test_group(boxes, true, false, object, gripper, tcp, opening, contact_allowance, &parts);
  return parts;
}

bool only_pads(const std::vector<std::string>& parts) {
  return std::all_of(parts.begin(), parts.end(), is_pad);
}

// The smallest opening in (width, widest] at which no gripper part meets the object, found by
// bisection (pad collisions only shrink as the pads move apart); none when even widest collides.
std::optional<double> touching_opening(const CollisionModel& object, const Gripper& gripper,
                                       const Candidate& c, double widest,
                                       const ScreeningOptions& options) {
  if (!(widest > c.width) ||
      any_part_collides(object, gripper, c.tcp, widest, options.contact_allowance))
    return std::nullopt;
  // 60 halvings take any stroke below a nanometre: the bound holds even for a resolution of 0.
  constexpr int kMaxBisections = 60;
  double colliding = c.width, free = widest;
  for (int step = 0; step < kMaxBisections && free - colliding > options.touch_resolution; ++step) {
    const double mid = 0.5 * (colliding + free);
    if (!any_part_collides(object, gripper, c.tcp, mid, options.contact_allowance))
      free = mid;
    else
      colliding = mid;
  }
  return free;
}

double surface_deviation(const Candidate& c, const std::vector<Surface>& surfaces) {
  double deviation = 0.0;
  for (int id : c.surfaces)
    if (id >= 0 && static_cast<size_t>(id) < surfaces.size())
      deviation = std::max(deviation, surfaces[static_cast<size_t>(id)].max_error);
  return deviation;
}

Rejection opening_test(double width, const Gripper& gripper, const ScreeningOptions& options) {
  if (width < gripper.min_width) return Rejection::kTooNarrow;
  if (width + options.width_margin > gripper.max_width) return Rejection::kTooWide;
  return Rejection::kNone;
}

// Closes both pads onto the mesh under them (see the header); false when a pad sees no mesh.
bool close_on_mesh(Candidate& c, const MeshUnderPads& under, const Gripper& gripper,
                   const ScreeningOptions& options, double surface_deviation) {
  const Eigen::Matrix3d axes = c.tcp.linear();
  const double behind = std::max(0.0, 0.5 * (gripper.max_width - options.width_margin - c.width));
  // The mirrors other postures likely ask for (only the work depends on it): a posture across
  // one patch is made with its approach reversed, across two in both closing senses and both
  // approach senses, a wall's mostly in both senses only (its approaches into the wall's end
  // are not reversed) (candidates/generate.cpp, wall.cpp).
  const unsigned mirrors = c.surfaces.size() == 1           ? PadTouchCache::kApproachReversed
                           : c.kind == CandidateKind::kWall ? PadTouchCache::kSenseReversed
                                                            : PadTouchCache::kAllMirrors;
  std::array<double, 2> touch{};
  std::array<Eigen::Vector3d, 2> point, normal;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    PadPlane pad;
    pad.center = c.tcp * Eigen::Vector3d(side * 0.5 * c.width, 0.0, 0.0);
    pad.axis_u = axes.col(1);
    pad.axis_v = axes.col(2);
    pad.closing = -side * axes.col(0);
    pad.half_u = 0.5 * gripper.pad_width;
    pad.half_v = 0.5 * gripper.pad_height;
    const std::optional<PadTouch> g =
        under.touches
            ? under.touches->touch(*under.bvh, pad, behind, gripper.pad_thickness, mirrors)
            : pad_first_touch(*under.bvh, pad, behind, gripper.pad_thickness);
    if (!g) return false;
    touch[static_cast<size_t>(i)] = g->gap;
    point[static_cast<size_t>(i)] =
        pad.center + g->uv.x() * pad.axis_u + g->uv.y() * pad.axis_v + g->gap * pad.closing;
    normal[static_cast<size_t>(i)] = face_normal(under.bvh->mesh(), g->face);
  }
  c.width -= touch[0] + touch[1];
  c.tcp.translation() += 0.5 * (touch[0] - touch[1]) * axes.col(0);
  for (size_t i = 0; i < 2 && i < c.contacts.size(); ++i)
    if (std::abs(touch[i]) > surface_deviation) {
      c.contacts[i].position = point[i];
      c.contacts[i].normal = normal[i];
      // The pad touches the mesh off its fitted surface (a rim before a recessed lid): that
      // surface's closed form no longer describes the contact, the mesh under the pad does.
      c.contacts[i].surface = -1;
    }
  return true;
}

}  // namespace

Candidate screen_candidate(Candidate c, const CollisionModel& object, const Gripper& gripper,
                           const ScreeningOptions& options, double surface_deviation,
                           const MeshUnderPads* under) {
  c.screened = true;
  c.closing_width = c.width;
  if (c.rejection != Rejection::kNone) return c;
  c.rejection = opening_test(c.width, gripper, options);
  if (c.rejection != Rejection::kNone) return c;
  if (options.contacts == ContactModel::kMesh && under != nullptr &&
      close_on_mesh(c, *under, gripper, options, surface_deviation)) {
    c.closing_width = c.width;
    c.rejection = opening_test(c.width, gripper, options);
    if (c.rejection != Rejection::kNone) return c;
  }
  const auto below_support = [&](double opening) {
    if (!options.support) return false;
    c.support_clearance = support_clearance(gripper, c.tcp, opening, *options.support);
    return c.support_clearance < options.support_clearance;
  };
  if (below_support(c.width)) {
    c.rejection = Rejection::kBelowSupport;
    return c;
  }
  c.colliding_parts =
      options.all_colliding_parts
          ? colliding_parts(object, gripper, c.tcp, c.width, options.contact_allowance)
          : colliding_parts_or_one(object, gripper, c.tcp, c.width, options.contact_allowance);
  if (!c.colliding_parts.empty() && only_pads(c.colliding_parts)) {
    const double per_side = std::min(surface_deviation, gripper.pad_thickness);
    const double widest =
        std::min(c.width + 2.0 * per_side, gripper.max_width - options.width_margin);
    if (const std::optional<double> touch = touching_opening(object, gripper, c, widest, options)) {
      c.closing_width = *touch;
      c.colliding_parts.clear();
    }
  }
  if (!c.colliding_parts.empty())
    c.rejection = Rejection::kCollision;
  else if (c.closing_width != c.width && below_support(c.closing_width))
    c.rejection = Rejection::kBelowSupport;
  return c;
}

std::vector<Candidate> screen_candidates(std::vector<Candidate> candidates,
                                         const CollisionModel& object, const Gripper& gripper,
                                         const ScreeningOptions& options,
                                         const std::vector<Surface>& surfaces,
                                         const MeshUnderPads* under) {
  for (Candidate& c : candidates) {
    const double deviation = surface_deviation(c, surfaces);
    c = screen_candidate(std::move(c), object, gripper, options, deviation, under);
  }
  return candidates;
}

std::vector<Candidate> screened_antipodal_candidates(
    const MeshBvh& surface, const CollisionModel& object, const std::vector<Surface>& surfaces,
    const Gripper& gripper, const CandidateOptions& candidate_options,
    const ScreeningOptions& screening_options, const MeshUnderPads* under) {
  const TriangleMesh& mesh = surface.mesh();
  std::vector<int> face_surface(static_cast<size_t>(mesh.face_count()), -1);
  for (const Surface& s : surfaces)
    for (int f : s.faces)
      if (f >= 0 && f < mesh.face_count()) face_surface[static_cast<size_t>(f)] = s.id;
  AntipodalOptions sampling = candidate_options.antipodal_sampling;
  sampling.friction = gripper.friction;
  sampling.min_width = gripper.min_width;
  sampling.max_width = gripper.max_width - screening_options.width_margin;
  if (!sampling.center_of_mass)
    return screen_candidates(antipodal_candidates(surface, face_surface, sampling), object, gripper,
                             screening_options, surfaces, under);
  // Nearest the centre of mass first: every pair is generated in that order and screened until
  // max_pairs pairs have a feasible posture (the lines nearest the centre of mass are often
  // out of the hand's reach: through a bowl's base, the palm meets its rim).
  const int wanted = sampling.max_pairs;
  sampling.max_pairs = std::max(sampling.points, 0);
  const std::vector<Candidate> all = antipodal_candidates(surface, face_surface, sampling);
  const size_t per_pair = static_cast<size_t>(std::max(sampling.approaches, 1));
  std::vector<Candidate> out;
  int kept = 0;
  for (size_t first = 0; first < all.size() && kept < wanted; first += per_pair) {
    const std::vector<Candidate> pair(
        all.begin() + static_cast<std::ptrdiff_t>(first),
        all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), first + per_pair)));
    std::vector<Candidate> screened =
        screen_candidates(pair, object, gripper, screening_options, surfaces, under);
    kept += std::any_of(screened.begin(), screened.end(),
                        [](const Candidate& c) { return c.feasible(); })
                ? 1
                : 0;
    out.insert(out.end(), std::make_move_iterator(screened.begin()),
               std::make_move_iterator(screened.end()));
  }
  return out;
}

namespace {

// Generates and screens; when nothing is feasible, antipodal pairs too (see the header).
std::vector<Candidate> generate_and_screen(const MeshBvh& surface, const CollisionModel& object,
                                           const std::vector<Surface>& surfaces,
                                           const Gripper& gripper,
                                           const CandidateOptions& candidate_options,
                                           const ScreeningOptions& screening_options) {
  const MeshUnderPads under = mesh_under_pads(surface);
  std::vector<Candidate> out =
      screen_candidates(generate_candidates(surface, surfaces, candidate_options), object, gripper,
                        screening_options, surfaces, &under);
  const bool any =
      std::any_of(out.begin(), out.end(), [](const Candidate& c) { return c.feasible(); });
  if (any || !candidate_options.antipodal) return out;
  std::vector<Candidate> more = screened_antipodal_candidates(
      surface, object, surfaces, gripper, candidate_options, screening_options, &under);
  out.insert(out.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  return out;
}

}  // namespace

std::vector<Candidate> plan_candidates(const ObjectModel& object,
                                       const std::vector<Surface>& surfaces, const Gripper& gripper,
                                       const CandidateOptions& candidate_options,
                                       const ScreeningOptions& screening_options) {
  return generate_and_screen(object.surface, object.collision, surfaces, gripper, candidate_options,
                             screening_options);
}

std::vector<Candidate> plan_candidates(const TriangleMesh& mesh,
                                       const std::vector<Surface>& surfaces, const Gripper& gripper,
                                       const CandidateOptions& candidate_options,
                                       const ScreeningOptions& screening_options) {
  const MeshBvh surface = build_mesh_bvh(mesh);
  return generate_and_screen(surface, build_collision_model(surface), surfaces, gripper,
                             candidate_options, screening_options);
}

}  // namespace quadgrasp
