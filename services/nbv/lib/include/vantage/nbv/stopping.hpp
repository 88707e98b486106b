#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vantage::nbv {

struct StopDecision {
  bool stop = false;
  std::string reason;  // empty when not stopping
};

// BIMBot's stopping criterion, tested on what a scan can still resolve. The paper says "fewer than 20 unknown
// voxels", but unknown voxels inside walls, columns and furniture can never be sensed, so the map's unknown count
// never falls that low; the best candidate's gain (distinct unknown voxels its rays reach, or for kVantage the
// surface it would add) is the resolvable part, and that is what is compared with `threshold`, named `threshold_name`
// in the reason. Also stops when no candidate is reachable, or at the scan cap.
StopDecision DecideStop(std::optional<double> best_gain, double threshold, std::string_view threshold_name,
                        std::size_t scans_taken, std::uint32_t max_scans);

}  // namespace vantage::nbv
