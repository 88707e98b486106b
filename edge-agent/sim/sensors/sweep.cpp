#include "sim/sensors/sweep.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "vantage/geometry/sweep_size.hpp"
#include "vantage/wire/codec.hpp"

namespace vantage::sim {

SweepGrid MakeSweepGrid(const drivers::ScanSettings& settings) {
  // Written so that NaN fails: the counts below are cast to integers.
  if (!(settings.horizontal_step_deg > 0 && settings.vertical_step_deg > 0 &&
        settings.fov_max_deg >= settings.fov_min_deg && std::isfinite(settings.fov_max_deg - settings.fov_min_deg))) {
    throw std::invalid_argument("scan settings need positive steps and fov_min_deg <= fov_max_deg");
  }
  const double directions = SweepDirectionCount(settings.horizontal_step_deg, settings.vertical_step_deg,
                                                settings.fov_min_deg, settings.fov_max_deg);
  if (!(directions <= static_cast<double>(kMaxScanPoints))) {
    throw std::invalid_argument("scan settings sweep " + std::to_string(directions) + " directions, more than the " +
                                std::to_string(kMaxScanPoints) + " points a scan may have");
  }
  const auto azimuths = static_cast<std::size_t>(SweepAzimuthCount(settings.horizontal_step_deg));
  const auto elevations = static_cast<std::size_t>(
      SweepElevationCount(settings.vertical_step_deg, settings.fov_min_deg, settings.fov_max_deg));
  constexpr double kRad = std::numbers::pi / 180.0;
  SweepGrid grid;
  grid.cos_azimuth.resize(azimuths);
  grid.sin_azimuth.resize(azimuths);
  for (std::size_t a = 0; a < azimuths; ++a) {
    const double azimuth = static_cast<double>(a) * settings.horizontal_step_deg * kRad;
    grid.cos_azimuth[a] = std::cos(azimuth);
    grid.sin_azimuth[a] = std::sin(azimuth);
  }
  grid.cos_elevation.resize(elevations);
  grid.sin_elevation.resize(elevations);
  for (std::size_t e = 0; e < elevations; ++e) {
    const double elevation = (settings.fov_min_deg + static_cast<double>(e) * settings.vertical_step_deg) * kRad;
    grid.cos_elevation[e] = std::cos(elevation);
    grid.sin_elevation[e] = std::sin(elevation);
  }
  return grid;
}

std::vector<Eigen::Vector3f> SweepDirections(const drivers::ScanSettings& settings) {
  const SweepGrid grid = MakeSweepGrid(settings);
  std::vector<Eigen::Vector3f> directions;
  directions.reserve(grid.size());
  for (std::size_t a = 0; a < grid.azimuths(); ++a) {
    for (std::size_t e = 0; e < grid.elevations(); ++e) directions.push_back(grid.Direction(a, e).cast<float>());
  }
  return directions;
}

}  // namespace vantage::sim
