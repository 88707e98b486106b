// Short simulated missions: every planned scan pose must be reachable for the base's footprint and every planned
// path collision-free against the ground truth (sim::FootprintFree), and no candidate may lie outside the building.
// two_rooms for every strategy; lab (furniture: chairs, tables, shelves) for bimbot and vantage, where a 2D cell
// counted free from one seen-free voxel layer once put the goal beside an unseen chair and a shelf.

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "support/sim_mission.hpp"

namespace vantage::nbv {
namespace {

void ExpectReachableAndCollisionFree(Strategy strategy, const std::string& world_name = "two_rooms",
                                     std::uint32_t max_scans = 5) {
  const sim::World world = sim::MakeWorld(world_name, 3);
  const sim::RayCaster caster(world.mesh);
  testing::SimMissionSettings settings;
  settings.planner.common.strategy = strategy;
  settings.planner.mep_phase = false;  // the 0.4 m phase is what the robot drives by; keeps the test fast
  settings.scan.horizontal_step_deg = settings.scan.vertical_step_deg = 0.5;
  settings.scanner_seed = 3;
  settings.max_scans = max_scans;
  const sim::Footprint footprint;  // 0.52 x 0.365 m + 3 cm
  int plans = 0;
  testing::RunSimMission(world, caster, settings, [&](testing::SimStep& step) {
    const NbvPlan& plan = step.plan.plan;
    for (const ScoredCandidate& candidate : plan.top_candidates) {
      EXPECT_TRUE(sim::IsFreeInterior(world, candidate.xy.x(), candidate.xy.y())) << candidate.xy.transpose();
    }
    if (plan.stop) return;
    ++plans;
    // The scan pose: the base may stand there at any heading (it turns on the spot to leave).
    for (int k = 0; k < 8; ++k) {
      EXPECT_TRUE(sim::FootprintFree(world, plan.next_pose.x, plan.next_pose.y, k * std::numbers::pi / 4, footprint))
          << "scan " << step.scan << " pose " << plan.next_pose.x << ", " << plan.next_pose.y;
    }
    // Along each leg at its heading, and at every corner through the turn from one heading to the next.
    for (const testing::PathSample& sample : testing::SamplePath(plan.path, 0.02)) {
      EXPECT_TRUE(sim::FootprintFree(world, sample.xy.x(), sample.xy.y(), sample.yaw_rad, footprint))
          << "scan " << step.scan << " path point " << sample.xy.transpose();
    }
    for (std::size_t i = 1; i + 1 < plan.path.size(); ++i) {
      const Eigen::Vector2d in = plan.path[i] - plan.path[i - 1], out = plan.path[i + 1] - plan.path[i];
      const double from = std::atan2(in.y(), in.x());
      const double turn = std::remainder(std::atan2(out.y(), out.x()) - from, 2 * std::numbers::pi);
      for (int k = 0; k <= 8; ++k) {
        EXPECT_TRUE(sim::FootprintFree(world, plan.path[i].x(), plan.path[i].y(), from + turn * k / 8, footprint))
            << "scan " << step.scan << " corner " << plan.path[i].transpose();
      }
    }
  });
  EXPECT_GE(plans, 1);
}

TEST(NbvSimMission, VantagePosesAreReachableAndPathsCollisionFree) {
  ExpectReachableAndCollisionFree(Strategy::kVantage);
}
TEST(NbvSimMission, BimbotPosesAreReachableAndPathsCollisionFree) {
  ExpectReachableAndCollisionFree(Strategy::kBimbot);
}
TEST(NbvSimMission, RandomPosesAreReachableAndPathsCollisionFree) {
  ExpectReachableAndCollisionFree(Strategy::kRandom);
}
TEST(NbvSimMission, LabBimbotPosesAreReachableAndPathsCollisionFree) {
  ExpectReachableAndCollisionFree(Strategy::kBimbot, "lab", 2);
}
TEST(NbvSimMission, LabVantagePosesAreReachableAndPathsCollisionFree) {
  ExpectReachableAndCollisionFree(Strategy::kVantage, "lab", 2);
}

}  // namespace
}  // namespace vantage::nbv
