#include "quadgrasp/plan/search.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace quadgrasp {
namespace {

// Footprint raster: cells per pad side (resolution), and at most this many cells per
// footprint side (a coarser raster for patches much larger than the pad).
constexpr int kCellsPerPadSide = 8;
constexpr int kMaxFootprintCells = 256;
// Grid points per search axis at most (the step grows for larger patches).
constexpr int kMaxGridPoints = 41;
// A plane whose normal is this close to perpendicular to the closing axis gives no contact.
constexpr double kMinNormalAlongClosing = 1e-3;
// Coverage samples across a plane patch narrower than the pad, per coverage_samples across
// its extent (search.hpp).
constexpr double kNarrowPatchSampling = 2.0;
// A plane patch filling less than this fraction of a pad side (a chamfer, a scan's sliver) is
// no contact of its own: it keeps the pad-area rule (and so gives no placement), which also
// bounds the samples and grid points across the narrow ones.
constexpr double kMinNarrowFill = 0.25;
// The grid step across a narrow patch, per its extent (the support's lift, below, finds the
// depth between grid points).
constexpr double kNarrowPatchStep = 0.5;
// m: a placement raised to the support's clearance is raised this much more, so that the
// screening's own test of the same clearance passes despite rounding.
constexpr double kLiftMargin = 1e-6;
// The support's normal must lie at least this far (a unit vector's component) in the pads'
// plane for a placement to be raised in it.
constexpr double kMinLiftAlongPlane = 1e-3;
// Quantum of the closing line's direction in the footprint cache key.
constexpr double kLineKeyQuantum = 1e-9;

// A unit vector as a line direction: the sign that makes its largest component positive.
Eigen::Vector3d line_direction(const Eigen::Vector3d& d) {
  Eigen::Index i = 0;
  d.cwiseAbs().maxCoeff(&i);
  return d(i) < 0.0 ? Eigen::Vector3d(-d) : d;
}

// The class the rating's bounds allow (exact for exact ratings; rating.hpp).
int hold_rank(const GraspRating& r) { return static_cast<int>(r.hold_class_bound); }

// a is better than b: hold class first, then the score.
bool better(const GraspRating& a, const GraspRating& b) {
  if (hold_rank(a) != hold_rank(b)) return hold_rank(a) < hold_rank(b);
  return a.score > b.score;
}

// rad: a plane patch's faces within this angle of its fitted normal are the ones a flat pad
// lies on (facing_normal); those further off are edges and rims the patch took in (a rim's top
// is at 90 degrees, a chamfer at 45; a scan's noise tilts its faces by a few degrees).
constexpr double kFacingAngle = 10.0 * std::numbers::pi / 180.0;
// rad: a closing axis this close to the planes' common normal is already aligned with it.
constexpr double kAlignedAxis = 1e-9;

// A plane-plane posture with its closing axis turned onto the planes' common normal (the
// bisector of the two outward normals), the TCP kept, the contacts where the new closing line
// through the TCP meets the planes. The paper closes along the line between the patches'
// boundary centroids; on two faces whose centroids are not opposite (a scanned box face seen
// in part) that line is tilted against the faces, and two parallel flat pads then touch them
// along one edge each: a pad of side a tilted by theta leaves a gap a sin(theta) across it
// (2.4 mm for 20 mm at 7 degrees, ten times the 0.2 mm the rubber compresses under the grip
// force). Along the normal both pads lie flat on their faces. None when the seed is aligned.
// The normals are the planes' facing normals about the contacts (facing_normal, mesh.hpp,
// over a pad's half-diagonal): a wall's plane that took in its rim's top leans by a degree or
// so (a 3 mm rim on a 30 mm wall: 1.2 degrees), and across a thin wall two pads turned so touch
// on opposite edges, their centres of pressure millimetres apart along the wall.
std::optional<Candidate> aligned_to_normals(const Candidate& seed, const TriangleMesh& mesh,
                                            const std::vector<Surface>& surfaces, double radius) {
  if (seed.kind != CandidateKind::kPlanePlane || seed.contacts.size() != 2) return std::nullopt;
  const Eigen::Vector3d x = seed.tcp.linear().col(0);
  const Contact& c0 = seed.contacts[0];  // the left (-x) pad's
  const Contact& c1 = seed.contacts[1];
  auto facing_of = [&](const Contact& c) {
    if (c.surface < 0 || static_cast<size_t>(c.surface) >= surfaces.size()) return c.normal;
    const Surface& s = surfaces[static_cast<size_t>(c.surface)];
    return s.type == SurfaceType::kPlane
               ? facing_normal(mesh, s.faces, c.normal, kFacingAngle, c.position, radius)
               : c.normal;
  };
  const Eigen::Vector3d bisector = facing_of(c1) - facing_of(c0);
  if (!(bisector.norm() > 0.0)) return std::nullopt;
  const Eigen::Vector3d x_new = bisector.normalized();
  if (!(x_new.dot(x) > 0.0) || (x_new - x).norm() < kAlignedAxis) return std::nullopt;
  const Eigen::Vector3d t = seed.tcp.translation();
  std::array<double, 2> along{};
  for (size_t i = 0; i < 2; ++i) {
    const Contact& c = seed.contacts[i];
    const double denom = c.normal.dot(x_new);
    if (std::abs(denom) < kMinNormalAlongClosing) return std::nullopt;
    along[i] = c.normal.dot(c.position - t) / denom;
  }
  if (!(along[1] > along[0])) return std::nullopt;
  Candidate c = seed;
  const Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(x, x_new).toRotationMatrix();
  Eigen::Matrix3d frame = turn * seed.tcp.linear();
  frame.col(0) = x_new;
  frame.col(2) = (frame.col(2) - frame.col(2).dot(x_new) * x_new).normalized();
  frame.col(1) = frame.col(2).cross(x_new);
  c.tcp.linear() = frame;
  for (size_t i = 0; i < 2; ++i) c.contacts[i].position = t + along[i] * x_new;
  c.width = along[1] - along[0];
  c.tcp.translation() = t + 0.5 * (along[0] + along[1]) * x_new;
  c.placement = Placement::kSearched;
  return c;
}

struct PlacementKey {
  double com_distance = 0.0;  // m, from the centre of mass to the pads' centre line
  int abs_roll = 0;
  int order = 0;  // enumeration order; the paper's placement is 0
  int ka = 0, kb = 0, roll = 0;
};

}  // namespace

