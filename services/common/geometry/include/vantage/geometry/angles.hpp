#pragma once

#include <numbers>

namespace vantage {

// Settings and reports speak degrees, the maths radians: the conversion is written once, here.
constexpr double Radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }
constexpr double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace vantage
