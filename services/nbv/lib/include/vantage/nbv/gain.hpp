#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

struct GainSettings {
  double fov_min_deg = -60.0;
  double fov_max_deg = 90.0;
  double min_range_m = 0.6;
  double max_range_m = 70.0;
  // Angular spacing of the rays. 0 picks resolution / ray_spacing_range_m (in radians): rays then lie about a voxel
  // apart at that range, enough to touch every voxel up to it (beyond it, gains weight the sparser hits up).
  double ray_step_deg = 0.0;
  double ray_spacing_range_m = 8.0;  // the 8 m a room's far wall typically is
};

// Unit ray directions covering 360 deg of azimuth and the vertical field of view, azimuth spacing widened by
// 1 / cos(elevation) so rays are evenly spread over the sphere.
std::vector<Eigen::Vector3f> RayDirections(const GainSettings& settings, double resolution_m);

// Per-thread scratch for counting distinct voxels: a stamp per voxel, so no set is cleared between candidates.
struct GainScratch {
  std::vector<std::uint32_t> stamps;
  std::uint32_t current = 0;
};
// A fresh stamp for one view (sizes the scratch to the grid on first use).
std::uint32_t NextStamp(const VoxelGrid& grid, GainScratch& scratch);

// What a scan from one origin would see.
struct ViewEstimate {
  std::uint32_t gain = 0;               // distinct unknown voxels resolved (BIMBot's unknown_estimator)
  std::uint32_t rays_on_map = 0;        // rays whose first non-free voxel is occupied: surface already in the map
  std::uint32_t rays_into_unknown = 0;  // rays whose first non-free voxel is unknown: surface new to the map

  // The share of the scan expected to overlap the map, which is what registration needs (its gate measures the
  // same share on the real scan). A view that sees mostly new space cannot be registered, however high its gain.
  double expected_overlap() const {
    const std::uint32_t ended = rays_on_map + rays_into_unknown;
    return ended == 0 ? 0.0 : static_cast<double>(rays_on_map) / ended;
  }
  bool operator==(const ViewEstimate&) const = default;
};

// The information gain of a scan from `origin`: the number of DISTINCT unknown voxels of the grid that the rays
// reach before an occupied voxel, between min and max range. Rays may pass unknown voxels (the scan may well see
// through them); counting per ray instead would count each voxel about ten times over. The grid is the region of
// interest, so unknown space outside the building never counts.
ViewEstimate EstimateView(const VoxelGrid& grid, const Eigen::Vector3d& origin,
                          const std::vector<Eigen::Vector3f>& directions, const GainSettings& settings,
                          GainScratch& scratch);

// The estimate for every origin: the serial loop, and the parallel one (TBB, one scratch per thread) beside it.
std::vector<ViewEstimate> EstimateViews(const VoxelGrid& grid, const std::vector<Eigen::Vector3d>& origins,
                                        const GainSettings& settings);
std::vector<ViewEstimate> EstimateViewsParallel(const VoxelGrid& grid, const std::vector<Eigen::Vector3d>& origins,
                                                const GainSettings& settings);

}  // namespace vantage::nbv
