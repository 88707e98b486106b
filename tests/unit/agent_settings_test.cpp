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
  settings.scanner_height_m = 0.0;
  EXPECT_NE(ErrorOf(settings).find("scanner_height_m is 0"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.robot_name.clear();
  EXPECT_NE(ErrorOf(settings).find("robot_name is empty"), std::string::npos) << ErrorOf(settings);

  settings = {};
  settings.permanent_failure_attempts = 0;
  EXPECT_NE(ErrorOf(settings).find("permanent_failure_attempts is 0"), std::string::npos) << ErrorOf(settings);
}

}  // namespace
}  // namespace vantage::agent
