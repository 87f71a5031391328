#include "quadgrasp/screening/screen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace quadgrasp {

SupportPlane lowest_support(const TriangleMesh& mesh) {
  SupportPlane plane;
  plane.offset = mesh.vertices.empty() ? 0.0 : bounding_box(mesh).min.z();
  return plane;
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

std::vector<std::string> colliding_parts(const CollisionModel& object, const Gripper& gripper,
                                         const Eigen::Isometry3d& tcp, double opening,
                                         double contact_allowance) {
  std::vector<std::string> parts;
  for (GripperBox box : gripper_boxes(gripper, opening)) {
    if (box.part.rfind("pad", 0) == 0) {
      // Drop the inner layer the soft rubber may indent: keep [w/2 + allowance, w/2 + t].
      const double kept = gripper.pad_thickness - contact_allowance;
      if (kept <= 0.0) continue;
      const double side = box.pose.translation().x() < 0.0 ? -1.0 : 1.0;
      box.half_extents.x() = 0.5 * kept;
      box.pose.translation().x() = side * (0.5 * opening + contact_allowance + 0.5 * kept);
    }
    if (box_intersects_solid(object, tcp * box.pose, box.half_extents)) parts.push_back(box.part);
  }
  return parts;
}

namespace {

bool only_pads(const std::vector<std::string>& parts) {
  return std::all_of(parts.begin(), parts.end(),
                     [](const std::string& part) { return part.rfind("pad", 0) == 0; });
}

// The smallest opening in (width, widest] at which no gripper part meets the object, found by
// bisection (pad collisions only shrink as the pads move apart); none when even widest collides.
std::optional<double> touching_opening(const CollisionModel& object, const Gripper& gripper,
                                       const Candidate& c, double widest,
                                       const ScreeningOptions& options) {
  if (!(widest > c.width) ||
      !colliding_parts(object, gripper, c.tcp, widest, options.contact_allowance).empty())
    return std::nullopt;
  // 60 halvings take any stroke below a nanometre: the bound holds even for a resolution of 0.
  constexpr int kMaxBisections = 60;
  double colliding = c.width, free = widest;
  for (int step = 0; step < kMaxBisections && free - colliding > options.touch_resolution; ++step) {
    const double mid = 0.5 * (colliding + free);
    if (colliding_parts(object, gripper, c.tcp, mid, options.contact_allowance).empty())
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

}  // namespace

Candidate screen_candidate(Candidate c, const CollisionModel& object, const Gripper& gripper,
                           const ScreeningOptions& options, double surface_deviation) {
  c.screened = true;
  c.closing_width = c.width;
  if (c.rejection != Rejection::kNone) return c;
  if (c.width < gripper.min_width) {
    c.rejection = Rejection::kTooNarrow;
    return c;
  }
  if (c.width + options.width_margin > gripper.max_width) {
    c.rejection = Rejection::kTooWide;
    return c;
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
  c.colliding_parts = colliding_parts(object, gripper, c.tcp, c.width, options.contact_allowance);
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
                                         const std::vector<Surface>& surfaces) {
  for (Candidate& c : candidates) {
    const double deviation = surface_deviation(c, surfaces);
    c = screen_candidate(std::move(c), object, gripper, options, deviation);
  }
  return candidates;
}

std::vector<Candidate> plan_candidates(const ObjectModel& object,
                                       const std::vector<Surface>& surfaces, const Gripper& gripper,
                                       const CandidateOptions& candidate_options,
                                       const ScreeningOptions& screening_options) {
  return screen_candidates(generate_candidates(object.mesh(), surfaces, candidate_options),
                           object.collision, gripper, screening_options, surfaces);
}

std::vector<Candidate> plan_candidates(const TriangleMesh& mesh,
                                       const std::vector<Surface>& surfaces, const Gripper& gripper,
                                       const CandidateOptions& candidate_options,
                                       const ScreeningOptions& screening_options) {
  const CollisionModel object = build_collision_model(mesh);
  return screen_candidates(generate_candidates(mesh, surfaces, candidate_options), object, gripper,
                           screening_options, surfaces);
}

}  // namespace quadgrasp
