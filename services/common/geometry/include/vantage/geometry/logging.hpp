#pragma once

#include <string>

namespace vantage {

// Sets spdlog's default logger for a service: one line per event, ISO time, level and service name first.
// Call sites put `mission=<id> scan=<id>` on every line that concerns them.
void SetupLogging(const std::string& service_name, const std::string& level = "info");

}  // namespace vantage
