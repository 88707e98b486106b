#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "drivers/scanner.hpp"

namespace vantage::sim {

// The angular grid of a TLS sweep: azimuths 0, step, 2 step, … around the full circle, elevations from fov_min to
// fov_max. Kept as sine and cosine tables so a sweep of millions of rays never has to be stored as directions.
struct SweepGrid {
  std::vector<double> cos_azimuth, sin_azimuth;
  std::vector<double> cos_elevation, sin_elevation;

  std::size_t azimuths() const { return cos_azimuth.size(); }
  std::size_t elevations() const { return cos_elevation.size(); }
  std::size_t size() const { return azimuths() * elevations(); }
  // The unit direction of ray (azimuth a, elevation e) in the scanner frame (x forward, z up).
  Eigen::Vector3d Direction(std::size_t a, std::size_t e) const {
    return {cos_elevation[e] * cos_azimuth[a], cos_elevation[e] * sin_azimuth[a], sin_elevation[e]};
  }
};

// Throws std::invalid_argument for non-positive steps or fov_max_deg < fov_min_deg.
SweepGrid MakeSweepGrid(const drivers::ScanSettings& settings);

// The sweep's ray directions in the scanner frame: azimuth-major (one vertical profile after another), elevation
// from fov_min to fov_max within each profile.
std::vector<Eigen::Vector3f> SweepDirections(const drivers::ScanSettings& settings);

}  // namespace vantage::sim
