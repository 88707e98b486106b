#pragma once

#include "vantage/v1/mission.pb.h"
#include "vantage/v1/scan.pb.h"

namespace vantage::mission {

// Defaults for unset mission settings (BIMBot 3.2.5 and the FARO Focus-class scanner the project simulates).
struct MissionDefaults {
  double resolution_m = 0.4;      // structural phase occupancy voxel
  double mep_resolution_m = 0.1;  // MEP phase
  double fov_min_deg = -60.0;     // structural vertical field of view
  double fov_max_deg = 90.0;
  double mep_fov_min_deg = 30.0;  // MEP looks up at ducts and pipes
  double mep_fov_max_deg = 90.0;
  double lambda_per_m = 0.03;
  std::uint32_t stop_unknown_voxels = 20;
  std::uint32_t max_scans = 30;
  double scanner_height_m = 1.4;
  double horizontal_step_deg = 0.25;
  double vertical_step_deg = 0.25;
  double min_range_m = 0.6;
  double max_range_m = 70.0;
};

// Fills every unset (zero) field with its default; set fields are kept.
v1::MissionSettings WithDefaults(const v1::MissionSettings& settings, const MissionDefaults& defaults = {});
// The planner's settings for a phase: the MEP phase uses its finer map and upward field of view.
v1::PlannerSettings PlannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults = {});
// How the scanner is set for the next scan of the mission in a phase.
v1::ScannerSettings ScannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults = {});

}  // namespace vantage::mission
