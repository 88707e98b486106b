#include <random>

#include "strategies/bimbot_strategy.hpp"

namespace vantage::nbv {
namespace {

// The baseline any planner must beat: a random reachable candidate of the coarse grid. It stops as BIMBot does, so
// it scans until the map holds as little a scan could resolve as BIMBot's would.
class RandomStrategy final : public BimbotStrategy {
 public:
  using BimbotStrategy::BimbotStrategy;

  bool RefinesBestCandidates() const override { return false; }

  // Seed and scan count decide the pick, so a mission replays.
  const ScoredCandidate& Choose(const std::vector<ScoredCandidate>& scored, const NbvPlan&,
                                std::size_t scans_taken) const override {
    std::mt19937_64 random(settings_.random_seed * 1000003u + scans_taken);
    return scored[std::uniform_int_distribution<std::size_t>(0, scored.size() - 1)(random)];
  }
};

}  // namespace

std::unique_ptr<PlanningStrategy> MakeRandomStrategy(const NbvSettings& settings) {
  return std::make_unique<RandomStrategy>(settings);
}

}  // namespace vantage::nbv
