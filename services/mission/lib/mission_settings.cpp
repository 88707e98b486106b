#include "mission/lib/mission_settings.hpp"

namespace vantage::mission {
namespace {

template <typename T>
T OrDefault(T value, T fallback) {
  return value == T{} ? fallback : value;
}

}  // namespace

v1::MissionSettings WithDefaults(const v1::MissionSettings& settings, const MissionDefaults& defaults) {
  v1::MissionSettings out = settings;
  v1::PlannerSettings& planner = *out.mutable_planner();
  planner.set_resolution_m(OrDefault(planner.resolution_m(), defaults.resolution_m));
  // A field of view of exactly 0..0 is meaningless, so an unset pair takes the default pair.
  if (planner.fov_min_deg() == 0.0 && planner.fov_max_deg() == 0.0) {
    planner.set_fov_min_deg(defaults.fov_min_deg);
    planner.set_fov_max_deg(defaults.fov_max_deg);
  }
  planner.set_lambda_per_m(OrDefault(planner.lambda_per_m(), defaults.lambda_per_m));
  planner.set_stop_unknown_voxels(OrDefault(planner.stop_unknown_voxels(), defaults.stop_unknown_voxels));
  planner.set_max_scans(OrDefault(planner.max_scans(), defaults.max_scans));
  out.set_scanner_height_m(OrDefault(out.scanner_height_m(), defaults.scanner_height_m));
  out.set_horizontal_step_deg(OrDefault(out.horizontal_step_deg(), defaults.horizontal_step_deg));
  out.set_vertical_step_deg(OrDefault(out.vertical_step_deg(), defaults.vertical_step_deg));
  return out;
}

v1::PlannerSettings PlannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults) {
  v1::PlannerSettings planner = WithDefaults(settings, defaults).planner();
  if (phase == v1::PHASE_MEP) {
    planner.set_resolution_m(defaults.mep_resolution_m);
    planner.set_fov_min_deg(defaults.mep_fov_min_deg);
    planner.set_fov_max_deg(defaults.mep_fov_max_deg);
  }
  return planner;
}

v1::ScannerSettings ScannerSettingsFor(const v1::MissionSettings& settings, v1::Phase phase,
                                       const MissionDefaults& defaults) {
  const v1::MissionSettings complete = WithDefaults(settings, defaults);
  const v1::PlannerSettings planner = PlannerSettingsFor(complete, phase, defaults);
  v1::ScannerSettings scanner;
  scanner.set_horizontal_step_deg(complete.horizontal_step_deg());
  scanner.set_vertical_step_deg(complete.vertical_step_deg());
  scanner.set_fov_min_deg(planner.fov_min_deg());
  scanner.set_fov_max_deg(planner.fov_max_deg());
  scanner.set_min_range_m(defaults.min_range_m);
  scanner.set_max_range_m(defaults.max_range_m);
  scanner.set_scanner_height_m(complete.scanner_height_m());
  return scanner;
}

}  // namespace vantage::mission
