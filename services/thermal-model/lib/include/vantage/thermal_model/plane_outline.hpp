#pragma once

#include <vector>

#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/plane_map_settings.hpp"
#include "vantage/thermal_model/plane_merging.hpp"
#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// The planes of one merge group (wall-climbing paper III.B's last steps): a least-squares plane on the union of the
// regions' inliers; their support centroids within ransac_distance_m of it projected onto it; the concave hull of the
// projection (openings wider than closing_gap_m become holes); Douglas–Peucker; then area, area centroid and
// triangles, lifted back to the mission frame. Each connected patch of at least min_plane_area_m2 is one plane
// (largest first); labels and ids are left to the caller.
std::vector<Plane> OutlinePlanes(const VoxelMap& map, const std::vector<const PlaneRegion*>& group,
                                 const PlaneMapSettings& settings);

}  // namespace vantage::thermal_model
