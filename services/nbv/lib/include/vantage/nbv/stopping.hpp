#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

struct StopDecision {
  bool stop = false;
  std::string reason;  // empty when not stopping
};

// BIMBot's stopping criterion, tested on what a scan can still resolve. The paper says "fewer than 20 unknown
// voxels", but unknown voxels inside walls, columns and furniture can never be sensed, so the map's unknown count
// never falls that low; the best candidate's gain (distinct unknown voxels its rays reach, or for kVantage the
// surface it would add) is the resolvable part: each strategy compares it with its threshold and words the reason
// (PlanningStrategy::StopReason). Every strategy also stops at the scan cap, which comes first.
StopDecision DecideStop(const std::optional<std::string>& strategy_reason, std::size_t scans_taken,
                        std::uint32_t max_scans);
// The same when no candidate is reachable: no free cell within `search_radius_m` of the robot to plan from.
StopDecision DecideStopWithoutCandidates(std::size_t scans_taken, std::uint32_t max_scans, double search_radius_m);

// The surface captured so far near a point: per xy column of the voxel grid, summed over a square window in constant
// time (a summed-area table). What a view adds is judged against the surface of its own part of the building, so
// the rooms of a large building are finished as a small building would be.
class CapturedNearby {
 public:
  // `captured`: 6 face shares per voxel of `voxels` (SurfaceField::captured).
  CapturedNearby(const VoxelGrid& voxels, const std::vector<float>& captured);
  // Captured faces in the columns within `half_width_m` of `xy` (along x and y).
  double Around(const Eigen::Vector2d& xy, double half_width_m) const;

 private:
  double At(int x, int y) const;  // sum over columns [0, x) x [0, y)
  Eigen::Vector2d min_corner_;
  double resolution_m_ = 0.0;
  int width_ = 0, height_ = 0;
  std::vector<double> sums_;  // (width + 1) x (height + 1)
};

}  // namespace vantage::nbv
