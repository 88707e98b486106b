#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/candidate_scoring.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/occupancy_map.hpp"
#include "vantage/nbv/plan_next_view.hpp"
#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

// What differs between planners in Algorithm 2: which cells may be candidates (line 6), what a candidate is worth
// (lines 8-9), when the phase stops and which candidate the robot goes to (line 12). The map, the down-projection,
// connectivity, path lengths, the coarse-to-fine candidate grid and the path are shared (PlanNextView). One object
// per plan: it may keep what it derived from the map in Prepare.
class PlanningStrategy {
 public:
  virtual ~PlanningStrategy() = default;

  // Before any candidate is judged, with the region of interest's dense snapshot and the scans' viewpoints; may
  // record what it derived in `plan` (kVantage: the surface captured so far).
  virtual void Prepare(const VoxelGrid& voxels, const std::vector<ScanViewpoint>& viewpoints, NbvPlan& plan);
  // Then, once the down-projection and the path lengths from the robot are known (kNbts: its rooms and doors).
  virtual void Locate(const ScoringContext& context, NbvPlan& plan);
  // Whether a reachable, clear, roofed cell away from the blocked goals may be a candidate.
  virtual bool Admits(const Eigen::Vector2d& xy) const;
  // Whether the fine cells around the best coarse candidates are judged too.
  virtual bool RefinesBestCandidates() const;
  // The candidates' gain, distance and score; one entry per cell, in order.
  virtual std::vector<ScoredCandidate> Score(const ScoringContext& context,
                                             const std::vector<std::size_t>& cells) const = 0;
  // The stopping criterion on every judged candidate: sets plan.best_value and plan.stop_threshold, and gives the
  // reason to stop, as a sentence with units, when the best view adds too little (none: go on). The scan cap is
  // every strategy's and decided by PlanNextView.
  virtual std::optional<std::string> StopReason(const std::vector<ScoredCandidate>& scored, NbvPlan& plan) const = 0;
  // The candidate the robot goes to; `scored` is best score first and not empty.
  virtual const ScoredCandidate& Choose(const std::vector<ScoredCandidate>& scored, const NbvPlan& plan,
                                        std::size_t scans_taken) const;
};

// The registry of strategies, by name ("vantage", "bimbot", "random", "nbts"); an empty name is the default, kVantage.
std::optional<Strategy> ParseStrategy(std::string_view name);
std::string_view StrategyName(Strategy strategy);
// "vantage, bimbot, random, nbts": for messages that list what is known.
std::string KnownStrategyNames();
// Whether the strategy's mission goes on to BIMBot's MEP phase when the structural one stops (kNbts plans the thermal
// survey of the structure: its mission ends there).
bool PlansMepPhase(Strategy strategy);
// A fresh strategy for one plan with `settings` (which must outlive it).
std::unique_ptr<PlanningStrategy> MakeStrategy(const NbvSettings& settings);

}  // namespace vantage::nbv
