// Gravity directions and the multi-threaded test driver.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <thread>

#include "quadgrasp/core/error.hpp"
#include "scene_impl.hpp"

namespace quadgrasp {

std::string to_string(ValidationOutcome outcome) {
  switch (outcome) {
    case ValidationOutcome::kHeld:
      return "held";
    case ValidationOutcome::kDropped:
      return "dropped";
    case ValidationOutcome::kSlipped:
      return "slipped";
    case ValidationOutcome::kCollision:
      return "collision";
    case ValidationOutcome::kShapeMismatch:
      return "shape_mismatch";
    case ValidationOutcome::kNotValidated:
      return "not_validated";
    case ValidationOutcome::kOnPalm:
      return "on_palm";
  }
  return "not_validated";
}

std::string to_string(ValidationProtocol protocol) {
  switch (protocol) {
    case ValidationProtocol::kShake:
      return "shake";
    case ValidationProtocol::kTug:
      return "tug";
    case ValidationProtocol::kBoth:
      return "both";
  }
  return "shake";
}

ValidationProtocol parse_protocol(const std::string& name) {
  for (ValidationProtocol p :
       {ValidationProtocol::kShake, ValidationProtocol::kTug, ValidationProtocol::kBoth})
    if (to_string(p) == name) return p;
  throw ConfigError("unknown validation protocol \"" + name + "\" (shake, tug or both)");
}

int pad_side(const Eigen::Isometry3d& tcp, const Eigen::Vector3d& position) {
  return (tcp.inverse() * position).x() < 0.0 ? 0 : 1;
}

std::vector<Eigen::Vector3d> gravity_directions(const Eigen::Isometry3d& tcp, int count) {
  constexpr int kAxisDirections = 6;
  const Eigen::Matrix3d r = tcp.linear();
  std::vector<Eigen::Vector3d> local;
  if (count <= kAxisDirections) {
    // Approach down first, then shear along the pads, load across them, approach up.
    const std::vector<Eigen::Vector3d> axes = {
        Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),  -Eigen::Vector3d::UnitY(),
        Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ()};
    local.assign(axes.begin(), axes.begin() + std::max(0, count));
  } else {
    local.push_back(Eigen::Vector3d::UnitZ());
    // Fibonacci spiral (golden-angle) points, evenly spread over the sphere.
    const int n = count - 1;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / n;
      const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = golden * i;
      local.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
    }
  }
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3d& v : local) out.push_back((r * v).normalized());
  return out;
}

std::vector<GraspValidation> validate_grasps(const ValidationScene& scene,
                                             const std::vector<GraspPose>& grasps, int directions,
                                             int jobs) {
  struct Test {
    size_t grasp;
    Eigen::Vector3d gravity;
    ValidationProtocol protocol;
  };
  const ValidationProtocol chosen = scene.impl().settings.protocol;
  std::vector<ValidationProtocol> protocols;
  if (chosen != ValidationProtocol::kTug) protocols.push_back(ValidationProtocol::kShake);
  if (chosen != ValidationProtocol::kShake) protocols.push_back(ValidationProtocol::kTug);
  std::vector<GraspValidation> out(grasps.size());
  std::vector<Test> tests;
  for (size_t i = 0; i < grasps.size(); ++i) {
    out[i].rank = grasps[i].rank;
    for (size_t side = 0; side < 2; ++side)
      out[i].torsion_radius[side] = grasps[i].torsion_radius[side] > 0.0
                                        ? grasps[i].torsion_radius[side]
                                        : scene.impl().default_torsion_radius;
    for (const Eigen::Vector3d& g : gravity_directions(grasps[i].tcp, directions))
      for (ValidationProtocol p : protocols) tests.push_back({i, g, p});
  }
  std::vector<DirectionResult> results(tests.size());
  // Each worker owns one state and takes the next test; results land at the test's index,
  // and every test starts from a reset state, so the output does not depend on `jobs`.
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&]() {
    try {
      SimulationState state(scene);
      for (size_t k = next++; k < tests.size(); k = next++)
        results[k] = simulate_grasp(scene, state, grasps[tests[k].grasp], tests[k].gravity,
                                    tests[k].protocol);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = tests.size();
    }
  };
  const int threads = std::clamp(jobs, 1, std::max(1, static_cast<int>(tests.size())));
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  }
  if (failure) std::rethrow_exception(failure);
  for (size_t k = 0; k < tests.size(); ++k) out[tests[k].grasp].directions.push_back(results[k]);
  auto held_fraction = [](const std::vector<DirectionResult>& results, auto selected) {
    int held = 0, count = 0;
    for (const DirectionResult& r : results) {
      if (!selected(r)) continue;
      ++count;
      held += r.result == ValidationOutcome::kHeld;
    }
    return count > 0 ? static_cast<double>(held) / count : 0.0;
  };
  for (GraspValidation& v : out) {
    v.held_fraction = held_fraction(v.directions, [](const DirectionResult&) { return true; });
    v.shake_held_fraction = held_fraction(v.directions, [](const DirectionResult& r) {
      return r.protocol == ValidationProtocol::kShake;
    });
    v.tug_held_fraction = held_fraction(v.directions, [](const DirectionResult& r) {
      return r.protocol == ValidationProtocol::kTug;
    });
  }
  return out;
}

}  // namespace quadgrasp
