#include "vantage/nbv/stopping.hpp"

#include <fmt/format.h>

namespace vantage::nbv {

StopDecision DecideStop(std::optional<double> best_gain, double threshold, std::string_view threshold_name,
                        std::size_t scans_taken, std::uint32_t max_scans) {
  if (max_scans > 0 && scans_taken >= max_scans) {
    return {true, fmt::format("max scans reached ({} >= {})", scans_taken, max_scans)};
  }
  if (!best_gain) return {true, "no reachable candidate"};
  if (*best_gain < threshold) {
    return {true, fmt::format("best gain {:.4g} below {} {:.4g}", *best_gain, threshold_name, threshold)};
  }
  return {};
}

}  // namespace vantage::nbv
