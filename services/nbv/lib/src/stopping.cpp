#include "vantage/nbv/stopping.hpp"

namespace vantage::nbv {

StopDecision DecideStop(std::optional<std::uint32_t> best_gain, std::uint32_t stop_unknown_voxels,
                        std::size_t scans_taken, std::uint32_t max_scans) {
  if (max_scans > 0 && scans_taken >= max_scans) {
    return {true, "max scans reached (" + std::to_string(scans_taken) + " >= " + std::to_string(max_scans) + ")"};
  }
  if (!best_gain) return {true, "no reachable candidate"};
  if (*best_gain < stop_unknown_voxels) {
    return {true, "best gain " + std::to_string(*best_gain) + " below stop_unknown_voxels " +
                      std::to_string(stop_unknown_voxels)};
  }
  return {};
}

}  // namespace vantage::nbv
