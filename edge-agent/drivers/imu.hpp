#pragma once

#include <vector>

#include <Eigen/Core>

namespace vantage::drivers {

// One reading in the IMU's frame: the gyro's angular rate and the accelerometer's specific force (acceleration less
// gravity, so it reads +9.81 m/s² upward at rest).
struct ImuSample {
  double time_s = 0.0;
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration_m_s2 = Eigen::Vector3d::Zero();  // specific force
};

// An inertial measurement unit sampling at a fixed rate.
class Imu {
 public:
  virtual ~Imu() = default;
  // The next sample (on hardware: waits for it).
  virtual ImuSample Read() = 0;
  // Every sample not read yet up to and including time_s (the mission clock).
  virtual std::vector<ImuSample> ReadUntil(double time_s) = 0;
  // Every sample the unit has produced and not read yet.
  virtual std::vector<ImuSample> ReadAvailable() = 0;
  virtual double rate_hz() const = 0;
};

}  // namespace vantage::drivers
