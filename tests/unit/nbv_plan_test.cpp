#include <cstdio>

#include <gtest/gtest.h>

#include "support/two_room_world.hpp"
#include "vantage/nbv/connectivity.hpp"
#include "vantage/nbv/plan_next_view.hpp"
#include "vantage/nbv/stopping.hpp"

namespace vantage::nbv {
namespace {

constexpr double kScannerHeight = 1.5;
constexpr double kMaxRange = 30.0;

void ScanAt(const testing::TwoRoomWorld& world, OccupancyMap& map, const Eigen::Vector2d& xy,
            const NbvSettings& settings) {
  const Eigen::Vector3d origin(xy.x(), xy.y(), kScannerHeight);
  map.InsertScan(world.Scan(origin, 0.5, settings.fov_min_deg, settings.fov_max_deg), origin, kMaxRange);
}

NbvSettings Structural(Strategy strategy = Strategy::kBimbot) {
  NbvSettings settings;
  settings.max_range_m = kMaxRange;
  settings.scanner_height_m = kScannerHeight;
  settings.strategy = strategy;
  settings.scan_step_deg = 0.5;  // the test world's scans
  return settings;
}

// Every point of the path, sampled every 2 cm, keeps the robot's half width off the true solids (it drives along
// the path), and every corner, where it turns, its circumscribed radius.
void ExpectCollisionFree(const testing::TwoRoomWorld& world, const NbvPlan& plan, const NbvSettings& settings) {
  for (const Eigen::Vector2d& corner : plan.path) {
    EXPECT_GE(world.ClearanceInBand(corner), settings.robot_radius_m)
        << corner.transpose() << " in " << plan.path.size();
  }
  for (std::size_t i = 1; i < plan.path.size(); ++i) {
    const Eigen::Vector2d from = plan.path[i - 1], to = plan.path[i];
    const int steps = std::max(1, static_cast<int>((to - from).norm() / 0.02));
    for (int step = 0; step <= steps; ++step) {
      const Eigen::Vector2d point = from + (to - from) * (static_cast<double>(step) / steps);
      EXPECT_TRUE(plan.grid.IsTraversable(plan.grid.CellAt(point))) << point.transpose();
      EXPECT_TRUE(testing::TwoRoomWorld::InsideBuilding(point)) << point.transpose();
      EXPECT_GE(world.ClearanceInBand(point), settings.robot_half_width_m) << point.transpose();
    }
  }
}

TEST(NbvPlan, FirstPlanFromRoomALooksThroughTheDoorIntoRoomB) {
  const testing::TwoRoomWorld world;
  const NbvSettings settings = Structural();
  OccupancyMap map;
  ScanAt(world, map, {2.0, 2.5}, settings);
  const NbvPlan plan = PlanNextView(map, {2.0, 2.5, 0.0}, settings);
  std::printf("first plan: next (%.2f, %.2f) yaw %.2f gain %u unknown %lu candidates %zu reachable %zu time %.3f s\n",
              plan.next_pose.x, plan.next_pose.y, plan.next_pose.yaw_rad, plan.gain,
              static_cast<unsigned long>(plan.unknown_voxels), plan.candidates_evaluated, plan.reachable_cells,
              plan.planning_time_s);

  ASSERT_FALSE(plan.stop) << plan.stop_reason;
  const Eigen::Vector2d next(plan.next_pose.x, plan.next_pose.y);
  EXPECT_TRUE(testing::TwoRoomWorld::InsideBuilding(next));
  EXPECT_GE(world.ClearanceInBand(next), settings.robot_radius_m);
  // Room B is what the first scan could not see: the best view is at the door or beyond it, and still overlaps
  // room A enough to be registered.
  EXPECT_GT(plan.next_pose.x, 7.0);
  EXPECT_GE(plan.gain, settings.stop_unknown_voxels);
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_LT((plan.path.front() - Eigen::Vector2d(2.0, 2.5)).norm(), 0.1);
  EXPECT_TRUE(plan.path.back().isApprox(next));
  EXPECT_GE(plan.path_length_m, (next - Eigen::Vector2d(2.0, 2.5)).norm() - 0.1);
  ExpectCollisionFree(world, plan, settings);

  ASSERT_FALSE(plan.top_candidates.empty());
  EXPECT_LE(plan.top_candidates.size(), 20u);
  for (std::size_t i = 0; i < plan.top_candidates.size(); ++i) {
    const ScoredCandidate& candidate = plan.top_candidates[i];
    EXPECT_TRUE(testing::TwoRoomWorld::InsideBuilding(candidate.xy)) << candidate.xy.transpose();
    // BIMBot as published: distinct unknown voxels decayed by the straight-line distance.
    EXPECT_NEAR(candidate.score,
                candidate.gain * std::exp(-settings.lambda_per_m * (candidate.xy - Eigen::Vector2d(2.0, 2.5)).norm()),
                1e-6 * candidate.score);
    if (i > 0) {
      EXPECT_LE(candidate.score, plan.top_candidates[i - 1].score);
    }
  }
  // No cell the robot can reach lies outside the building.
  for (std::size_t cell : ReachableCells(plan.grid, plan.grid.CellAt({2.0, 2.5}))) {
    const Eigen::Vector2d centre = plan.grid.CentreOf(plan.grid.CellOf(cell));
    EXPECT_TRUE(testing::TwoRoomWorld::InsideBuilding(centre)) << centre.transpose();
  }
}

// A goal the robot could not reach is not chosen again: the next plan goes elsewhere, outside the blocked radius.
TEST(NbvPlan, AGoalTheRobotCouldNotReachIsNotChosenAgain) {
  const testing::TwoRoomWorld world;
  for (Strategy strategy : {Strategy::kBimbot, Strategy::kVantage}) {
    NbvSettings settings = Structural(strategy);
    OccupancyMap map;
    ScanAt(world, map, {2.0, 2.5}, settings);
    const NbvPlan first = PlanNextView(map, {2.0, 2.5, 0.0}, settings);
    ASSERT_FALSE(first.stop) << first.stop_reason;
    const Eigen::Vector2d blocked(first.next_pose.x, first.next_pose.y);
    settings.blocked_targets.push_back(blocked);
    const NbvPlan second = PlanNextView(map, {2.0, 2.5, 0.0}, settings);
    ASSERT_FALSE(second.stop) << second.stop_reason;
    EXPECT_GE((Eigen::Vector2d(second.next_pose.x, second.next_pose.y) - blocked).norm(), settings.blocked_radius_m);
    for (const ScoredCandidate& candidate : second.top_candidates) {
      EXPECT_GE((candidate.xy - blocked).norm(), settings.blocked_radius_m) << candidate.xy.transpose();
    }
  }
}

TEST(NbvPlan, StopsWithAReasonOnceTheBuildingIsCovered) {
  const testing::TwoRoomWorld world;
  const NbvSettings settings = Structural();
  OccupancyMap map;
  Eigen::Vector2d position(2.0, 2.5);
  ScanAt(world, map, position, settings);
  NbvPlan plan;
  double slowest_s = 0.0;
  for (int scan = 1; scan <= 12; ++scan) {
    plan = PlanNextView(map, {position.x(), position.y(), 0.0}, settings);
    slowest_s = std::max(slowest_s, plan.planning_time_s);
    std::printf("after scan %d: stop %d (%s) next (%.2f, %.2f) gain %u unknown %lu time %.3f s\n", scan, plan.stop,
                plan.stop_reason.c_str(), plan.next_pose.x, plan.next_pose.y, plan.gain,
                static_cast<unsigned long>(plan.unknown_voxels), plan.planning_time_s);
    if (plan.stop) break;
    ExpectCollisionFree(world, plan, settings);
    position = {plan.next_pose.x, plan.next_pose.y};
    ScanAt(world, map, position, settings);
  }
  std::printf("structural 0.4 m: %zu scans, slowest plan %.3f s\n", map.scan_count(), slowest_s);
  ASSERT_TRUE(plan.stop);
  EXPECT_NE(plan.stop_reason.find("below stop_unknown_voxels"), std::string::npos) << plan.stop_reason;
  EXPECT_LE(map.scan_count(), 8u);
  // Both rooms were scanned from inside.
  EXPECT_GE(map.scan_count(), 2u);
}

TEST(NbvPlan, MepPhaseRebuildsAtTenCentimetresAndLooksUp) {
  const testing::TwoRoomWorld world;
  NbvSettings settings = Structural();
  OccupancyMap map;
  ScanAt(world, map, {2.0, 2.5}, settings);
  ScanAt(world, map, {11.0, 2.5}, settings);
  settings.resolution_m = 0.1;
  settings.fov_min_deg = 30.0;
  settings.fov_max_deg = 90.0;
  settings.candidate_spacing_m = 0.8;  // as the service's MEP defaults
  map.SetResolution(settings.resolution_m);
  const NbvPlan plan = PlanNextView(map, {11.0, 2.5, 0.0}, settings);
  std::printf("MEP 0.1 m: stop %d (%s) next (%.2f, %.2f) gain %u unknown %lu candidates %zu time %.3f s\n", plan.stop,
              plan.stop_reason.c_str(), plan.next_pose.x, plan.next_pose.y, plan.gain,
              static_cast<unsigned long>(plan.unknown_voxels), plan.candidates_evaluated, plan.planning_time_s);
  EXPECT_GT(plan.candidates_evaluated, 0u);
  if (!plan.stop) {
    EXPECT_TRUE(testing::TwoRoomWorld::InsideBuilding({plan.next_pose.x, plan.next_pose.y}));
    ExpectCollisionFree(world, plan, settings);
  }
}

TEST(NbvPlan, VantageScoresSurfaceGainByPathLengthAndRegistrability) {
  const testing::TwoRoomWorld world;
  const NbvSettings settings = Structural(Strategy::kVantage);
  OccupancyMap map;
  ScanAt(world, map, {2.0, 2.5}, settings);
  const NbvPlan plan = PlanNextView(map, {2.0, 2.5, 0.0}, settings);
  ASSERT_FALSE(plan.stop) << plan.stop_reason;
  EXPECT_GT(plan.captured_faces, 0.0);
  ExpectCollisionFree(world, plan, settings);
  // Room B is unseen: the best view looks into it, and still overlaps room A enough to be registered.
  EXPECT_GT(plan.next_pose.x, 6.0);
  EXPECT_GE(plan.top_candidates.front().expected_overlap, settings.min_expected_overlap);
  for (std::size_t i = 0; i < plan.top_candidates.size(); ++i) {
    const ScoredCandidate& candidate = plan.top_candidates[i];
    EXPECT_TRUE(testing::TwoRoomWorld::InsideBuilding(candidate.xy)) << candidate.xy.transpose();
    EXPECT_NEAR(candidate.value, candidate.surface_gain + candidate.unknown_gain, 1e-9);
    EXPECT_DOUBLE_EQ(candidate.distance_m, candidate.path_length_m);
    const double registrability =
        std::pow(std::min(1.0, candidate.expected_overlap / settings.min_expected_overlap), 4);
    EXPECT_NEAR(candidate.score,
                candidate.value * std::exp(-settings.lambda_per_m * candidate.path_length_m) * registrability,
                1e-9 * std::max(1.0, candidate.score));
  }
}

TEST(NbvPlan, VantageStopsOnceTheSurfaceIsCaptured) {
  const testing::TwoRoomWorld world;
  const NbvSettings settings = Structural(Strategy::kVantage);
  OccupancyMap map;
  Eigen::Vector2d position(2.0, 2.5);
  ScanAt(world, map, position, settings);
  NbvPlan plan;
  for (int scan = 1; scan <= 12; ++scan) {
    plan = PlanNextView(map, {position.x(), position.y(), 0.0}, settings);
    std::printf("vantage after scan %d: stop %d (%s) next (%.2f, %.2f) best %.1f / %.1f\n", scan, plan.stop,
                plan.stop_reason.c_str(), plan.next_pose.x, plan.next_pose.y, plan.best_value, plan.stop_threshold);
    if (plan.stop) break;
    ExpectCollisionFree(world, plan, settings);
    position = {plan.next_pose.x, plan.next_pose.y};
    ScanAt(world, map, position, settings);
  }
  ASSERT_TRUE(plan.stop);
  EXPECT_NE(plan.stop_reason.find("below stop_surface_fraction"), std::string::npos) << plan.stop_reason;
  EXPECT_GE(map.scan_count(), 2u);
}

// Room A scanned from its corners, room B behind the door barely seen: a view through the door opens a whole
// unexplored room. It is chosen over the small gains left in room A next to the robot, and the phase does not stop
// on the surface share (whatever its threshold) while such a view exists.
TEST(NbvPlan, VantageGoesThroughTheDoorToAnUnexploredRoom) {
  const testing::TwoRoomWorld world;
  NbvSettings settings = Structural(Strategy::kVantage);
  OccupancyMap map;
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(1.0, 4.0), Eigen::Vector2d(3.5, 0.8),
                                    Eigen::Vector2d(3.5, 4.2), Eigen::Vector2d(6.5, 0.8), Eigen::Vector2d(6.5, 4.2)})
    ScanAt(world, map, xy, settings);
  const PlanarPose robot{1.0, 1.0, 0.0};
  const NbvPlan plan = PlanNextView(map, robot, settings);
  std::printf("unexplored room: next (%.2f, %.2f) best %.1f / %.1f, unknown %.1f faces, stop %d (%s)\n",
              plan.next_pose.x, plan.next_pose.y, plan.best_value, plan.stop_threshold, plan.best_unknown_gain,
              plan.stop, plan.stop_reason.c_str());
  ASSERT_FALSE(plan.stop) << plan.stop_reason;
  EXPECT_GT(plan.next_pose.x, 6.5);  // at the door or beyond it, not in the corner the robot stands in
  const double explore_faces = settings.explore_unknown_m2 / (settings.resolution_m * settings.resolution_m);
  EXPECT_GE(plan.best_unknown_gain, explore_faces);
  ExpectCollisionFree(world, plan, settings);

