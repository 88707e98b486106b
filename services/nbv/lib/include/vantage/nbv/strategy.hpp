#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "vantage/nbv/nbv_settings.hpp"

namespace vantage::nbv {

// "vantage", "bimbot", "random"; an empty name is the default, kVantage.
std::optional<Strategy> ParseStrategy(std::string_view name);
std::string_view StrategyName(Strategy strategy);

}  // namespace vantage::nbv