// A patch's faces projected along a closing line onto the plane orthogonal to it, rastered:
// which points of that plane lie over the patch.
struct PostureSearch::Footprint {
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY();
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // lower corner, (e1, e2) coordinates
  double cell = 1.0;
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> covered;

  bool over(const Eigen::Vector3d& p) const {
    const double u = (p.dot(e1) - origin.x()) / cell, v = (p.dot(e2) - origin.y()) / cell;
    if (!(u >= 0.0) || !(v >= 0.0) || u >= nx || v >= ny) return false;
    return covered[static_cast<size_t>(static_cast<int>(v) * nx + static_cast<int>(u))] != 0;
  }
  // The footprint's extent along a unit direction d orthogonal to the line, relative to p.
  std::pair<double, double> extent(const Eigen::Vector3d& d, const Eigen::Vector3d& p) const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i <= 1; ++i)
      for (int j = 0; j <= 1; ++j) {
        const Eigen::Vector3d corner =
            (origin.x() + i * nx * cell) * e1 + (origin.y() + j * ny * cell) * e2;
        const double t = d.dot(corner - p);  // d has no component along the line
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
    return {lo, hi};
  }
};

namespace {

std::unique_ptr<PostureSearch::Footprint> build_footprint(const TriangleMesh& mesh,
                                                          const Surface& s,
                                                          const Eigen::Vector3d& line,
                                                          double pad_side) {
  auto f = std::make_unique<PostureSearch::Footprint>();
  f->e1 = line.unitOrthogonal();
  f->e2 = line.cross(f->e1);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  auto project = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(p.dot(f->e1), p.dot(f->e2));
  };
  for (int face : s.faces)
    for (const Eigen::Vector3d& p : mesh.corners(face)) {
      lo = lo.cwiseMin(project(p));
      hi = hi.cwiseMax(project(p));
    }
  if (s.faces.empty()) return f;
  const double span = (hi - lo).maxCoeff();
  f->cell = std::max(pad_side / kCellsPerPadSide, span / kMaxFootprintCells);
  if (!(f->cell > 0.0)) f->cell = pad_side / kCellsPerPadSide;
  f->origin = lo;
  f->nx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / f->cell)));
  f->ny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / f->cell)));
  f->covered.assign(static_cast<size_t>(f->nx) * static_cast<size_t>(f->ny), 0);
  for (int face : s.faces) {
    const auto corners = mesh.corners(face);
    const Eigen::Vector2d a = project(corners[0]) - lo, b = project(corners[1]) - lo,
                          c = project(corners[2]) - lo;
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0.0) continue;
    const Eigen::Vector2d mn = a.cwiseMin(b).cwiseMin(c) / f->cell;
    const Eigen::Vector2d mx = a.cwiseMax(b).cwiseMax(c) / f->cell;
    for (int j = std::max(0, static_cast<int>(mn.y()));
         j <= std::min(f->ny - 1, static_cast<int>(mx.y())); ++j)
      for (int i = std::max(0, static_cast<int>(mn.x()));
           i <= std::min(f->nx - 1, static_cast<int>(mx.x())); ++i) {
        const Eigen::Vector2d q((i + 0.5) * f->cell, (j + 0.5) * f->cell);
        // Barycentric signs (either orientation of the projected triangle).
        const double w0 = (b - q).x() * (c - q).y() - (b - q).y() * (c - q).x();
        const double w1 = (c - q).x() * (a - q).y() - (c - q).y() * (a - q).x();
        const double w2 = (a - q).x() * (b - q).y() - (a - q).y() * (b - q).x();
        if ((w0 >= 0 && w1 >= 0 && w2 >= 0) || (w0 <= 0 && w1 <= 0 && w2 <= 0))
          f->covered[static_cast<size_t>(j * f->nx + i)] = 1;
      }
  }
  return f;
}

}  // namespace

