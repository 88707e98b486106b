#include "vantage/nbv/stopping.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace vantage::nbv {

namespace {

std::optional<StopDecision> AtScanCap(std::size_t scans_taken, std::uint32_t max_scans) {
  if (max_scans == 0 || scans_taken < max_scans) return std::nullopt;
  return StopDecision{
      true, fmt::format("max scans reached: {} scans taken, the cap (max_scans) is {}", scans_taken, max_scans)};
}

}  // namespace

StopDecision DecideStop(const std::optional<std::string>& strategy_reason, std::size_t scans_taken,
                        std::uint32_t max_scans) {
  if (const std::optional<StopDecision> capped = AtScanCap(scans_taken, max_scans)) return *capped;
  if (strategy_reason) return {true, *strategy_reason};
  return {};
}

StopDecision DecideStopWithoutCandidates(std::size_t scans_taken, std::uint32_t max_scans, double search_radius_m) {
  if (const std::optional<StopDecision> capped = AtScanCap(scans_taken, max_scans)) return *capped;
  return {true, fmt::format("no reachable candidate: the robot's cell and every free cell within {:.2f} m of it are "
                            "blocked by the inflated obstacles",
                            search_radius_m)};
}

CapturedNearby::CapturedNearby(const VoxelGrid& voxels, const std::vector<float>& captured)
    : min_corner_(voxels.min_corner.head<2>()),
      resolution_m_(voxels.resolution_m),
      width_(voxels.size.x()),
      height_(voxels.size.y()),
      sums_(static_cast<std::size_t>(width_ + 1) * static_cast<std::size_t>(height_ + 1), 0.0) {
  const std::size_t stride = static_cast<std::size_t>(width_ + 1);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      double column = 0.0;
      for (int z = 0; z < voxels.size.z(); ++z) {
        const std::size_t voxel = voxels.Index({x, y, z});
        for (int side = 0; side < 6; ++side) column += captured[6 * voxel + static_cast<std::size_t>(side)];
      }
      const std::size_t at = static_cast<std::size_t>(y + 1) * stride + static_cast<std::size_t>(x + 1);
      sums_[at] = column + sums_[at - 1] + sums_[at - stride] - sums_[at - stride - 1];
    }
  }
}

double CapturedNearby::At(int x, int y) const {
  x = std::clamp(x, 0, width_);
  y = std::clamp(y, 0, height_);
  return sums_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_ + 1) + static_cast<std::size_t>(x)];
}

double CapturedNearby::Around(const Eigen::Vector2d& xy, double half_width_m) const {
  const Eigen::Vector2d low = (xy - min_corner_).array() / resolution_m_ - half_width_m / resolution_m_;
  const Eigen::Vector2d high = (xy - min_corner_).array() / resolution_m_ + half_width_m / resolution_m_;
  const int x0 = static_cast<int>(std::floor(low.x())), y0 = static_cast<int>(std::floor(low.y()));
  const int x1 = static_cast<int>(std::ceil(high.x())), y1 = static_cast<int>(std::ceil(high.y()));
  return At(x1, y1) - At(x0, y1) - At(x1, y0) + At(x0, y0);
}

}  // namespace vantage::nbv
