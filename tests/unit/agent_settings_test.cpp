// The agent's settings as its command line sets them: the defaults pass, and a number out of range, NaN or Inf is
// refused with the field, the value and the range, before the agent starts.
#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <string>

#include "agent/agent.hpp"

namespace vantage::agent {
namespace {

std::string ErrorOf(const AgentSettings& settings) { return settings.Validate().value_or(""); }

TEST(AgentSettings, TheDefaultsValidate) { EXPECT_EQ(AgentSettings{}.Validate(), std::nullopt); }

TEST(AgentSettings, EveryRefusalNamesTheFieldValueAndRange) {
  AgentSettings settings;
  settings.heartbeat_period_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ErrorOf(settings), "heartbeat_period_s is nan; it must be a finite number above 0 and at most 3600 s");

  settings = {};
  settings.max_idle_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(ErrorOf(settings).find("max_idle_s is inf"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.backoff_max_s = 0.1;  // below backoff_initial_s = 0.2
  EXPECT_NE(ErrorOf(settings).find("backoff_max_s is 0.1"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.default_scan.horizontal_step_deg = 0.001;  // billions of rays per scan
  EXPECT_NE(ErrorOf(settings).find("default_scan.horizontal_step_deg is 0.001"), std::string::npos)
      << ErrorOf(settings);

  settings = {};
  settings.default_scan.horizontal_step_deg = 0.02;  // in range, but with 0.02 deg vertically: 135 M rays
  settings.default_scan.vertical_step_deg = 0.02;
  EXPECT_NE(ErrorOf(settings).find(
                "default_scan.horizontal_step_deg and vertical_step_deg (0.02 and 0.02 deg) sweep 135018000 "
                "directions over -60 to 90 deg"),
            std::string::npos)
      << ErrorOf(settings);

  settings = {};
  settings.default_scan.fov_min_deg = 10.0;
  settings.default_scan.fov_max_deg = 0.0;
  EXPECT_NE(ErrorOf(settings).find("default_scan.fov_min_deg must be below fov_max_deg"), std::string::npos)
      << ErrorOf(settings);

  settings = {};
  settings.scanner_height_m = 0.0;
  EXPECT_NE(ErrorOf(settings).find("scanner_height_m is 0"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.robot_name.clear();
  EXPECT_NE(ErrorOf(settings).find("robot_name is empty"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.permanent_failure_attempts = 0;
  EXPECT_NE(ErrorOf(settings).find("permanent_failure_attempts is 0"), std::string::npos) << ErrorOf(settings);
}

TEST(AgentSettings, TheThermalSweepAndTheSimulatedCameraAreChecked) {
  AgentSettings settings;
  settings.thermal.shots = 0;
  EXPECT_NE(ErrorOf(settings).find("thermal.shots is 0"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.thermal.tilt_deg = 120.0;
  EXPECT_NE(ErrorOf(settings).find("thermal.tilt_deg is 120"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.thermal.seconds_per_shot_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf(settings).find("thermal.seconds_per_shot_s is nan"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.sim_camera.horizontal_fov_deg = std::numeric_limits<double>::infinity();
  EXPECT_NE(ErrorOf(settings).find("sim_camera.horizontal_fov_deg is inf"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.sim_camera.width_px = 100000;  // 100000 × 512 floats per shot
  EXPECT_NE(ErrorOf(settings).find("sim_camera.width_px is 100000"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.sim_camera.noise_sigma_k = -0.1;
  EXPECT_NE(ErrorOf(settings).find("sim_camera.noise_sigma_k is -0.1"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.sim_camera.vignetting_corner_loss_k = 25.0;
  EXPECT_NE(ErrorOf(settings).find("sim_camera.vignetting_corner_loss_k is 25"), std::string::npos)
      << ErrorOf(settings);

  settings = {};
  settings.sim_camera.mount_offset_m.y() = 3.0;
  EXPECT_NE(ErrorOf(settings).find("sim_camera.mount_offset_m is 3"), std::string::npos) << ErrorOf(settings);
}

}  // namespace
}  // namespace vantage::agent
