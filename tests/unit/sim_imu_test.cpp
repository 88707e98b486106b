#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/base/sim_base.hpp"
#include "sim/sensors/sim_imu.hpp"
#include "sim/worlds/building.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::sim {
namespace {

World EmptyRoom() {
  BuildingBuilder builder("empty", 1, BuildingSettings{});
  builder.AddRoom({0, 0, 14, 5});
  builder.SetStart({1.5, 2.5, 0.0});
  return builder.Build();
}

// The wall-climbing paper's Euler integration of the IMU state in the plane, from the true start at rest.
struct Integrated {
  Eigen::Vector2d position;
  double yaw_rad;
};
Integrated Integrate(const std::vector<drivers::ImuSample>& samples, const drivers::Waypoint& start,
                     const ImuBiasTruth& removed) {
  Integrated state{{start.x, start.y}, start.yaw_rad};
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double dt = samples[k + 1].time_s - samples[k].time_s;
    const Eigen::Vector3d force = samples[k].linear_acceleration_m_s2 - removed.accel_m_s2;
    const double c = std::cos(state.yaw_rad), s = std::sin(state.yaw_rad);
    const Eigen::Vector2d acceleration(c * force.x() - s * force.y(), s * force.x() + c * force.y());
    state.position += velocity * dt;
    velocity += acceleration * dt;
    state.yaw_rad += (samples[k].angular_velocity_rad_s.z() - removed.gyro_rad_s.z()) * dt;
  }
  return state;
}

TEST(SimImu, AtRestItReadsGravityAndItsBiasAtItsRate) {
  const World world = EmptyRoom();
  const SimBase base(world, world.default_start, 1);
  SimImu imu([&](double t) { return base.true_motion().At(t); }, 7);
  const auto samples = imu.ReadUntil(10.0);
  ASSERT_EQ(samples.size(), 2001u);
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero(), accel = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    EXPECT_DOUBLE_EQ(samples[k].time_s, static_cast<double>(k) / 200.0);
    gyro += samples[k].angular_velocity_rad_s;
    accel += samples[k].linear_acceleration_m_s2;
  }
  gyro /= static_cast<double>(samples.size());
  accel /= static_cast<double>(samples.size());
  const SimImuSettings settings;
  const double n = static_cast<double>(samples.size());
  const double gyro_sigma = settings.gyro_noise_density_rad_s_sqrt_hz * std::sqrt(200.0 / n);
  const double accel_sigma = settings.accel_noise_density_m_s2_sqrt_hz * std::sqrt(200.0 / n);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(gyro[k], imu.true_bias().gyro_rad_s[k], 4 * gyro_sigma);
    EXPECT_NEAR(accel[k], (k == 2 ? 9.81 : 0.0) + imu.true_bias().accel_m_s2[k], 4 * accel_sigma);
  }
  // The bias is drawn from the seed, of the configured size.
  EXPECT_GT(imu.true_bias().gyro_rad_s.norm(), 0.0);
  EXPECT_LT(imu.true_bias().gyro_rad_s.norm(), 5 * settings.gyro_bias_sigma_rad_s);
}

TEST(SimImu, IntegratedLegMatchesTheTrueMotionAndDriftsAsTheBiasModelSays) {
  const World world = EmptyRoom();
  SimBase base(world, world.default_start, 3);
  base.Wait(1.0);
  const auto result = base.Drive({{3.0, 0.0, 0.0}, {3.0, 1.2, std::numbers::pi / 2}});
  ASSERT_TRUE(result.reached);
  EXPECT_NEAR(base.clock_s(), 1.0 + result.duration_s, 1e-9);
  base.Wait(1.0);
  SimImu imu([&](double t) { return base.true_motion().At(t); }, 5);
  const auto samples = imu.ReadUntil(base.clock_s());
  const double duration_s = samples.back().time_s;
  const drivers::Waypoint truth = base.GetState().truth;

  // Bias removed, only the white noise is left: a few centimetres after ~12 s (σ ≈ density · T^1.5 / √3 ≈ 2.6 cm).
  const Integrated clean = Integrate(samples, world.default_start, imu.true_bias());
  EXPECT_LT((clean.position - Eigen::Vector2d(truth.x, truth.y)).norm(), 0.1);
  EXPECT_NEAR(std::remainder(clean.yaw_rad - truth.yaw_rad, 2 * std::numbers::pi), 0.0, 0.002);

  // Bias kept: the yaw drifts by the gyro bias times the time, the position by the accelerometer bias integrated
  // twice along the true heading.
  const Integrated raw = Integrate(samples, world.default_start, {});
  EXPECT_NEAR(std::remainder(raw.yaw_rad - truth.yaw_rad, 2 * std::numbers::pi),
              imu.true_bias().gyro_rad_s.z() * duration_s, 0.002);
  Eigen::Vector2d bias_velocity = Eigen::Vector2d::Zero(), bias_position = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double dt = samples[k + 1].time_s - samples[k].time_s;
    const double yaw = base.true_motion().At(samples[k].time_s).pose.yaw_rad;
    const Eigen::Vector3d& b = imu.true_bias().accel_m_s2;
    bias_position += bias_velocity * dt;
    bias_velocity +=
        Eigen::Vector2d(std::cos(yaw) * b.x() - std::sin(yaw) * b.y(), std::sin(yaw) * b.x() + std::cos(yaw) * b.y()) *
        dt;
  }
  const Eigen::Vector2d drift = raw.position - clean.position;
  ASSERT_GT(bias_position.norm(), 0.3);  // the seed's bias is large enough to see
  EXPECT_LT((drift - bias_position).norm(), 0.15 + 0.1 * bias_position.norm());
}

TEST(SimImu, TheTimelineIsSmoothAndEndsWhereTheBaseIs) {
  const World world = EmptyRoom();
  SimBase base(world, world.default_start, 3);
  base.Drive({{2.0, 0.5, 0.3}});
  const MotionTimeline& timeline = base.true_motion();
  // Velocity is the derivative of the pose, acceleration that of the velocity (central differences).
  for (double t = 0.05; t < base.clock_s(); t += 0.37) {
    constexpr double h = 1e-5;
    const PlanarMotion before = timeline.At(t - h), at = timeline.At(t), after = timeline.At(t + h);
    EXPECT_NEAR((after.pose.x - before.pose.x) / (2 * h), at.velocity.x(), 1e-4);
    EXPECT_NEAR((after.pose.yaw_rad - before.pose.yaw_rad) / (2 * h), at.velocity.z(), 1e-4);
    EXPECT_NEAR((after.velocity.y() - before.velocity.y()) / (2 * h), at.acceleration.y(), 1e-3);
  }
  const drivers::Waypoint end = timeline.At(base.clock_s() + 5).pose, truth = base.GetState().truth;
  EXPECT_NEAR(end.x, truth.x, 1e-12);
  EXPECT_NEAR(end.y, truth.y, 1e-12);
  EXPECT_NEAR(std::remainder(end.yaw_rad - truth.yaw_rad, 2 * std::numbers::pi), 0.0, 1e-12);
}

}  // namespace
}  // namespace vantage::sim
