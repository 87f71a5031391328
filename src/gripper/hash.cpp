#include "quadgrasp/gripper/hash.hpp"

#include <array>

namespace quadgrasp {

std::uint64_t gripper_hash(const Gripper& g) {
  const std::array<double, 14> values = {
      g.min_width,        g.max_width,     g.pad_width,     g.pad_height,    g.finger_length,
      g.finger_thickness, g.palm_size.x(), g.palm_size.y(), g.palm_size.z(), g.tcp_offset,
      g.friction,         g.pad_thickness, g.pad_modulus,   g.grip_force};
  const std::uint64_t h = fnv1a(g.name.data(), g.name.size());
  return fnv1a(values.data(), sizeof(values), h);
}

}  // namespace quadgrasp
