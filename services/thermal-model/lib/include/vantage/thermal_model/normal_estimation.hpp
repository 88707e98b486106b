#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// The normal and curvature of each voxel `keys` by PCA of the points of the kept voxels within radius_m (their summed
// moments, so a voxel of many points weighs more than a stray one), oriented towards the scanners that saw the voxel.
// Only voxels seen from the same side count (their viewing directions within 90°): the two faces of a partition wall
// a few voxels thick then get two clean normals instead of one mixed one. A voxel that is not kept, or has fewer than
// five such neighbours, gets no normal.
void EstimateNormals(VoxelMap& map, const std::vector<std::uint64_t>& keys, double radius_m);

}  // namespace vantage::thermal_model
