#pragma once

#include <cstddef>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/down_projection.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/path.hpp"
#include "vantage/nbv/plan_next_view.hpp"
#include "vantage/nbv/strategy.hpp"
#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

// Algorithm 2, line 6 (each connected cell is a candidate), coarse to fine: a sub-grid of the reachable cells first,
// every candidate_spacing_m, then the fine cells around the best few. A cell qualifies when it is clear, lies under a
// sensed roof, is away from the goals the robot could not reach, and the strategy admits it. Each cell is judged once.
class CandidateCells {
 public:
  CandidateCells(const VoxelGrid& voxels, const Grid2D& grid, const NbvSettings& settings,
                 const PlanningStrategy& strategy);

  // The qualifying cells of the sub-grid among `reachable`; the start cell when none qualifies.
  std::vector<std::size_t> Coarse(const std::vector<std::size_t>& reachable, const Eigen::Vector2i& start);
  // The qualifying reachable cells around the best refine_top_candidates of `best_first` not judged yet.
  std::vector<std::size_t> AroundBest(const std::vector<ScoredCandidate>& best_first, const DistanceField& field);

 private:
  bool Qualifies(std::size_t cell) const;

  const VoxelGrid& voxels_;
  const Grid2D& grid_;
  const NbvSettings& settings_;
  const PlanningStrategy& strategy_;
  int stride_;  // sub-grid spacing in cells
  std::unordered_set<std::size_t> judged_;
};

}  // namespace vantage::nbv
