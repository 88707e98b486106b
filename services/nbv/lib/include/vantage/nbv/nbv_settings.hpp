#pragma once

#include <cstdint>

namespace vantage::nbv {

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
  double min_range_m = 0.6;          // voxels closer than this are not resolved by a scan
  double scanner_height_m = 1.5;     // above the floor (z = 0 in the mission frame)
  double ray_step_deg = 0.0;         // angular spacing of gain rays; 0 = from the resolution (see gain.hpp)
  double robot_radius_m = 0.32;      // circumscribed radius of the 0.52 x 0.365 m base
  double safety_margin_m = 0.05;     // MoPATD's safety region around obstacles
  // Registrability: the share of a candidate's rays that should end on surface already in the map. Registration's
  // gate needs overlap >= 0.2 of the real scan; aiming at 0.4 leaves room for what the 0.4 m map misjudges.
  double min_expected_overlap = 0.4;
  double candidate_spacing_m = 0.4;  // coarse candidate sub-grid; the best ones are refined on the fine grid
  std::uint32_t refine_top_candidates = 4;
  std::uint32_t top_candidates_reported = 20;
  double start_search_radius_m = 1.0;  // robot cell blocked by inflation: start from the nearest free cell this near
};

}  // namespace vantage::nbv
