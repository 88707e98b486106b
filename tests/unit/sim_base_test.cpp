#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "sim/sim_base.hpp"
#include "vantage/common/pose.hpp"

namespace vantage::sim {
namespace {

TEST(SimBase, OdometryErrorPerLegIsTwentyToFortyCentimetres) {
  const World world = MakeTwoRooms(2);
  SimBase base(world, world.default_start, 11);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(0.5, 13.7), y(0.5, 4.5), yaw(-3.1, 3.1);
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

}  // namespace
}  // namespace vantage::sim