  // Even a share of the captured surface that no view could add does not stop it while the room is unexplored ...
  settings.stop_surface_fraction = 1.0;
  const NbvPlan strict = PlanNextView(map, robot, settings);
  EXPECT_FALSE(strict.stop) << strict.stop_reason;
  EXPECT_GT(strict.next_pose.x, 6.5);
  // ... where without the rule it would have.
  settings.explore_unknown_m2 = 0.0;
  EXPECT_TRUE(PlanNextView(map, robot, settings).stop);
}

// The structural stop judges a view against the surface captured around it: the window sums every face of the
// columns within reach and nothing beyond, wherever the window is clipped by the grid.
TEST(NbvPlan, CapturedNearbySumsTheColumnsAroundAPoint) {
  VoxelGrid voxels;
  voxels.resolution_m = 0.5;
  voxels.min_corner = Eigen::Vector3d(-2.0, 1.0, 0.0);
  voxels.size = Eigen::Vector3i(20, 10, 3);
  voxels.states.assign(static_cast<std::size_t>(voxels.size.prod()), VoxelState::kFree);
  std::vector<float> captured(6 * voxels.states.size(), 0.0f);
  double total = 0.0;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 20; ++x)
        for (int side = 0; side < 6; ++side) {
          const float value = 0.01f * static_cast<float>((x + 2 * y + 3 * z + side) % 7);
          captured[6 * voxels.Index({x, y, z}) + static_cast<std::size_t>(side)] = value;
          total += value;
        }
  const CapturedNearby nearby(voxels, captured);
  const auto brute = [&](int x0, int y0, int x1, int y1) {  // columns [x0, x1) x [y0, y1)
    double sum = 0.0;
    for (int z = 0; z < 3; ++z)
      for (int y = std::max(y0, 0); y < std::min(y1, 10); ++y)
        for (int x = std::max(x0, 0); x < std::min(x1, 20); ++x)
          for (int side = 0; side < 6; ++side) sum += captured[6 * voxels.Index({x, y, z}) + side];
    return sum;
  };
  // Centre of column (6, 4) is (1.25, 3.25); 1 m either side covers columns 4..8 and 2..6.
  EXPECT_NEAR(nearby.Around({1.25, 3.25}, 1.0), brute(4, 2, 9, 7), 1e-6);
  EXPECT_NEAR(nearby.Around({-1.75, 1.25}, 1.0), brute(0, 0, 3, 3), 1e-6);  // clipped at the grid's corner
  EXPECT_NEAR(nearby.Around({3.0, 3.5}, 100.0), total, 1e-6);
}

