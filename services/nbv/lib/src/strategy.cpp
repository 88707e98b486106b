#include "vantage/nbv/strategy.hpp"

namespace vantage::nbv {

std::optional<Strategy> ParseStrategy(std::string_view name) {
  if (name.empty() || name == "vantage") return Strategy::kVantage;
  if (name == "bimbot") return Strategy::kBimbot;
  if (name == "random") return Strategy::kRandom;
  return std::nullopt;
}

std::string_view StrategyName(Strategy strategy) {
  switch (strategy) {
    case Strategy::kVantage:
      return "vantage";
    case Strategy::kBimbot:
      return "bimbot";
    case Strategy::kRandom:
      return "random";
  }
  return "vantage";
}

}  // namespace vantage::nbv
