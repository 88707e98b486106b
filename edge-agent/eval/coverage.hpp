#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "sim/surface_sampling.hpp"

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

// Share of ground-truth surface area within `distance_m` of a registered point (points in the world frame).
CoverageResult Coverage(const std::vector<sim::SurfaceSample>& samples,
                        const std::vector<Eigen::Vector3d>& points_world, double distance_m = 0.02);

}  // namespace vantage::eval
