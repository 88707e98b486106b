#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/surface_sampling.hpp"

namespace vantage::eval {

struct AreaShare {
  double covered_m2 = 0.0;
  double total_m2 = 0.0;
  double share() const { return total_m2 > 0.0 ? covered_m2 / total_m2 : 0.0; }
};

struct CoverageResult {
  AreaShare overall;
  std::array<AreaShare, sim::kClassGroupCount> by_group;
  std::array<AreaShare, sim::kSurfaceClassCount> by_class;
};

// Per sample, 1 when a registered point (world frame) lies within `distance_m` of it.
std::vector<std::uint8_t> CoveredSamples(const std::vector<sim::SurfaceSample>& samples,
                                         const std::vector<Eigen::Vector3d>& points_world, double distance_m = 0.02);

// Covered and total area overall, per group and per class, of the samples `within` marks (all when it is empty), so
// the same covered flags give coverage against all surface and against the visible surface.
CoverageResult TallyCoverage(const std::vector<sim::SurfaceSample>& samples, const std::vector<std::uint8_t>& covered,
                             const std::vector<std::uint8_t>& within = {});

// Share of ground-truth surface area within `distance_m` of a registered point (points in the world frame).
CoverageResult Coverage(const std::vector<sim::SurfaceSample>& samples,
                        const std::vector<Eigen::Vector3d>& points_world, double distance_m = 0.02);

}  // namespace vantage::eval
