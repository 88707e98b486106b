#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/ransac_plane.hpp"
#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// The voxels a fitted plane covers: its RANSAC inliers and, up to `rings` voxels beyond them, every kept voxel whose
// centroid lies within distance_m of the plane and that was seen from the plane's side. Region growing stops where
// the normals bend (the last normal radius before a corner, an edge or an opening's reveal); this gives the plane its
// full extent back, so polygons reach the corners. The inliers carry `inlier_tag` (unique to this region and update),
// so only the thin shell beyond them goes through a hash set. Keys ascending.
std::vector<std::uint64_t> PlaneSupport(VoxelMap& map, const std::vector<std::uint64_t>& inliers, const PlaneFit& fit,
                                        double distance_m, int rings, std::uint64_t inlier_tag);

}  // namespace vantage::thermal_model