PostureSearch::PostureSearch(const TriangleMesh& mesh, const std::vector<Surface>& surfaces,
                             const CollisionModel& object, const Gripper& gripper,
                             const ScreeningOptions& screening, const PostureSearchOptions& options,
                             const Eigen::Vector3d& center_of_mass, const MeshUnderPads* under)
    : mesh_(mesh),
      surfaces_(surfaces),
      object_(object),
      gripper_(gripper),
      screening_(screening),
      options_(options),
      center_of_mass_(center_of_mass),
      under_(under) {}

PostureSearch::~PostureSearch() = default;

PostureSearch::FootprintKey PostureSearch::footprint_key(int surface,
                                                         const Eigen::Vector3d& closing) {
  const Eigen::Vector3d line = line_direction(closing);
  std::array<long long, 3> q{};
  for (int i = 0; i < 3; ++i) q[static_cast<size_t>(i)] = std::llround(line(i) / kLineKeyQuantum);
  return {surface, q};
}

const PostureSearch::Footprint& PostureSearch::footprint(int surface,
                                                         const Eigen::Vector3d& closing) {
  auto& slot = footprints_[footprint_key(surface, closing)];
  if (!slot)
    slot = build_footprint(mesh_, surfaces_[static_cast<size_t>(surface)], line_direction(closing),
                           std::min(gripper_.pad_width, gripper_.pad_height));
  return *slot;
}

const PostureSearch::Footprint& PostureSearch::prepared_footprint(
    int surface, const Eigen::Vector3d& closing) const {
  const auto it = footprints_.find(footprint_key(surface, closing));
  if (it == footprints_.end() || !it->second)
    throw std::logic_error("posture search: a footprint was not prepared");
  return *it->second;
}

