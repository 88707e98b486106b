#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "agent/agent.hpp"
#include "vantage/geometry/settings_check.hpp"
#include "vantage/geometry/sweep_size.hpp"
#include "vantage/wire/codec.hpp"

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
      .Nested("default_scan", CheckScanSettings(default_scan));
  check.Count("thermal.shots", static_cast<std::uint64_t>(std::max(thermal.shots, 0)), 1, 360, "shots")
      .Range("thermal.tilt_deg", thermal.tilt_deg, -90.0, 90.0, "deg")
      .Range("thermal.seconds_per_shot_s", thermal.seconds_per_shot_s, 0.0, 600.0, "s")
      .Nested("sim_camera", sim::Validate(sim_camera));
  if (scanner_height_m) check.Above("scanner_height_m", *scanner_height_m, 0.0, 10.0, "m");
  return check.error();
}

std::optional<std::string> CheckScanSettings(const drivers::ScanSettings& settings) {
  SettingsCheck check;
  // 0.01 deg is finer than any TLS preset (1/4: 0.035 deg); a finer step would ask for billions of rays.
  check.Above("horizontal_step_deg", settings.horizontal_step_deg, 0.01, 10.0, "deg")
      .Above("vertical_step_deg", settings.vertical_step_deg, 0.01, 10.0, "deg")
      .Range("fov_min_deg", settings.fov_min_deg, -90.0, 90.0, "deg")
      .Range("fov_max_deg", settings.fov_max_deg, -90.0, 90.0, "deg")
      .Require(settings.fov_min_deg < settings.fov_max_deg, "fov_min_deg must be below fov_max_deg")
      .Range("min_range_m", settings.min_range_m, 0.0, 1000.0, "m")
      .Above("max_range_m", settings.max_range_m, settings.min_range_m, 1000.0, "m (above min_range_m)")
      .Above("scanner_height_m", settings.scanner_height_m, 0.0, 10.0, "m");
  if (check.error()) return check.error();
  const double directions = SweepDirectionCount(settings.horizontal_step_deg, settings.vertical_step_deg,
                                                settings.fov_min_deg, settings.fov_max_deg);
  if (directions > static_cast<double>(kMaxScanPoints)) {
    return fmt::format(
        "horizontal_step_deg and vertical_step_deg ({} and {} deg) sweep {:.0f} directions over {} to {} deg, more "
        "than the {} points a scan may have",
        settings.horizontal_step_deg, settings.vertical_step_deg, directions, settings.fov_min_deg,
        settings.fov_max_deg, kMaxScanPoints);
  }
  return std::nullopt;
}

}  // namespace vantage::agent
