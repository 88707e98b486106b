#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/voxel_map.hpp"
#include "vantage/thermal_model/voxel_neighbourhoods.hpp"

namespace vantage::thermal_model {

struct OutlierSettings {
  int neighbours = 8;   // k
  double stddev = 2.0;  // σ multiplier
  double search_rings = 2.0;
};

// Refreshes the centroid and mean viewing direction of the voxels `keys` (from their sums).
void RefreshCentroids(VoxelMap& map, const std::vector<std::uint64_t>& keys);

// Statistical outlier removal on the voxel centroids (wall-climbing paper III.B), found through the voxel hash: each
// voxel's mean distance to its k nearest neighbouring centroids within search_rings voxels (a missing neighbour counts
// as just beyond the search), and the voxel is dropped when that distance exceeds mean + σ·stddev of the distances
// around it (its neighbours', weighted by their point counts). The statistics are local, not the whole map's, so a
// new scan changes the verdict only near its voxels and the map stays incremental; a voxel with fewer than k/2
// neighbours is dropped outright. Two passes over the neighbourhoods' voxels (gathered with at least search_rings):
// the distances, then the verdicts; the centroids of their neighbours must be current.
void RemoveStatisticalOutliers(const VoxelNeighbourhoods& neighbourhoods, double voxel_m,
                               const OutlierSettings& settings);

}  // namespace vantage::thermal_model
