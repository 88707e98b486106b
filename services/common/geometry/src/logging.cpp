#include "vantage/geometry/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace vantage {

void SetupLogging(const std::string& service_name, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(service_name);
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ service=%n %v");
  logger->set_level(spdlog::level::from_str(level));
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace vantage
