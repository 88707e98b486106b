#pragma once

#include <cmath>

namespace vantage {

// The directions of a terrestrial scanner's sweep, counted as the simulator sweeps them: round(360 / horizontal step)
// azimuths, and the elevations from fov_min_deg to fov_max_deg at the vertical step with both ends included. In
// double, so that a step of 1e-9 deg gives a huge count rather than an overflow; the checks of mission and agent
// settings compare it with the scan-size limit before anything is allocated.
inline double SweepAzimuthCount(double horizontal_step_deg) { return std::round(360.0 / horizontal_step_deg); }

inline double SweepElevationCount(double vertical_step_deg, double fov_min_deg, double fov_max_deg) {
  return std::floor((fov_max_deg - fov_min_deg) / vertical_step_deg + 1e-9) + 1.0;
}

inline double SweepDirectionCount(double horizontal_step_deg, double vertical_step_deg, double fov_min_deg,
                                  double fov_max_deg) {
  return SweepAzimuthCount(horizontal_step_deg) * SweepElevationCount(vertical_step_deg, fov_min_deg, fov_max_deg);
}

}  // namespace vantage
