// The planner strategies behind one interface, each judged alone: no planning run, no process, no database.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/two_room_world.hpp"
#include "vantage/nbv/strategy.hpp"

namespace vantage::nbv {
namespace {

ScoredCandidate Candidate(double x, double value, double unknown_gain = 0.0) {
  ScoredCandidate candidate;
  candidate.xy = {x, 0.0};
  candidate.value = value;
  candidate.score = value;
  candidate.unknown_gain = unknown_gain;
  return candidate;
}

NbvSettings With(Strategy strategy) {
  NbvSettings settings;
  settings.strategy = strategy;
  return settings;
}

TEST(StrategyRegistry, NamesEveryStrategyOnceAndTheEmptyNameIsTheDefault) {
  EXPECT_EQ(KnownStrategyNames(), "vantage, bimbot, random, nbts");
  for (Strategy strategy : {Strategy::kVantage, Strategy::kBimbot, Strategy::kRandom, Strategy::kNbts}) {
    EXPECT_EQ(ParseStrategy(StrategyName(strategy)), strategy);
    const NbvSettings settings = With(strategy);
    EXPECT_NE(MakeStrategy(settings), nullptr);
  }
  EXPECT_EQ(ParseStrategy(""), Strategy::kVantage);
  EXPECT_EQ(ParseStrategy("greedy"), std::nullopt);
}

TEST(BimbotStrategy, StopsWhenTheBestViewResolvesFewerThanStopUnknownVoxels) {
  const NbvSettings settings = With(Strategy::kBimbot);
  const std::unique_ptr<PlanningStrategy> bimbot = MakeStrategy(settings);
  const std::vector<ScoredCandidate> scored = {Candidate(1.0, 12.0)};
  NbvPlan plan;
  plan.gain = 12;
  EXPECT_EQ(bimbot->StopReason(scored, plan),
            "the best view would resolve 12 unknown voxels of 0.40 m, below stop_unknown_voxels (20 voxels)");
  EXPECT_EQ(plan.best_value, 12.0);
  EXPECT_EQ(plan.stop_threshold, 20.0);
  plan.gain = 20;
  EXPECT_EQ(bimbot->StopReason(scored, plan), std::nullopt);
  EXPECT_TRUE(bimbot->RefinesBestCandidates());
  EXPECT_EQ(bimbot->Choose({Candidate(1.0, 30.0), Candidate(2.0, 20.0)}, plan, 3).xy.x(), 1.0);
}

TEST(VantageStrategy, StopsWhenTheBestViewAddsLessThanItsShareOfTheCapturedSurface) {
  NbvSettings settings = With(Strategy::kVantage);
  settings.explore_unknown_m2 = 0.0;
  const std::unique_ptr<PlanningStrategy> vantage = MakeStrategy(settings);
  NbvPlan plan;
  plan.captured_faces = 1000.0;  // 160 m² of 0.4 m faces; 1.5 % of it is 15 faces, 2.4 m²
  EXPECT_EQ(vantage->StopReason({Candidate(1.0, 10.0), Candidate(2.0, 4.0)}, plan),
            "the best view adds 1.6 m² of surface, below stop_surface_fraction 1.5 % of the 160 m² captured so far "
            "(2.4 m²)");
  EXPECT_EQ(plan.best_value, 10.0);
  EXPECT_DOUBLE_EQ(plan.stop_threshold, 15.0);
  EXPECT_EQ(vantage->StopReason({Candidate(1.0, 16.0)}, plan), std::nullopt);
}

TEST(VantageStrategy, GoesOnToTheViewThatOpensUnexploredSpace) {
  const NbvSettings settings = With(Strategy::kVantage);  // explore_unknown_m2 8: 50 faces of 0.4 m
  const std::unique_ptr<PlanningStrategy> vantage = MakeStrategy(settings);
  const std::vector<ScoredCandidate> scored = {Candidate(1.0, 10.0, 0.0), Candidate(2.0, 9.0, 60.0)};
  NbvPlan plan;
  plan.captured_faces = 1000.0;
  plan.best_unknown_gain = 60.0;
  EXPECT_EQ(vantage->StopReason(scored, plan), std::nullopt) << "below the share, but a room is still unexplored";
  EXPECT_EQ(vantage->Choose(scored, plan, 1).xy.x(), 2.0);
  plan.best_unknown_gain = 40.0;
  EXPECT_NE(vantage->StopReason(scored, plan), std::nullopt);
  EXPECT_EQ(vantage->Choose(scored, plan, 1).xy.x(), 1.0);
}

TEST(VantageStrategy, AdmitsNoCandidateWhereAScanWasTaken) {
  const testing::TwoRoomWorld world;
  OccupancyMap map;
  const Eigen::Vector3d origin(2.0, 2.5, 1.4);
  map.InsertScan(world.Scan(origin, 1.0, -60.0, 90.0), origin, 30.0);
  const VoxelGrid voxels = map.Snapshot(map.ComputeRegionOfInterest());
  const NbvSettings settings = With(Strategy::kVantage);
  const std::unique_ptr<PlanningStrategy> vantage = MakeStrategy(settings);
  NbvPlan plan;
  vantage->Prepare(voxels, map.Viewpoints(), plan);
  EXPECT_GT(plan.captured_faces, 0.0);
  EXPECT_FALSE(vantage->Admits({2.2, 2.5}));  // within revisit_radius_m (0.5 m) of the scan
  EXPECT_TRUE(vantage->Admits({3.0, 2.5}));
  const NbvSettings bimbot_settings = With(Strategy::kBimbot);
  EXPECT_TRUE(MakeStrategy(bimbot_settings)->Admits({2.2, 2.5})) << "BIMBot may scan where it scanned";
}

TEST(RandomStrategy, PicksBySeedAndScanCountAndDoesNotRefine) {
  NbvSettings settings = With(Strategy::kRandom);
  settings.random_seed = 7;
  const std::unique_ptr<PlanningStrategy> random = MakeStrategy(settings);
  EXPECT_FALSE(random->RefinesBestCandidates());
  std::vector<ScoredCandidate> scored;
  for (int i = 0; i < 50; ++i) scored.push_back(Candidate(i, 50.0 - i));
  const NbvPlan plan;
  const double first = random->Choose(scored, plan, 3).xy.x();
  EXPECT_EQ(random->Choose(scored, plan, 3).xy.x(), first);
  bool differs = false;
  for (std::size_t scans = 4; scans < 10; ++scans)
    differs = differs || random->Choose(scored, plan, scans).xy.x() != first;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace vantage::nbv
