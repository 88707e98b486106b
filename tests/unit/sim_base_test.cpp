#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "sim/base/sim_base.hpp"
#include "sim/worlds/building.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::sim {
namespace {

// An empty 14 × 5 m room, optionally with a column in the middle.
World EmptyRoom(bool with_column) {
  BuildingBuilder builder("empty", 1, BuildingSettings{});
  builder.AddRoom({0, 0, 14, 5});
  if (with_column) builder.AddColumn(7, 2.5, 0.6);
  builder.SetStart({1.5, 2.5, 0.0});
  return builder.Build();
}

SimBaseSettings NoDrift() {
  SimBaseSettings settings;
  settings.leg_error_min_m = settings.leg_error_max_m = 0.0;
  settings.leg_yaw_error_min_deg = settings.leg_yaw_error_max_deg = 0.0;
  return settings;
}

TEST(SimBase, OdometryErrorPerLegIsTwentyToFortyCentimetres) {
  const World world = EmptyRoom(false);
  SimBase base(world, world.default_start, 11);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(0.5, 13.5), y(0.5, 4.5), yaw(-3.1, 3.1);
  Footprint roomy;
  roomy.clearance_m = 0.45;  // room for the largest error, so no leg needs shrinking
  for (int leg = 0; leg < 10; ++leg) {
    // A free target in the world, commanded through the odometry as if the robot knew its true pose.
    drivers::Waypoint target;
    do {
      target = {x(rng), y(rng), yaw(rng)};
    } while (!FootprintFree(world, target.x, target.y, target.yaw_rad, roomy));
    const Eigen::Isometry3d odometry_before = base.OdometryPose(), truth_before = base.TruePose();
    const Eigen::Isometry3d command =
        odometry_before * truth_before.inverse() * PlanarPose(target.x, target.y, target.yaw_rad);
    const auto result = base.Drive({{command.translation().x(), command.translation().y(), YawOf(command)}});
    ASSERT_TRUE(result.reached);
    EXPECT_NEAR(TranslationDistance(base.OdometryPose(), command), 0.0, 1e-9);
    const Eigen::Isometry3d odometry_motion = odometry_before.inverse() * base.OdometryPose();
    const Eigen::Isometry3d true_motion = truth_before.inverse() * base.TruePose();
    EXPECT_GE(TranslationDistance(odometry_motion, true_motion), 0.20 - 1e-9);
    EXPECT_LE(TranslationDistance(odometry_motion, true_motion), 0.40 + 1e-9);
    EXPECT_GE(RotationAngleDeg(odometry_motion, true_motion), 1.0 - 1e-9);
    EXPECT_LE(RotationAngleDeg(odometry_motion, true_motion), 3.0 + 1e-9);
    const Eigen::Isometry3d truth = base.TruePose();
    EXPECT_TRUE(FootprintFree(world, truth.translation().x(), truth.translation().y(), YawOf(truth)));
  }
}

TEST(SimBase, StandingStillAddsNoError) {
  const World world = MakeTwoRooms(2);
  SimBase base(world, world.default_start, 3);
  const Eigen::Isometry3d before = base.TruePose();
  base.Drive({});
  base.Drive({{0.0, 0.0, 0.0}});
  EXPECT_NEAR(TranslationDistance(before, base.TruePose()), 0.0, 1e-12);
}

TEST(SimBase, ErrorThatWouldCollideIsShrunk) {
  const World world = MakeTwoRooms(2);
  // Start facing -x, 0.45 m from the outer wall at x = 0; drive back 0.1 m towards it: any error with a component
  // towards the wall must be shrunk to keep the footprint free.
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    SimBase base(world, {0.6, 2.5, std::numbers::pi}, seed);
    base.Drive({{0.1, 0.0, 0.0}});
    const Eigen::Isometry3d truth = base.TruePose();
    EXPECT_TRUE(FootprintFree(world, truth.translation().x(), truth.translation().y(), YawOf(truth)));
  }
}

TEST(SimBase, StopsAtAWallInsteadOfDrivingThroughIt) {
  const World world = MakeTwoRooms(2);
  SimBase base(world, world.default_start, 4, NoDrift());
  // From (1.5, 2.5) facing +x: 3 m straight back through the outer wall at x = 0.
  const auto result = base.Drive({{-3.0, 0.0, 0.0}});
  EXPECT_FALSE(result.reached);
  const Eigen::Isometry3d truth = base.TruePose();
  EXPECT_TRUE(FootprintFree(world, truth.translation().x(), truth.translation().y(), YawOf(truth)));
  // It turned to face the wall and got to within a step of touching it: half its length plus clearance from x = 0.
  EXPECT_NEAR(truth.translation().x(), 0.26 + 0.03, 0.06);
  EXPECT_NEAR(result.distance_m, 1.5 - truth.translation().x(), 1e-9);
  EXPECT_NEAR(TranslationDistance(PlanarPose(1.5, 2.5, 0.0) * base.OdometryPose(), truth), 0.0, 1e-9);
}

TEST(SimBase, DrivesAroundAnObstacleWhenThePathDoes) {
  const World world = EmptyRoom(true);
  SimBase blocked(world, world.default_start, 4, NoDrift());
  EXPECT_FALSE(blocked.Drive({{11.0, 0.0, 0.0}}).reached);  // straight through the column at x = 7
  SimBase around(world, world.default_start, 4, NoDrift());
  const auto result = around.Drive({{4.0, 1.5, 0.0}, {7.5, 1.5, 0.0}, {11.0, 0.0, 0.0}});
  EXPECT_TRUE(result.reached);
  EXPECT_NEAR(around.TruePose().translation().x(), 12.5, 1e-9);
  const double length = std::hypot(4.0, 1.5) + 3.5 + std::hypot(3.5, 1.5);
  EXPECT_NEAR(result.distance_m, length, 1e-9);
  // Driving at 0.4 m/s and turning at 30°/s: three turns of atan(1.5/4), the same back, and atan(1.5/3.5) twice.
  const double turned_deg = (2 * std::atan2(1.5, 4.0) + 2 * std::atan2(1.5, 3.5)) * 180 / M_PI;
  EXPECT_NEAR(result.duration_s, length / 0.4 + turned_deg / 30.0, 1e-6);
}

TEST(SimBase, DriftGrowsAlongThePath) {
  const World world = EmptyRoom(false);
  SimBase base(world, world.default_start, 8);
  base.Drive({{10.0, 0.0, 0.0}});
  const double full = TranslationDistance(base.TruePose(), PlanarPose(11.5, 2.5, 0.0));
  EXPECT_GE(full, 0.2 - 1e-9);
  EXPECT_LE(full, 0.4 + 1e-9);
}

}  // namespace
}  // namespace vantage::sim