TEST(NbvPlan, RandomStrategyGoesToAReachableRoofedCellAndIsSeeded) {
  const testing::TwoRoomWorld world;
  NbvSettings settings = Structural(Strategy::kRandom);
  OccupancyMap map;
  ScanAt(world, map, {2.0, 2.5}, settings);
  settings.random_seed = 7;
  const NbvPlan first = PlanNextView(map, {2.0, 2.5, 0.0}, settings);
  const NbvPlan again = PlanNextView(map, {2.0, 2.5, 0.0}, settings);
  ASSERT_FALSE(first.stop);
  EXPECT_EQ(first.next_pose.x, again.next_pose.x);
  EXPECT_EQ(first.next_pose.y, again.next_pose.y);
  EXPECT_TRUE(testing::TwoRoomWorld::InsideBuilding({first.next_pose.x, first.next_pose.y}));
  EXPECT_TRUE(first.grid.IsClear(first.grid.CellAt({first.next_pose.x, first.next_pose.y})));
  ExpectCollisionFree(world, first, settings);
}

TEST(NbvPlan, MaxScansStops) {
  const testing::TwoRoomWorld world;
  NbvSettings settings = Structural();
  settings.max_scans = 1;
  OccupancyMap map;
  ScanAt(world, map, {2.0, 2.5}, settings);
  const NbvPlan plan = PlanNextView(map, {2.0, 2.5, 0.0}, settings);
  EXPECT_TRUE(plan.stop);
  EXPECT_NE(plan.stop_reason.find("max scans"), std::string::npos);
}

}  // namespace
}  // namespace vantage::nbv
