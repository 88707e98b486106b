#include "sim/sensors/sim_imu.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/sensors/keyed_noise.hpp"

namespace vantage::sim {

SimImu::SimImu(std::function<PlanarMotion(double time_s)> true_motion, std::uint64_t seed, SimImuSettings settings)
    : true_motion_(std::move(true_motion)), settings_(settings) {
  if (settings_.rate_hz <= 0) throw std::invalid_argument("imu: the rate must be positive");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 3; ++k) {
    bias_.gyro_rad_s[k] = settings_.gyro_bias_sigma_rad_s * normal(rng);
    bias_.accel_m_s2[k] = settings_.accel_bias_sigma_m_s2 * normal(rng);
  }
  noise_key_ = rng();
}

SimImu::SimImu(const SimBase& base, std::uint64_t seed, SimImuSettings settings)
    : SimImu([&base](double time_s) { return base.true_motion().At(time_s); }, seed, settings) {
  clock_s_ = [&base] { return base.clock_s(); };
}

drivers::ImuSample SimImu::IdealAt(double time_s) const {
  const PlanarMotion motion = true_motion_(time_s);
  const double c = std::cos(motion.pose.yaw_rad), s = std::sin(motion.pose.yaw_rad);
  drivers::ImuSample sample;
  sample.time_s = time_s;
  sample.angular_velocity_rad_s = Eigen::Vector3d(0, 0, motion.velocity.z());
  // Specific force in the body frame: Rᵀ (a − g) with g pointing down.
  const double ax = motion.acceleration.x(), ay = motion.acceleration.y();
  sample.linear_acceleration_m_s2 = Eigen::Vector3d(c * ax + s * ay, -s * ax + c * ay, settings_.gravity_m_s2);
  return sample;
}

drivers::ImuSample SimImu::Read() {
  const std::uint64_t index = next_index_++;
  drivers::ImuSample sample = IdealAt(static_cast<double>(index) / settings_.rate_hz);
  const double root_rate = std::sqrt(settings_.rate_hz);
  const double gyro_sigma = settings_.gyro_noise_density_rad_s_sqrt_hz * root_rate;
  const double accel_sigma = settings_.accel_noise_density_m_s2_sqrt_hz * root_rate;
  for (int k = 0; k < 3; ++k) {
    sample.angular_velocity_rad_s[k] += bias_.gyro_rad_s[k] + gyro_sigma * StandardNormal(noise_key_, 6 * index + k);
    sample.linear_acceleration_m_s2[k] +=
        bias_.accel_m_s2[k] + accel_sigma * StandardNormal(noise_key_, 6 * index + 3 + k);
  }
  return sample;
}

std::vector<drivers::ImuSample> SimImu::ReadUntil(double time_s) {
  std::vector<drivers::ImuSample> samples;
  while (static_cast<double>(next_index_) / settings_.rate_hz <= time_s + 1e-12) samples.push_back(Read());
  return samples;
}

std::vector<drivers::ImuSample> SimImu::ReadAvailable() {
  if (!clock_s_) throw std::logic_error("imu: a unit without a base has no clock to read up to");
  return ReadUntil(clock_s_());
}

}  // namespace vantage::sim
