#pragma once

#include <cstdint>
#include <functional>
#include <random>

#include "drivers/imu.hpp"
#include "sim/base/motion.hpp"
#include "sim/base/sim_base.hpp"

namespace vantage::sim {

// A MEMS IMU like the wall-climbing paper's LPMS: a constant bias per axis drawn from the seed at power-on, white
// noise given as a density (per √Hz, so the per-sample sigma grows with √rate).
struct SimImuSettings {
  double rate_hz = 200.0;
  double gyro_bias_sigma_rad_s = 0.002;  // ≈ 0.1 °/s turn-on bias
  double gyro_noise_density_rad_s_sqrt_hz = 1e-4;
  double accel_bias_sigma_m_s2 = 0.02;
  double accel_noise_density_m_s2_sqrt_hz = 1e-3;  // ≈ 100 µg/√Hz
  double gravity_m_s2 = 9.81;
};

struct ImuBiasTruth {
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();
};

// The IMU on a planar base, at its origin with its axes (x forward, z up): samples the base's true motion at times
// k / rate. A vertical lever arm changes nothing for planar motion, so it reads the same on the scanner mast.
class SimImu : public drivers::Imu {
 public:
  SimImu(std::function<PlanarMotion(double time_s)> true_motion, std::uint64_t seed, SimImuSettings settings = {});
  // Riding on `base` (which must outlive it): its true motion, and its clock for ReadAvailable.
  SimImu(const SimBase& base, std::uint64_t seed, SimImuSettings settings = {});

  drivers::ImuSample Read() override;
  std::vector<drivers::ImuSample> ReadUntil(double time_s) override;
  // Up to the base's clock; std::logic_error for a unit built from a bare motion function (it has no clock).
  std::vector<drivers::ImuSample> ReadAvailable() override;
  double rate_hz() const override { return settings_.rate_hz; }

  // Ground truth the evaluator may use: the bias this unit powered on with.
  const ImuBiasTruth& true_bias() const { return bias_; }
  // The noise-free reading of the true motion at a time.
  drivers::ImuSample IdealAt(double time_s) const;

 private:
  std::function<PlanarMotion(double)> true_motion_;
  std::function<double()> clock_s_;
  SimImuSettings settings_;
  ImuBiasTruth bias_;
  std::uint64_t noise_key_ = 0;
  std::uint64_t next_index_ = 0;
};

}  // namespace vantage::sim
