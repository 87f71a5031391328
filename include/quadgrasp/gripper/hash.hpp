// A hash of a gripper's parameters: what binds a plan to the gripper it was made for.
//
// Input: a Gripper. Output: FNV-1a 64 (core/hash.hpp) over its name and every numeric
// parameter (IEEE doubles, gripper.hpp's field order), as simulated and planned.
#pragma once

#include <cstdint>

#include "quadgrasp/core/hash.hpp"
#include "quadgrasp/gripper/gripper.hpp"

namespace quadgrasp {

std::uint64_t gripper_hash(const Gripper& gripper);

}  // namespace quadgrasp
