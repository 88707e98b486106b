#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "vantage/thermal_model/plane_map_settings.hpp"
#include "vantage/thermal_model/plane_merging.hpp"
#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// A grown region's plane: RANSAC, the least-squares refit, the support; nullopt when too little of it is planar.
// Its inliers are marked with `inlier_tag` (unique per region and update).
std::optional<PlaneRegion> FitRegion(VoxelMap& map, std::vector<std::uint64_t> voxels, const PlaneMapSettings& settings,
                                     int support_rings, std::uint64_t inlier_tag);

// The same for a region that holds old regions (`old`, fitted before) and what a change added to them, without
// RANSAC: the old region with most inliers gives the plane that picks the inliers, refitted by least squares on them
// twice, as RansacPlane does after its search; the old support stays where it is still on the plane, and the support
// is searched again only from inliers that are new or next to a change (`dirty == pass`). Far cheaper than FitRegion
// for a wall or floor that a scan grew by a few voxels.
std::optional<PlaneRegion> RefitRegion(VoxelMap& map, std::vector<std::uint64_t> voxels,
                                       const std::vector<const PlaneRegion*>& old, const PlaneMapSettings& settings,
                                       int support_rings, std::uint64_t inlier_tag, std::uint32_t pass);

}  // namespace vantage::thermal_model
