#include "vantage/nbv/nbv_settings.hpp"

#include <string>

#include <fmt/format.h>

#include "vantage/geometry/settings_check.hpp"

namespace vantage::nbv {

std::optional<std::string> NbvSettings::Validate() const {
  SettingsCheck check;
  // A 2 cm map of a building would not fit in memory; a 2 m one cannot tell a door from a wall.
  check.Range("resolution_m", resolution_m, 0.02, 2.0, "m")
      .Range("lambda_per_m", lambda_per_m, 0.0, 10.0, "per m")
      .Count("stop_unknown_voxels", stop_unknown_voxels, 0, 100'000'000, "voxels")
      .Count("max_scans", max_scans, 0, 10'000, "scans (0: no cap)")
      .Range("fov_min_deg", fov_min_deg, -90.0, 90.0, "deg")
      .Range("fov_max_deg", fov_max_deg, -90.0, 90.0, "deg")
      .Require(fov_min_deg < fov_max_deg, "the field of view must satisfy -90 <= fov_min_deg < fov_max_deg <= 90 deg")
      .Above("max_range_m", max_range_m, 0.0, 1000.0, "m")
      .Range("min_range_m", min_range_m, 0.0, 1000.0, "m")
      .Require(min_range_m < max_range_m, "min_range_m must be below max_range_m")
      .Above("scanner_height_m", scanner_height_m, 0.0, 10.0, "m")
      .Range("ray_step_deg", ray_step_deg, 0.0, 10.0, "deg (0: from the resolution)")
      .Above("ray_spacing_range_m", ray_spacing_range_m, 0.0, 1000.0, "m")
      .Range("robot_radius_m", robot_radius_m, 0.0, 10.0, "m")
      .Range("robot_half_width_m", robot_half_width_m, 0.0, 10.0, "m")
      .Range("narrow_cost_factor", narrow_cost_factor, 1.0, 1000.0, "(path cost per metre)")
      .Range("safety_margin_m", safety_margin_m, 0.0, 10.0, "m")
      .Range("min_expected_overlap", min_expected_overlap, 0.0, 1.0, "(a share of the view's rays)")
      .Above("candidate_spacing_m", candidate_spacing_m, 0.0, 100.0, "m")
      .Count("refine_top_candidates", refine_top_candidates, 0, 1000, "candidates")
      .Count("top_candidates_reported", top_candidates_reported, 0, 10'000, "candidates")
      .Range("start_search_radius_m", start_search_radius_m, 0.0, 100.0, "m")
      .Above("scan_step_deg", scan_step_deg, 0.0, 10.0, "deg")
      .Above("coverage_distance_m", coverage_distance_m, 0.0, 10.0, "m")
      .Range("unknown_transmittance", unknown_transmittance, 0.0, 1.0, "(a share)")
      .Above("unknown_free_path_m", unknown_free_path_m, 0.0, 1000.0, "m")
      .Range("stop_surface_fraction", stop_surface_fraction, 0.0, 1.0, "(a share of the captured surface)")
      .Range("explore_unknown_m2", explore_unknown_m2, 0.0, 1e6, "m² (0: off)")
      .Range("stop_window_m", stop_window_m, 0.0, 10'000.0, "m (0: the whole building)")
      .Range("revisit_radius_m", revisit_radius_m, 0.0, 100.0, "m")
      .Range("blocked_radius_m", blocked_radius_m, 0.0, 100.0, "m")
      .Count("blocked_targets", blocked_targets.size(), 0, 10'000, "targets")
      .Count("thermal_shots", thermal_shots, 1, 360, "shots")
      .Above("thermal_horizontal_fov_deg", thermal_horizontal_fov_deg, 0.0, 170.0, "deg")
      .Above("thermal_vertical_fov_deg", thermal_vertical_fov_deg, 0.0, 170.0, "deg")
      .Range("thermal_tilt_deg", thermal_tilt_deg, -90.0, 90.0, "deg")
      .Above("thermal_max_range_m", thermal_max_range_m, 0.0, 1000.0, "m")
      .Above("thermal_ray_spacing_range_m", thermal_ray_spacing_range_m, 0.0, 1000.0, "m")
      .Require(thermal_shots * thermal_horizontal_fov_deg >= 360.0 - 1e-9,
               "the thermal shots must cover 360 deg: thermal_shots * thermal_horizontal_fov_deg >= 360")
      .Range("room_sensed_share", room_sensed_share, 0.0, 1.0, "(a share of a room's structural area)")
      .Range("room_min_gain_share", room_min_gain_share, 0.0, 1.0, "(a share of a room's structural area)")
      .Range("wall_min_occupied_share", wall_min_occupied_share, 0.0, 1.0, "(a share of a column's voxels)")
      .Range("min_room_area_m2", min_room_area_m2, 0.0, 1e6, "m²");
  for (std::size_t i = 0; i < blocked_targets.size(); ++i) {
    check.Range(fmt::format("blocked_targets[{}].x", i), blocked_targets[i].x(), -1e6, 1e6, "m")
        .Range(fmt::format("blocked_targets[{}].y", i), blocked_targets[i].y(), -1e6, 1e6, "m");
  }
  return check.error();
}

}  // namespace vantage::nbv