Candidate PostureSearch::screened(Candidate c, const ScreeningOptions& options) const {
  double deviation = 0.0;
  for (int id : c.surfaces)
    if (id >= 0 && static_cast<size_t>(id) < surfaces_.size())
      deviation = std::max(deviation, surfaces_[static_cast<size_t>(id)].max_error);
  return screen_candidate(std::move(c), object_, gripper_, options, deviation, under_);
}

SearchResult PostureSearch::search(const Candidate& paper_seed, const PostureRating& rate) {
  SearchTrial trial = screen_seed(paper_seed);
  prepare(trial);
  screen_placements(trial);
  return choose(trial, rate);
}

SearchTrial PostureSearch::screen_seed(const Candidate& paper_seed) const {
  // Two planes are taken along their common normal (aligned_to_normals), the paper's closing
  // line being tilted against them where their centroids are not opposite.
  std::optional<Candidate> aligned;
  if (options_.enabled && paper_seed.rejection == Rejection::kNone)
    aligned = aligned_to_normals(paper_seed, mesh_, surfaces_,
                                 0.5 * std::hypot(gripper_.pad_width, gripper_.pad_height));
  SearchTrial trial;
  trial.seed = aligned ? std::move(*aligned) : paper_seed;
  const Candidate& seed = trial.seed;
  trial.screened_seed = screened(seed, screening_);
  trial.screened = 1;
  const Rejection r = trial.screened_seed.rejection;
  // Only a posture the gripper cannot take at the paper's placement is searched (the cost:
  // every searched placement has contacts of its own to rate; search.hpp).
  // too_wide too: on two planes that are not parallel the width changes along the faces.
  // Rim (wall) postures are placed across the wall by their generator; the search moves only
  // the paper's postures.
  const bool paper_kind =
      seed.kind != CandidateKind::kWall && seed.kind != CandidateKind::kAntipodal;
  trial.searchable =
      options_.enabled && paper_kind && seed.contacts.size() == 2 &&
      seed.rejection == Rejection::kNone &&
      (r == Rejection::kCollision || r == Rejection::kBelowSupport || r == Rejection::kTooWide);
  if (!trial.searchable && trial.screened_seed.feasible() &&
      trial.screened_seed.contacts.size() == 2)
    trial.to_rate.push_back(trial.screened_seed);
  return trial;
}

void PostureSearch::prepare(const SearchTrial& trial) {
  if (!trial.searchable) return;
  // The footprints screen_placements reads, in its order (a contact on an unknown surface
  // ends the search there).
  for (const Contact& contact : trial.seed.contacts) {
    if (contact.surface < 0 || static_cast<size_t>(contact.surface) >= surfaces_.size()) return;
    if (surfaces_[static_cast<size_t>(contact.surface)].type == SurfaceType::kPlane)
      footprint(contact.surface, trial.seed.tcp.linear().col(0));
  }
}

SearchResult PostureSearch::choose(const SearchTrial& trial, const PostureRating& rate) const {
  SearchResult result;
  result.candidate = trial.screened_seed;
  result.screened = trial.screened;
  std::optional<SearchResult> best;
  for (const Candidate& c : trial.to_rate) {
    std::optional<GraspRating> rating = rate(c);
    ++result.rated;
    if (!rating) continue;
    if (!best || better(*rating, *best->rating)) best = SearchResult{c, rating, 0, 0};
  }
  if (best) {
    result.candidate = std::move(best->candidate);
    result.rating = std::move(best->rating);
  }
  return result;
}

