// Length units of input files. Everything inside quadgrasp is SI (metres, newtons, kilograms).
#pragma once

#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace quadgrasp {

enum class LengthUnit { kMetre, kCentimetre, kMillimetre, kInch };

/// Degrees per radian: angles are radians inside; options and outputs in degrees say so in
/// their names (`_deg`).
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

/// Metres per unit.
double metres_per(LengthUnit unit);

/// Parses "m", "cm", "mm", "in" (also "meter(s)", "metre(s)", ...); nullopt if unknown.
std::optional<LengthUnit> parse_length_unit(std::string_view text);

std::string to_string(LengthUnit unit);

/// Sizes (bounding-box diagonal, metres) outside which an object is implausible for a
/// hand-held grasp, and the input's unit was probably misstated.
inline constexpr double kPlausibleObjectDiagonalMin = 0.005;  // 5 mm
inline constexpr double kPlausibleObjectDiagonalMax = 3.0;    // 3 m
/// A typical hand-held object's diagonal (a YCB can: 0.13 m; a drill: 0.25 m), m: the
/// likely unit of a mesh too large for metres is the one that brings it nearest.
inline constexpr double kTypicalObjectDiagonal = 0.2;

}  // namespace quadgrasp
