#include "vantage/nbv/phases.hpp"

#include "vantage/geometry/settings_check.hpp"
#include "vantage/nbv/strategy.hpp"

namespace vantage::nbv {

NbvSettings SettingsFor(const PhasedSettings& settings, Phase phase) {
  const PhaseSettings& chosen = phase == Phase::kMep ? settings.mep : settings.structural;
  NbvSettings out = settings.common;
  out.resolution_m = chosen.resolution_m;
  out.fov_min_deg = chosen.fov_min_deg;
  out.fov_max_deg = chosen.fov_max_deg;
  out.candidate_spacing_m = chosen.candidate_spacing_m;
  out.stop_unknown_voxels = chosen.stop_unknown_voxels;
  out.stop_surface_fraction = chosen.stop_surface_fraction;
  out.explore_unknown_m2 = chosen.explore_unknown_m2;
  out.ray_spacing_range_m = chosen.ray_spacing_range_m;
  out.stop_window_m = chosen.stop_window_m;
  return out;
}

std::optional<std::string> PhasedSettings::Validate() const {
  SettingsCheck check;
  check.Nested("structural", SettingsFor(*this, Phase::kStructural).Validate())
      .Nested("mep", SettingsFor(*this, Phase::kMep).Validate());
  return check.error();
}

PhasedPlan PlanPhased(OccupancyMap& map, const PlanarPose& robot_pose, Phase phase, const PhasedSettings& settings) {
  PhasedPlan phased;
  phased.phase = phase;
  NbvSettings nbv = SettingsFor(settings, phase);
  map.SetResolution(nbv.resolution_m);
  const bool mep_phase = settings.mep_phase && PlansMepPhase(settings.common.strategy);
  // The finer map serves the down-projection's free space too, so it is kept whatever phase comes next.
  if (phase == Phase::kStructural && settings.prepare_mep_map) map.PrepareResolution(settings.mep.resolution_m);
  phased.plan = PlanNextView(map, robot_pose, nbv);
  const bool capped = nbv.max_scans > 0 && map.scan_count() >= nbv.max_scans;
  if (phased.plan.stop && phase == Phase::kStructural && mep_phase && !capped) {
    const double structural_time_s = phased.plan.planning_time_s;
    nbv = SettingsFor(settings, Phase::kMep);
    map.SetResolution(nbv.resolution_m);
    phased.plan = PlanNextView(map, robot_pose, nbv);
    phased.plan.planning_time_s += structural_time_s;
    phased.phase = Phase::kMep;
    phased.phase_advanced = true;
  }
  phased.mission_complete = phased.plan.stop;
  return phased;
}

}  // namespace vantage::nbv
