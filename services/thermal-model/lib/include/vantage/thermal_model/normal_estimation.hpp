#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/voxel_map.hpp"
#include "vantage/thermal_model/voxel_neighbourhoods.hpp"

namespace vantage::thermal_model {

// The normal and curvature of each of the neighbourhoods' voxels by PCA of the centroids of the kept voxels within
// radius_m, each weighted by its point count (a stray point's voxel weighs little), oriented towards the scanners that
// saw the voxel.
// Only voxels seen from the same side count: a first PCA on the neighbours seen from within 60° of the voxel's own
// viewing direction gives the curvature and a first plane; the normal is the PCA of the neighbours on that plane's
// seen side and within 0.4 voxel of it through the voxel. The two faces of a 10 cm partition wall thus get two clean
// normals instead of one mixed one, and a voxel near an edge gets its own surface's normal. A voxel that is not kept,
// or has fewer than five such neighbours, gets no normal.
void EstimateNormals(const VoxelNeighbourhoods& neighbourhoods, double voxel_m, double radius_m);

}  // namespace vantage::thermal_model
