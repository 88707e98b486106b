// The one place strategies are registered: a new strategy is its own file defining its factory, plus one line in
// kStrategies (and its value in Strategy and in the proto's PlannerStrategy).

#include <array>

#include "vantage/nbv/strategy.hpp"

namespace vantage::nbv {

std::unique_ptr<PlanningStrategy> MakeVantageStrategy(const NbvSettings& settings);
std::unique_ptr<PlanningStrategy> MakeBimbotStrategy(const NbvSettings& settings);
std::unique_ptr<PlanningStrategy> MakeRandomStrategy(const NbvSettings& settings);
std::unique_ptr<PlanningStrategy> MakeNbtsStrategy(const NbvSettings& settings);

namespace {

struct RegisteredStrategy {
  Strategy strategy;
  std::string_view name;
  std::unique_ptr<PlanningStrategy> (*make)(const NbvSettings&);
  bool mep_phase;
};

// The first is the default.
constexpr std::array kStrategies = {
    RegisteredStrategy{Strategy::kVantage, "vantage", &MakeVantageStrategy, true},
    RegisteredStrategy{Strategy::kBimbot, "bimbot", &MakeBimbotStrategy, true},
    RegisteredStrategy{Strategy::kRandom, "random", &MakeRandomStrategy, true},
    RegisteredStrategy{Strategy::kNbts, "nbts", &MakeNbtsStrategy, false},
};

const RegisteredStrategy& Registered(Strategy strategy) {
  for (const RegisteredStrategy& registered : kStrategies)
    if (registered.strategy == strategy) return registered;
  return kStrategies.front();
}

}  // namespace

void PlanningStrategy::Prepare(const VoxelGrid&, const std::vector<ScanViewpoint>&, NbvPlan&) {}

void PlanningStrategy::Locate(const ScoringContext&, NbvPlan&) {}

bool PlanningStrategy::Admits(const Eigen::Vector2d&) const { return true; }

bool PlanningStrategy::RefinesBestCandidates() const { return true; }

const ScoredCandidate& PlanningStrategy::Choose(const std::vector<ScoredCandidate>& scored, const NbvPlan&,
                                                std::size_t) const {
  return scored.front();
}

std::optional<Strategy> ParseStrategy(std::string_view name) {
  if (name.empty()) return kStrategies.front().strategy;
  for (const RegisteredStrategy& registered : kStrategies)
    if (registered.name == name) return registered.strategy;
  return std::nullopt;
}

std::string_view StrategyName(Strategy strategy) { return Registered(strategy).name; }

std::string KnownStrategyNames() {
  std::string names;
  for (const RegisteredStrategy& registered : kStrategies) {
    if (!names.empty()) names += ", ";
    names += registered.name;
  }
  return names;
}

bool PlansMepPhase(Strategy strategy) { return Registered(strategy).mep_phase; }

std::unique_ptr<PlanningStrategy> MakeStrategy(const NbvSettings& settings) {
  return Registered(settings.strategy).make(settings);
}

}  // namespace vantage::nbv
