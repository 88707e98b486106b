#include "agent/imu_leg.hpp"

#include <utility>

namespace vantage::agent {

std::vector<ImuReading> ToReadings(const std::vector<drivers::ImuSample>& samples) {
  std::vector<ImuReading> readings;
  readings.reserve(samples.size());
  for (const drivers::ImuSample& sample : samples) {
    readings.push_back({sample.time_s, sample.angular_velocity_rad_s, sample.linear_acceleration_m_s2});
  }
  return readings;
}

void ImuLeg::Start(const Eigen::Isometry3d& imu_pose_odom) {
  at_rest_ = ToReadings(imu_.ReadAvailable());
  start_ = imu_pose_odom;
}

std::optional<Eigen::Isometry3d> ImuLeg::Finish() {
  const std::vector<ImuReading> leg = ToReadings(imu_.ReadAvailable());
  const std::optional<Eigen::Isometry3d> start = std::exchange(start_, std::nullopt);
  if (!start || at_rest_.size() < 2 || leg.empty()) return std::nullopt;
  if (at_rest_.back().time_s - at_rest_.front().time_s < settings_.min_rest_s) return std::nullopt;
  const ImuBias bias = EstimateBiasAtRest(at_rest_, start->linear());
  return IntegrateLeg(leg, *start, bias);
}

}  // namespace vantage::agent
