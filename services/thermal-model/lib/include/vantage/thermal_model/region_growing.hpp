#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

struct RegionGrowingSettings {
  double smoothness_angle_deg = 5.0;
  double max_curvature = 0.05;
  int min_region_voxels = 40;
};

// A voxel that can grow a region: kept, with a normal flatter than max_curvature.
bool IsSeedVoxel(const Voxel& voxel, double max_curvature);

// Normal-based region growing (wall-climbing paper III.B) on the voxel grid's 26-neighbourhood: from each seed voxel
// in order of curvature (ties by key), a region takes every seed voxel reachable through neighbours whose oriented
// normals differ by less than the smoothness angle and whose centroids lie within 0.4 voxel of each other's tangent
// plane (parallel surfaces a step apart are not one surface). A voxel flatter than max_curvature grows the region; one
// above it stops it (it is left to the plane's support, see plane_support.hpp). The regions are then the connected
// components of that relation, whatever the order, which is what lets the map re-grow only the regions near a new scan.
// `starts` are voxels to grow from (others are reached through them); a voxel whose `grown` equals `pass` is taken
// (a new pass number per call marks every voxel free again). Regions smaller than min_region_voxels are dropped; each
// region's keys ascending.
std::vector<std::vector<std::uint64_t>> GrowRegions(VoxelMap& map, const std::vector<std::uint64_t>& starts,
                                                    const RegionGrowingSettings& settings, std::uint32_t pass);

}  // namespace vantage::thermal_model
