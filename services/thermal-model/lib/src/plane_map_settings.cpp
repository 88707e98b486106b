#include "vantage/thermal_model/plane_map_settings.hpp"

#include <algorithm>
#include <cstdint>

#include "vantage/geometry/settings_check.hpp"

namespace vantage::thermal_model {

std::optional<std::string> PlaneMapSettings::Validate() const {
  SettingsCheck check;
  // Below 1 cm a building's map does not fit in memory; above 50 cm a door's reveal is one voxel.
  check.Range("voxel_size_m", voxel_size_m, 0.01, 0.5, "m")
      .Count("outlier_neighbours", static_cast<std::uint64_t>(std::max(outlier_neighbours, 0)), 1, 64, "voxels")
      .Range("outlier_stddev", outlier_stddev, 0.1, 10.0, "(standard deviations)")
      .Range("normal_radius_m", normal_radius_m, 0.01, 2.0, "m")
      .Require(normal_radius_m >= voxel_size_m, "normal_radius_m must be at least voxel_size_m")
      // The incremental map re-derives normals within 8 voxels of a change (plane_map.cpp): a wider radius would
      // reach past it.
      .Require(normal_radius_m <= 3.0 * voxel_size_m, "normal_radius_m must be at most 3 voxel_size_m")
      .Above("smoothness_angle_deg", smoothness_angle_deg, 0.0, 45.0, "deg")
      .Above("max_curvature", max_curvature, 0.0, 1.0 / 3.0, "(λ₀ / Σλ)")
      .Count("min_region_voxels", static_cast<std::uint64_t>(std::max(min_region_voxels, 0)), 3, 1'000'000, "voxels")
      .Above("ransac_distance_m", ransac_distance_m, 0.0, 1.0, "m")
      .Count("ransac_iterations", static_cast<std::uint64_t>(std::max(ransac_iterations, 0)), 1, 100'000, "iterations")
      .Range("merge_angle_deg", merge_angle_deg, 0.0, 45.0, "deg")
      .Range("merge_offset_m", merge_offset_m, 0.0, 1.0, "m")
      .Above("hull_cell_m", hull_cell_m, 0.0, 1.0, "m")
      .Range("closing_gap_m", closing_gap_m, 0.0, 5.0, "m")
      .Range("simplify_tolerance_m", simplify_tolerance_m, 0.0, 1.0, "m")
      .Range("min_plane_area_m2", min_plane_area_m2, 0.0, 1000.0, "m²")
      .Range("pose_follow_m", pose_follow_m, 0.0, 10.0, "m")
      .Range("pose_follow_deg", pose_follow_deg, 0.0, 180.0, "deg");
  return check.error();
}

}  // namespace vantage::thermal_model