void PostureSearch::screen_placements(SearchTrial& trial) const {
  if (!trial.searchable) return;
  const Candidate& seed = trial.seed;
  const Rejection r = trial.screened_seed.rejection;
  const Eigen::Matrix3d frame = seed.tcp.linear();
  const Eigen::Vector3d x = frame.col(0), y0 = frame.col(1), z0 = frame.col(2);
  const Eigen::Vector3d t0 = seed.tcp.translation();
  const double hu = 0.5 * gripper_.pad_width, hv = 0.5 * gripper_.pad_height;
  double step = options_.position_step > 0.0 ? options_.position_step : std::min(hu, hv);

  // Per contact: a plane slides under its pad (footprint), a quadric's tangent point is fixed.
  // A plane patch narrower than the pad along a pad side (a small part's face) can never lie
  // under half the pad: there the coverage asked for is that fraction of what the patch can
  // fill (the patch's extent over the pad's side), the pad's centre ranges as far as that
  // allows, and the samples across the patch are twice as many per length as on a pad-sized
  // one (search.hpp).
  struct Side {
    const Surface* surface = nullptr;
    const Footprint* print = nullptr;
    Contact contact;
    double fill_u = 1.0, fill_v = 1.0;  // the patch's extent over the pad's side, at most 1
  };
  std::array<Side, 2> sides;
  const int coverage_samples = std::max(1, options_.coverage_samples);
  auto narrow = [](double fill) { return fill < 1.0 && fill >= kMinNarrowFill; };
  double fine_a = std::numeric_limits<double>::infinity(),
         fine_b = fine_a;  // narrow patches' steps
  double a_lo = -std::numeric_limits<double>::infinity(), a_hi = -a_lo;
  double b_lo = a_lo, b_hi = a_hi;
  for (size_t i = 0; i < 2; ++i) {
    Side& s = sides[i];
    s.contact = seed.contacts[i];
    if (s.contact.surface < 0 || static_cast<size_t>(s.contact.surface) >= surfaces_.size()) return;
    s.surface = &surfaces_[static_cast<size_t>(s.contact.surface)];
    if (s.surface->type == SurfaceType::kPlane) {
      s.print = &prepared_footprint(s.contact.surface, x);
      auto [al, ah] = s.print->extent(y0, t0);
      auto [bl, bh] = s.print->extent(z0, t0);
      // Across a narrow patch [lo, hi] the pad [c - h, c + h] overlaps f of it only for c in
      // [lo + f e - h, hi - f e + h].
      const double f = options_.min_pad_coverage;
      if (narrow((ah - al) / (2.0 * hu))) {
        s.fill_u = (ah - al) / (2.0 * hu);
        fine_a = std::min(fine_a, kNarrowPatchStep * (ah - al));
        std::tie(al, ah) = std::pair{al + f * (ah - al) - hu, ah - f * (ah - al) + hu};
      }
      if (narrow((bh - bl) / (2.0 * hv))) {
        s.fill_v = (bh - bl) / (2.0 * hv);
        fine_b = std::min(fine_b, kNarrowPatchStep * (bh - bl));
        std::tie(bl, bh) = std::pair{bl + f * (bh - bl) - hv, bh - f * (bh - bl) + hv};
      }
      a_lo = std::max(a_lo, al), a_hi = std::min(a_hi, ah);
      b_lo = std::max(b_lo, bl), b_hi = std::min(b_hi, bh);
    } else {
      const double reach = std::hypot(hu, hv);
      const Eigen::Vector3d d = s.contact.position - t0;
      a_lo = std::max(a_lo, d.dot(y0) - reach), a_hi = std::min(a_hi, d.dot(y0) + reach);
      b_lo = std::max(b_lo, d.dot(z0) - reach), b_hi = std::min(b_hi, d.dot(z0) + reach);
    }
  }
  step =
      std::max({step, (a_hi - a_lo) / (kMaxGridPoints - 1), (b_hi - b_lo) / (kMaxGridPoints - 1)});
  // Across a narrow patch the grid step is kNarrowPatchStep of its extent.
  const double step_a = std::isfinite(fine_a)
                            ? std::max(std::min(step, fine_a), (a_hi - a_lo) / (kMaxGridPoints - 1))
                            : step;
  const double step_b = std::isfinite(fine_b)
                            ? std::max(std::min(step, fine_b), (b_hi - b_lo) / (kMaxGridPoints - 1))
                            : step;
  // The width along the pads' centre line through t0 + a y0 + b z0 (plane: where the line
  // meets it; quadric: the fixed tangent point's coordinate along x).
  auto line_along = [&](const Side& s, const Eigen::Vector3d& p) {
    if (!s.print) return (s.contact.position - p).dot(x);
    const double denom = s.contact.normal.dot(x);
    return std::abs(denom) < kMinNormalAlongClosing
               ? std::numeric_limits<double>::quiet_NaN()
               : s.contact.normal.dot(s.contact.position - p) / denom;
  };
  auto fits = [&](double width) {
    return width >= gripper_.min_width && width + screening_.width_margin <= gripper_.max_width;
  };
  if (r == Rejection::kTooWide) {
    // The width is affine in (a, b): its least value over the region is at a corner.
    bool any = false;
    for (double a : {a_lo, a_hi})
      for (double b : {b_lo, b_hi}) {
        const Eigen::Vector3d p = t0 + a * y0 + b * z0;
        any = any || fits(line_along(sides[1], p) - line_along(sides[0], p));
      }
    if (!any || !(a_hi >= a_lo) || !(b_hi >= b_lo)) return;
  }

  // The placements, nearest the centre of mass first.
  std::vector<PlacementKey> keys;
  const int ka_lo = static_cast<int>(std::ceil(a_lo / step_a)),
            ka_hi = static_cast<int>(std::floor(a_hi / step_a));
  const int kb_lo = static_cast<int>(std::ceil(b_lo / step_b)),
            kb_hi = static_cast<int>(std::floor(b_hi / step_b));
  keys.push_back({0.0, 0, 0, 0, 0, 0});  // the paper's placement
  int order = 1;
  for (int ka = ka_lo; ka <= ka_hi; ++ka)
    for (int kb = kb_lo; kb <= kb_hi; ++kb)
      for (int roll = -options_.roll_steps; roll <= options_.roll_steps; ++roll) {
        if (ka == 0 && kb == 0 && roll == 0) continue;
        keys.push_back({0.0, std::abs(roll), order++, ka, kb, roll});
      }
  for (PlacementKey& k : keys) {
    const Eigen::Vector3d p = t0 + k.ka * step_a * y0 + k.kb * step_b * z0 - center_of_mass_;
    k.com_distance = (p - p.dot(x) * x).norm();
  }
  std::sort(keys.begin(), keys.end(), [](const PlacementKey& a, const PlacementKey& b) {
    return std::tie(a.com_distance, a.abs_roll, a.order) <
           std::tie(b.com_distance, b.abs_roll, b.order);
  });

  // One placement: the rolled frame, the contacts (plane: the centre line's foot; quadric:
  // the tangent point, which must lie on the pad), the pads' coverage of their planes.
  // Samples along a pad side: coverage_samples over a patch at least the pad's size; across a
  // narrower one (fill < 1) twice that many, so that one row more or less over its edge (the
  // grid need not line up with it) moves the count by at most about a tenth.
  auto samples_across = [&](double fill) {
    return fill < 1.0 ? static_cast<int>(std::ceil(kNarrowPatchSampling * coverage_samples / fill))
                      : coverage_samples;
  };
  auto place = [&](const PlacementKey& k,
                   const Eigen::Vector3d& shift) -> std::optional<Candidate> {
    const double theta = k.roll * options_.roll_step;
    const Eigen::Vector3d z = std::cos(theta) * z0 + std::sin(theta) * y0;
    const Eigen::Vector3d y = z.cross(x);
    const Eigen::Vector3d p = t0 + k.ka * step_a * y0 + k.kb * step_b * z0 + shift;
    std::array<double, 2> along{};
    Candidate c = seed;
    for (size_t i = 0; i < 2; ++i) {
      const Side& s = sides[i];
      Contact& contact = c.contacts[i];
      if (s.print) {
        const double denom = s.contact.normal.dot(x);
        if (std::abs(denom) < kMinNormalAlongClosing) return std::nullopt;
        along[i] = s.contact.normal.dot(s.contact.position - p) / denom;
        contact.position = p + along[i] * x;
        const int nu = samples_across(s.fill_u), nv = samples_across(s.fill_v);
        const double needed = options_.min_pad_coverage * nu * nv * s.fill_u * s.fill_v;
        // At most the samples inside the footprint's box can lie over it: a bound from the
        // box's overlap with the pad, which rejects most of a small patch's grid unsampled.
        auto inside = [](std::pair<double, double> box, double half, int samples) {
          const double overlap = std::min(half, box.second) - std::max(-half, box.first);
          return overlap < 0.0 ? 0.0 : std::floor(overlap / (2.0 * half / samples)) + 1.0;
        };
        if (inside(s.print->extent(y, p), hu, nu) * inside(s.print->extent(z, p), hv, nv) < needed)
          return std::nullopt;
        // Counted until the outcome is known: enough over the patch, or too few left to be.
        int over = 0, left = nu * nv;
        for (int iu = 0; iu < nu && over < needed; ++iu)
          for (int iv = 0; iv < nv && over < needed; ++iv, --left) {
            if (over + left < needed) return std::nullopt;
            const double su = ((iu + 0.5) / nu - 0.5) * 2.0 * hu;
            const double sv = ((iv + 0.5) / nv - 0.5) * 2.0 * hv;
            over += s.print->over(p + su * y + sv * z) ? 1 : 0;
          }
        if (over < needed) return std::nullopt;
      } else {
        const Eigen::Vector3d d = s.contact.position - p;
        if (std::abs(d.dot(y)) > hu || std::abs(d.dot(z)) > hv) return std::nullopt;
        along[i] = d.dot(x);
      }
    }
    if (!(along[1] > along[0]) || !fits(along[1] - along[0])) return std::nullopt;
    c.width = along[1] - along[0];
    c.tcp.linear().col(1) = y;
    c.tcp.linear().col(2) = z;
    c.tcp.translation() = p + 0.5 * (along[0] + along[1]) * x;
    c.placement = Placement::kSearched;
    return c;
  };

  // A grid point whose gripper would pass below the support by at most a grid step is raised
  // to the clearance, in the pads' plane: between grid points lies the narrow band of depths
  // where a pad still touches a low part (a pencil lying on the table) and the fingertips clear
  // the table, which the grid alone can step over.
  const double lift_limit = std::max(step_a, step_b);
  auto placed_above_support = [&](const PlacementKey& k) -> std::optional<Candidate> {
    std::optional<Candidate> c = place(k, Eigen::Vector3d::Zero());
    if (!c || !screening_.support) return c;
    const SupportPlane& table = *screening_.support;
    const double deficit = screening_.support_clearance + kLiftMargin -
                           support_clearance(gripper_, c->tcp, c->width, table);
    const Eigen::Vector3d up = table.normal - table.normal.dot(x) * x;  // in the pads' plane
    if (!(deficit > 0.0)) return c;
    if (up.norm() >= kMinLiftAlongPlane) {
      const double distance = deficit / up.norm();  // raises every gripper point by the deficit
      if (distance <= lift_limit) return place(k, distance * up.normalized());
    }
    // Too low to raise: screening would reject it below the support after closing the pads,
    // whose opening (at most the stroke) moves the fingers by at most this along the normal.
    const double opening_slack =
        0.5 * (gripper_.max_width - c->width) * std::abs(table.normal.dot(x));
    if (deficit > opening_slack + kLiftMargin) return std::nullopt;
    return c;
  };

  // A placement that does not pass is dropped: which parts collide is not kept.
  ScreeningOptions placement_screening = screening_;
  placement_screening.all_colliding_parts = false;
  // The budget bounds the collision tests: a placement below the support (a cheap test, made
  // before them) does not count, or on a small part on the table the placements nearest its
  // centre of mass, every one too low, would use it up before any high enough is reached.
  int to_rate = 0;
  int budget_used = trial.screened;
  for (const PlacementKey& k : keys) {
    if (budget_used >= options_.max_screened || to_rate >= options_.max_rated) break;
    Candidate c;
    if (k.order == 0) {
      c = trial.screened_seed;  // the paper's placement, screened above
    } else {
      std::optional<Candidate> placed = placed_above_support(k);
      if (!placed) continue;
      c = screened(std::move(*placed), placement_screening);
      ++trial.screened;
      if (c.rejection != Rejection::kBelowSupport) ++budget_used;
    }
    if (!c.feasible()) continue;
    trial.to_rate.push_back(std::move(c));
    ++to_rate;
  }
}

}  // namespace quadgrasp
