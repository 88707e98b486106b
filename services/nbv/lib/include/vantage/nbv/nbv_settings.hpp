#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vantage/geometry/scanner_defaults.hpp"

namespace vantage::nbv {

// How candidates are judged (all share the map, the reachable candidates, the path and the stopping test):
// kBimbot is BIMBot Algorithm 2 as published: distinct unknown voxels * exp(-lambda * straight-line distance).
// kVantage values what a scan adds to the captured surface (sampling density from range and incidence, faces seen
// poorly or not at all, frontier voxels next to surfaces), decays it by the driven path length and penalizes views
// that could not be registered. kRandom goes to a random reachable candidate: the baseline any planner must beat.
// kNbts is MoPATD's next best thermal scan: the structural area (walls, floor, ceiling) a view's thermal shots would
// sense for the first time, room by room (nbts_strategy.cpp). Each is a PlanningStrategy of its own (strategy.hpp,
// src/strategies/), registered by name in one place.
enum class Strategy : std::uint8_t { kVantage, kBimbot, kRandom, kNbts };

// BIMBot Algorithm 2's parameters (paper defaults) plus the robot and scanner limits Vantage respects. The caller
// chooses the phase through these: structural = 0.4 m and -60..90 deg, MEP = 0.1 m and 30..90 deg.
struct NbvSettings {
  double resolution_m = 0.4;   // occupancy voxel edge (paper: 0.4 m structural, 0.1 m MEP)
  double lambda_per_m = 0.03;  // distance decay of the gain, exp(-lambda * path length)
  std::uint32_t stop_unknown_voxels = 20;
  std::uint32_t max_scans = 40;  // safety net; 0 = no cap
  double fov_min_deg = -60.0;    // scanner's vertical field of view, elevation from the horizon
  double fov_max_deg = 90.0;
  double max_range_m = 70.0;
  double min_range_m = 0.6;                          // voxels closer than this are not resolved by a scan
  double scanner_height_m = kDefaultScannerHeightM;  // above the floor (z = 0 in the mission frame)
  double ray_step_deg = 0.0;           // angular spacing of gain rays; 0 = from the resolution (see gain.hpp)
  double ray_spacing_range_m = 8.0;    // ... rays a voxel apart at this range
  double robot_radius_m = 0.32;        // circumscribed radius of the 0.52 x 0.365 m base: it turns and scans there
  double robot_half_width_m = 0.1825;  // it drives through passages wider than twice this (+ margins)
  double narrow_cost_factor = 3.0;     // path cost per metre through cells where it could not turn
  double safety_margin_m = 0.05;       // MoPATD's safety region around obstacles
  // Registrability: the share of a candidate's rays that should end on surface already in the map. Registration's
  // gate needs overlap >= 0.2 of the real scan; aiming at 0.4 leaves room for what the 0.4 m map misjudges.
  double min_expected_overlap = 0.4;
  double candidate_spacing_m = 0.4;  // coarse candidate sub-grid; the best ones are refined on the fine grid
  std::uint32_t refine_top_candidates = 4;
  std::uint32_t top_candidates_reported = 20;
  double start_search_radius_m = 1.0;  // robot cell blocked by inflation: start from the nearest free cell this near

  Strategy strategy = Strategy::kVantage;
  std::uint64_t random_seed = 0;  // kRandom's draws: seed and scan count decide the pick
  // kVantage's surface model (see surface_gain.hpp).
  double scan_step_deg = 0.25;        // the scanner's angular step the next scan is taken with
  double coverage_distance_m = 0.02;  // captured = within this of a measured point (the evaluation's 2 cm)
  double unknown_transmittance = 0.7;
  double unknown_free_path_m = 8.0;
  // kVantage stops when the best view adds less than this share of the surface captured so far (and, as every
  // strategy, when it would resolve fewer than stop_unknown_voxels).
  double stop_surface_fraction = 0.015;
  // ... but not while a view would still open this much surface in unexplored space (its unknown gain, in m2): the
  // share above grows with the building, while a room behind a door is worth the same in a large building as in a
  // small one, and one view through the door sees only part of it. 0 = off.
  double explore_unknown_m2 = 8.0;
  // > 0: the share is of the surface captured within this of the view (a square window, wall to wall of a room or
  // two), so each part of a large building is finished; 0: of all the surface captured so far.
  double stop_window_m = 0.0;
  // kVantage: a scan from (nearly) where one was taken repeats it and adds nothing the estimate may still promise.
  double revisit_radius_m = 0.5;
  // Goals the robot was sent to and did not reach (the mission sees it in the next scan's registered pose): no
  // candidate within blocked_radius_m of one, so a goal the real world does not let the base reach is not chosen again.
  std::vector<Eigen::Vector2d> blocked_targets;
  double blocked_radius_m = 0.6;

  // kNbts: the thermal camera the next scan's shots are taken with (the simulated FLIR A65's defaults,
  // sim::SimThermalCameraSettings): m shots at pans 0, 360/m, ... deg about the scanner's axis, each a pinhole of these
  // fields of view tilted up by thermal_tilt_deg. 8 shots of 45 deg cover 360 deg.
  std::uint32_t thermal_shots = 8;
  double thermal_horizontal_fov_deg = 45.0;
  double thermal_vertical_fov_deg = 37.0;
  double thermal_tilt_deg = 0.0;
  double thermal_max_range_m = 100.0;
  double thermal_ray_spacing_range_m = 24.0;  // thermal gain rays lie a voxel apart at this range (a room's length)
  // A room is finished when this share of its structural area is sensed, or when its best view would sense less than
  // room_min_gain_share of it (MoPATD: 90 %, 1 %).
  double room_sensed_share = 0.9;
  double room_min_gain_share = 0.01;
  // A voxel column is a wall (or a column) when at least this share of its known voxels between the floor and the
  // ceiling layers is occupied: furniture and ducts leave free space above or below them.
  double wall_min_occupied_share = 0.75;
  // Regions where the robot can turn that are smaller than this are not rooms (a nook between shelves).
  double min_room_area_m2 = 2.0;

  // Empty when every field is within its range; else the first field that is not (with its value, range and unit).
  std::optional<std::string> Validate() const;
};

}  // namespace vantage::nbv
