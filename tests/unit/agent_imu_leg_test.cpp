// The robot's IMU over a leg between two scans, as the agent reports it with the scan: biases from the standing
// time of the previous scan, then the drive integrated. Against the simulator's true motion and its odometry.

#include <numbers>

#include <gtest/gtest.h>

#include "agent/imu_leg.hpp"
#include "sim/base/sim_base.hpp"
#include "sim/sensors/sim_imu.hpp"
#include "sim/worlds/building.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::agent {
namespace {

sim::World EmptyRoom() {
  sim::BuildingBuilder builder("empty", 1, sim::BuildingSettings{});
  builder.AddRoom({0, 0, 14, 5});
  builder.SetStart({1.5, 2.5, 0.0});
  return builder.Build();
}

struct Leg {
  Eigen::Isometry3d truth, odometry;
  std::optional<Eigen::Isometry3d> imu;
};

Leg DriveOneLeg(double rest_s, std::uint64_t seed) {
  const sim::World world = EmptyRoom();
  sim::SimBase base(world, world.default_start, seed);
  sim::SimImu imu(base, seed + 100);
  ImuLeg leg(imu);
  base.StandStill(rest_s);  // the previous scan
  const Eigen::Isometry3d true_start = base.TruePose(), odometry_start = base.OdometryPose();
  leg.Start(odometry_start);
  EXPECT_TRUE(base.Drive({{3.0, 0.0, 0.0}, {3.0, 1.2, std::numbers::pi / 2}}).reached);
  Leg out;
  out.imu = leg.Finish();
  out.truth = true_start.inverse() * base.TruePose();
  out.odometry = odometry_start.inverse() * base.OdometryPose();
  return out;
}

TEST(ImuLeg, MeasuresTheLegFarCloserThanTheOdometry) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Leg leg = DriveOneLeg(60.0, seed);  // a TLS scan takes minutes; one is plenty for the biases
    ASSERT_TRUE(leg.imu.has_value());
    const double imu_m = TranslationDistance(*leg.imu, leg.truth), imu_deg = RotationAngleDeg(*leg.imu, leg.truth);
    const double odometry_m = TranslationDistance(leg.odometry, leg.truth);
    const double odometry_deg = RotationAngleDeg(leg.odometry, leg.truth);
    std::printf("seed %llu: IMU %.1f mm %.3f deg, odometry %.1f mm %.3f deg\n", static_cast<unsigned long long>(seed),
                imu_m * 1000, imu_deg, odometry_m * 1000, odometry_deg);
    // White noise alone leaves a few centimetres after a leg of ~15 s; the gyro keeps the heading to hundredths.
    EXPECT_LT(imu_m, 0.10);
    EXPECT_LT(imu_deg, 0.1);
    EXPECT_LT(imu_m, odometry_m);
    EXPECT_LT(imu_deg, odometry_deg);
  }
}

TEST(ImuLeg, ReportsNothingWithoutARestToTakeTheBiasesFrom) {
  EXPECT_FALSE(DriveOneLeg(0.5, 1).imu.has_value());
  const sim::World world = EmptyRoom();
  sim::SimBase base(world, world.default_start, 1);
  sim::SimImu imu(base, 7);
  ImuLeg leg(imu);
  base.StandStill(10.0);
  EXPECT_FALSE(leg.Finish().has_value());  // no Start: no leg
}

}  // namespace
}  // namespace vantage::agent
