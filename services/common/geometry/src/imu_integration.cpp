#include "vantage/geometry/imu_integration.hpp"

namespace vantage {
namespace {

Eigen::Matrix3d ExpRotation(const Eigen::Vector3d& rotation) {
  const double angle = rotation.norm();
  if (angle <= 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
}

}  // namespace

ImuBias EstimateBiasAtRest(const std::vector<ImuReading>& at_rest, const Eigen::Matrix3d& scanner_rotation,
                           const ImuIntegrationSettings& settings) {
  ImuBias bias;
  if (at_rest.empty()) return bias;
  for (const ImuReading& r : at_rest) {
    bias.gyro_rad_s += r.angular_velocity_rad_s;
    bias.accel_m_s2 += r.specific_force_m_s2;
  }
  const double n = static_cast<double>(at_rest.size());
  bias.gyro_rad_s /= n;
  // At rest the accelerometer reads the reaction to gravity, −g, in its own frame.
  bias.accel_m_s2 = bias.accel_m_s2 / n - scanner_rotation.transpose() * -settings.gravity_m_s2;
  return bias;
}

Eigen::Isometry3d IntegrateLeg(const std::vector<ImuReading>& leg, const Eigen::Isometry3d& start, const ImuBias& bias,
                               const ImuIntegrationSettings& settings) {
  Eigen::Matrix3d rotation = start.linear();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // relative to the start
  double elapsed_s = 0.0;
  for (std::size_t i = 1; i < leg.size(); ++i) {
    const double dt = leg[i].time_s - leg[i - 1].time_s;
    if (dt <= 0.0) continue;
    // Forward Euler on the previous sample, as the paper integrates.
    const ImuReading& r = leg[i - 1];
    const Eigen::Vector3d acceleration = rotation * (r.specific_force_m_s2 - bias.accel_m_s2) + settings.gravity_m_s2;
    position += velocity * dt + 0.5 * acceleration * dt * dt;
    velocity += acceleration * dt;
    rotation = rotation * ExpRotation((r.angular_velocity_rad_s - bias.gyro_rad_s) * dt);
    elapsed_s += dt;
  }
  // The true end velocity is zero, so what is left is error; growing linearly, e(t) = v_end · t / T, it added
  // ∫ e dt = v_end · T / 2 to the position.
  if (settings.zero_velocity_at_ends && elapsed_s > 0.0) position -= 0.5 * velocity * elapsed_s;
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  end.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
  end.translation() = start.translation() + position;
  return start.inverse() * end;
}

}  // namespace vantage
