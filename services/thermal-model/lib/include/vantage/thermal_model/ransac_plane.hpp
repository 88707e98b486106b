#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// A plane normal · x = offset_m fitted to voxels' points; the normal towards the side they were seen from.
struct PlaneFit {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0.0;
  std::uint64_t points = 0;
  double rmse_m = 0.0;
};

// The least-squares plane of the voxels' points: the smallest eigenvector of their covariance (from the exact sums),
// turned to their mean viewing direction; rmse_m their RMS distance from it.
std::optional<PlaneFit> FitPlane(const VoxelMap& map, const std::vector<std::uint64_t>& keys);

// RANSAC on a region's voxel centroids (wall-climbing paper III.B): `iterations` planes through three centroids drawn
// by a generator seeded from the region's first key (so the same region always gives the same plane), the one with
// the most centroids within distance_m kept, then refitted by least squares on its inliers and the inliers taken
// again from the refit. Returns the fit and sets `inliers` (ascending); nullopt when fewer than three inliers remain.
std::optional<PlaneFit> RansacPlane(const VoxelMap& map, const std::vector<std::uint64_t>& region, double distance_m,
                                    int iterations, std::vector<std::uint64_t>& inliers);

}  // namespace vantage::thermal_model
