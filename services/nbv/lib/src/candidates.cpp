#include "vantage/nbv/candidates.hpp"

#include <algorithm>
#include <cmath>

namespace vantage::nbv {
namespace {

// A scan position must lie inside the building: under a sensed roof (an occupied voxel above the scanner in the
// cell's column). Free floor seen through a window or an open gate has none, so the robot is never sent outside.
bool Roofed(const VoxelGrid& voxels, const Eigen::Vector2d& xy, double scanner_height_m) {
  const Eigen::Vector3i low = voxels.VoxelAt({xy.x(), xy.y(), scanner_height_m});
  if (low.x() < 0 || low.y() < 0 || low.x() >= voxels.size.x() || low.y() >= voxels.size.y()) return false;
  for (int z = std::max(low.z(), 0); z < voxels.size.z(); ++z) {
    if (voxels.At({low.x(), low.y(), z}) == VoxelState::kOccupied) return true;
  }
  return false;
}

}  // namespace

CandidateCells::CandidateCells(const VoxelGrid& voxels, const Grid2D& grid, const NbvSettings& settings,
                               const PlanningStrategy& strategy)
    : voxels_(voxels),
      grid_(grid),
      settings_(settings),
      strategy_(strategy),
      stride_(std::max(1, static_cast<int>(std::lround(settings.candidate_spacing_m / grid.cell_m)))) {}

bool CandidateCells::Qualifies(std::size_t cell) const {
  const Eigen::Vector2d xy = grid_.CentreOf(grid_.CellOf(cell));
  if (grid_.clear[cell] == 0 || !Roofed(voxels_, xy, settings_.scanner_height_m)) return false;
  for (const Eigen::Vector2d& blocked : settings_.blocked_targets)
    if ((blocked - xy).norm() < settings_.blocked_radius_m) return false;
  return strategy_.Admits(xy);
}

std::vector<std::size_t> CandidateCells::Coarse(const std::vector<std::size_t>& reachable,
                                                const Eigen::Vector2i& start) {
  std::vector<std::size_t> coarse;
  for (std::size_t cell : reachable) {
    const Eigen::Vector2i xy = grid_.CellOf(cell);
    if (xy.x() % stride_ == 0 && xy.y() % stride_ == 0 && Qualifies(cell)) coarse.push_back(cell);
  }
  if (coarse.empty()) coarse.push_back(grid_.Index(start));
  judged_.insert(coarse.begin(), coarse.end());
  return coarse;
}

std::vector<std::size_t> CandidateCells::AroundBest(const std::vector<ScoredCandidate>& best_first,
                                                    const DistanceField& field) {
  std::vector<std::size_t> refine;
  const int half = stride_ / 2;
  const int step = std::max(1, half);
  const std::size_t count = std::min<std::size_t>(settings_.refine_top_candidates, best_first.size());
  for (std::size_t i = 0; i < count && half > 0 && strategy_.RefinesBestCandidates(); ++i) {
    const Eigen::Vector2i centre = grid_.CellAt(best_first[i].xy);
    for (int dy = -half; dy <= half; dy += step) {
      for (int dx = -half; dx <= half; dx += step) {
        const Eigen::Vector2i cell = centre + Eigen::Vector2i(dx, dy);
        if (!grid_.Contains(cell) || field.distance_m[grid_.Index(cell)] == DistanceField::kUnreachable) continue;
        if (!Qualifies(grid_.Index(cell))) continue;
        if (judged_.insert(grid_.Index(cell)).second) refine.push_back(grid_.Index(cell));
      }
    }
  }
  return refine;
}

}  // namespace vantage::nbv
