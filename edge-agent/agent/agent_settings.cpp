#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "agent/agent.hpp"
#include "vantage/geometry/settings_check.hpp"

namespace vantage::agent {

std::optional<std::string> AgentSettings::Validate() const {
  SettingsCheck check;
  check.Require(!robot_name.empty(), "robot_name is empty; the robot registers under it")
      .Above("next_task_deadline_s", next_task_deadline_s, 0.0, 3600.0, "s")
      .Above("call_deadline_s", call_deadline_s, 0.0, 3600.0, "s")
      .Above("upload_deadline_s", upload_deadline_s, 0.0, 86'400.0, "s")
      .Above("heartbeat_period_s", heartbeat_period_s, 0.0, 3600.0, "s")
      .Above("max_idle_s", max_idle_s, 0.0, 30.0 * 86'400.0, "s")
      .Require(max_missions >= 0, "max_missions is " + std::to_string(max_missions) +
                                      "; it must be >= 0 (0: serve missions until stopped)")
      .Above("backoff_initial_s", backoff_initial_s, 0.0, 3600.0, "s")
      .Range("backoff_max_s", backoff_max_s, backoff_initial_s, 3600.0, "s (at least backoff_initial_s)")
      .Count("permanent_failure_attempts", static_cast<std::uint64_t>(std::max(permanent_failure_attempts, 0)), 1, 1000,
             "attempts")
      // 0.01 deg is finer than any TLS preset (1/4: 0.035 deg); a finer step would ask for billions of rays.
      .Above("default_scan.horizontal_step_deg", default_scan.horizontal_step_deg, 0.01, 10.0, "deg")
      .Above("default_scan.vertical_step_deg", default_scan.vertical_step_deg, 0.01, 10.0, "deg")
      .Range("default_scan.fov_min_deg", default_scan.fov_min_deg, -90.0, 90.0, "deg")
      .Range("default_scan.fov_max_deg", default_scan.fov_max_deg, -90.0, 90.0, "deg")
      .Require(default_scan.fov_min_deg < default_scan.fov_max_deg,
               "default_scan's field of view must satisfy -90 <= fov_min_deg < fov_max_deg <= 90 deg")
      .Range("default_scan.min_range_m", default_scan.min_range_m, 0.0, 1000.0, "m")
      .Above("default_scan.max_range_m", default_scan.max_range_m, default_scan.min_range_m, 1000.0,
             "m (above min_range_m)")
      .Above("default_scan.scanner_height_m", default_scan.scanner_height_m, 0.0, 10.0, "m");
  check.Count("thermal.shots", static_cast<std::uint64_t>(std::max(thermal.shots, 0)), 1, 360, "shots")
      .Range("thermal.tilt_deg", thermal.tilt_deg, -90.0, 90.0, "deg")
      .Range("thermal.seconds_per_shot_s", thermal.seconds_per_shot_s, 0.0, 600.0, "s")
      .Nested("sim_camera", sim::Validate(sim_camera));
  if (scanner_height_m) check.Above("scanner_height_m", *scanner_height_m, 0.0, 10.0, "m");
  return check.error();
}

}  // namespace vantage::agent
