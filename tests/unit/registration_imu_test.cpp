// IMU integration over a leg between two scans against the true relative motion: exact readings integrate to it, and
// biased, noisy readings do after the biases are estimated from the robot's stop for its scan.

#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "support/registration_sim_sequence.hpp"
#include "vantage/geometry/imu_integration.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::registration {
namespace {

const Eigen::Isometry3d kFrom = PlanarPose(0.8, 1.1, 0.3, 1.4);
const Eigen::Isometry3d kTo = PlanarPose(2.1, 1.9, 1.4, 1.4);  // 1.5 m and 63° away

TEST(ImuIntegration, ExactReadingsGiveTheTrueMotion) {
  testing::SimImuSettings settings;
  settings.gyro_bias_rad_s.setZero();
  settings.accel_bias_m_s2.setZero();
  settings.gyro_noise_rad_s = settings.accel_noise_m_s2 = 0.0;
  settings.rate_hz = 400.0;
  std::mt19937_64 random(1);
  const testing::SimImuLeg imu = testing::SimulateImuLeg(kFrom, kTo, settings, random);
  ImuIntegrationSettings integration;
  integration.zero_velocity_at_ends = false;  // nothing to correct: Euler's own error only
  const Eigen::Isometry3d motion = IntegrateLeg(imu.leg, kFrom, ImuBias{}, integration);
  const Eigen::Isometry3d truth = kFrom.inverse() * kTo;
  EXPECT_LE(TranslationDistance(motion, truth), 0.002);
  EXPECT_LE(RotationAngleDeg(motion, truth), 0.05);
}

// Consumer-MEMS noise (see SimImuSettings) over a 9 s leg: gyro noise tilts the integrated frame by a few 1e-4 rad,
// and gravity leaking through that tilt, integrated twice, leaves ≈ 0.1–0.2 m; heading stays within ≈ 0.2°. The IMU's
// worth is the heading, which wheel odometry loses by degrees per turn.
TEST(ImuIntegration, BiasFromTheStopAndZeroEndVelocityGiveHeadingToTenthsOfADegree) {
  const testing::SimImuSettings settings;
  const Eigen::Isometry3d truth = kFrom.inverse() * kTo;
  double worst_m = 0.0, worst_deg = 0.0, raw_m = 0.0, raw_deg = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 random(seed);
    const testing::SimImuLeg imu = testing::SimulateImuLeg(kFrom, kTo, settings, random);
    const ImuBias bias = EstimateBiasAtRest(imu.at_rest, kFrom.linear());
    EXPECT_LE((bias.gyro_rad_s - settings.gyro_bias_rad_s).norm(), 5e-4);
    EXPECT_LE((bias.accel_m_s2 - settings.accel_bias_m_s2).norm(), 5e-3);
    const Eigen::Isometry3d motion = IntegrateLeg(imu.leg, kFrom, bias);
    worst_m = std::max(worst_m, TranslationDistance(motion, truth));
    worst_deg = std::max(worst_deg, RotationAngleDeg(motion, truth));
    ImuIntegrationSettings plain;
    plain.zero_velocity_at_ends = false;
    const Eigen::Isometry3d uncorrected = IntegrateLeg(imu.leg, kFrom, ImuBias{}, plain);
    raw_m = std::max(raw_m, TranslationDistance(uncorrected, truth));
    raw_deg = std::max(raw_deg, RotationAngleDeg(uncorrected, truth));
  }
  std::printf(
      "IMU guess over a 1.5 m / 63° leg: worst of 5 %.1f mm %.3f deg (biases ignored, no zero-velocity end: %.0f mm "
      "%.2f deg)\n",
      worst_m * 1000, worst_deg, raw_m * 1000, raw_deg);
  EXPECT_LE(worst_m, 0.3);
  EXPECT_LE(worst_deg, 0.3);
  EXPECT_GT(raw_m, 3 * worst_m);  // the correction is what makes the guess usable
}

}  // namespace
}  // namespace vantage::registration
