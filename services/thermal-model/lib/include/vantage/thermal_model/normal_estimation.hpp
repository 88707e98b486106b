#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// The normal and curvature of each voxel `keys` by PCA of the points of the kept voxels within radius_m (their summed
// moments, so a voxel of many points weighs more than a stray one), oriented towards the scanners that saw the voxel.
// Only voxels seen from the same side count: a first PCA on the neighbours seen from within 60° of the voxel's own
// viewing direction gives the curvature and a first plane; the normal is the PCA of the neighbours on that plane's
// seen side and within 0.4 voxel of it through the voxel. The two faces of a 10 cm partition wall thus get two clean
// normals instead of one mixed one, and a voxel near an edge gets its own surface's normal. A voxel that is not kept,
// or has fewer than five such neighbours, gets no normal.
void EstimateNormals(VoxelMap& map, const std::vector<std::uint64_t>& keys, double radius_m);

}  // namespace vantage::thermal_model
