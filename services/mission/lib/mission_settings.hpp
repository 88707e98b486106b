#pragma once

#include <optional>
#include <string>

#include "vantage/geometry/scanner_defaults.hpp"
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
  double scanner_height_m = kDefaultScannerHeightM;
  double horizontal_step_deg = 0.25;
  double vertical_step_deg = 0.25;
  double min_range_m = 0.6;
  double max_range_m = 70.0;

  // Empty when every default is within its range; else the first that is not (with its value, range and unit).
  std::optional<std::string> Validate() const;
};

// Fills every unset (zero) field with its default; set fields are kept.
v1::MissionSettings WithDefaults(const v1::MissionSettings& settings, const MissionDefaults& defaults = {});
// Settings as WithDefaults completes them: empty when every field is within its range and the strategy and
// registration method are known; else the first field that is not, with its value, range and unit. CreateMission
// (gRPC, and REST through it) refuses a mission whose settings fail it. The scanner's steps must also give, in each
// phase's field of view (the MEP phase's from `defaults`), no more directions than a scan may have points
// (kMaxScanPoints): a 0.001 deg step would ask the robot for 10^10 rays.
std::optional<std::string> Validate(const v1::MissionSettings& settings, const MissionDefaults& defaults = {});

// The REST API spells planner_strategy and registration_method as lowercase words ("bimbot", "ndt"), proto JSON as
// enum names (PLANNER_STRATEGY_BIMBOT). The body of a REST request with its words as names; std::invalid_argument
// naming the field for an unknown word. A body that is not JSON is returned as given, for the parser to report.
std::string EnumNamesFromRestWords(const std::string& json);
// Proto JSON as printed (no whitespace) with those fields' enum names as the words.
std::string RestWordsFromEnumNames(std::string json);

// The planner's settings for a phase: the MEP phase uses its finer map and upward field of view.
v1::PlannerSettings PlannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults = {});
// How the scanner is set for the next scan of the mission in a phase.
v1::ScannerSettings ScannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults = {});

}  // namespace vantage::mission
