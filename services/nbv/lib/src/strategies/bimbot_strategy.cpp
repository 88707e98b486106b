#include "strategies/bimbot_strategy.hpp"

#include <cmath>

#include <fmt/format.h>

namespace vantage::nbv {

std::vector<ScoredCandidate> BimbotStrategy::Score(const ScoringContext& context,
                                                   const std::vector<std::size_t>& cells) const {
  // Algorithm 2, lines 8-9.
  PlacedCandidates placed = PlaceCandidates(context, cells);
  const std::vector<ViewEstimate> views =
      EstimateViewsParallel(context.voxels, placed.origins, GainSettingsOf(settings_));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ScoredCandidate& candidate = placed.candidates[i];
    candidate.gain = views[i].gain;
    candidate.value = views[i].gain;
    candidate.expected_overlap = views[i].expected_overlap();
    candidate.distance_m = (candidate.xy - context.robot_xy).norm();
    candidate.score = candidate.value * std::exp(-settings_.lambda_per_m * candidate.distance_m);
  }
  return std::move(placed.candidates);
}

std::optional<std::string> BimbotStrategy::StopReason(const std::vector<ScoredCandidate>&, NbvPlan& plan) const {
  plan.best_value = plan.gain;
  plan.stop_threshold = static_cast<double>(settings_.stop_unknown_voxels);
  if (!(plan.best_value < plan.stop_threshold)) return std::nullopt;
  return fmt::format("the best view would resolve {} unknown voxels of {:.2f} m, below stop_unknown_voxels ({} voxels)",
                     plan.gain, settings_.resolution_m, settings_.stop_unknown_voxels);
}

}  // namespace vantage::nbv

namespace vantage::nbv {

std::unique_ptr<PlanningStrategy> MakeBimbotStrategy(const NbvSettings& settings) {
  return std::make_unique<BimbotStrategy>(settings);
}

}  // namespace vantage::nbv
