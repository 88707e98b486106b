#pragma once

#include "vantage/nbv/strategy.hpp"

namespace vantage::nbv {

// BIMBot Algorithm 2 as published: a candidate is worth the distinct unknown voxels its rays would resolve, decayed
// by exp(-lambda * straight-line distance); the phase stops when the best one resolves fewer than
// stop_unknown_voxels.
class BimbotStrategy : public PlanningStrategy {
 public:
  explicit BimbotStrategy(const NbvSettings& settings) : settings_(settings) {}

  std::vector<ScoredCandidate> Score(const ScoringContext& context,
                                     const std::vector<std::size_t>& cells) const override;
  std::optional<std::string> StopReason(const std::vector<ScoredCandidate>& scored, NbvPlan& plan) const override;

 protected:
  const NbvSettings& settings_;
};

}  // namespace vantage::nbv
