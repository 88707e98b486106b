#pragma once

#include <Eigen/Core>

namespace vantage::drivers {

struct ImuSample {
  double time_s = 0.0;
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration_m_s2 = Eigen::Vector3d::Zero();
};

// An inertial measurement unit (interface only: the simulator does not provide one yet).
class Imu {
 public:
  virtual ~Imu() = default;
  virtual ImuSample Read() = 0;
};

}  // namespace vantage::drivers
