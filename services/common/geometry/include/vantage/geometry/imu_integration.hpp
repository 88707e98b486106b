#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vantage {

// One IMU reading in the scanner frame (the IMU is taken to sit at the scanner's origin, axes aligned): the gyro's
// angular rate and the accelerometer's specific force (it reads +g upward at rest).
struct ImuReading {
  double time_s = 0.0;
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_m_s2 = Eigen::Vector3d::Zero();
};

struct ImuBias {
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();
};

struct ImuIntegrationSettings {
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);  // mission frame, floor on z = 0
  // The robot stands still for each scan, so the velocity is zero at both ends of a leg. Removing the velocity the
  // integration ends with, spread linearly over the leg, cancels a constant acceleration error (the residual bias
  // seen in the mission frame) to first order — without it 0.01 m/s² of bias is 0.5 m after 10 s.
  bool zero_velocity_at_ends = true;
};

// The robot stands still while it scans (minutes for a TLS): the mean gyro rate is its bias; the mean specific force
// less gravity, seen at the scanner's registered orientation, is the accelerometer's.
ImuBias EstimateBiasAtRest(const std::vector<ImuReading>& at_rest, const Eigen::Matrix3d& scanner_rotation,
                           const ImuIntegrationSettings& settings = {});

// The wall-climbing paper's Euler integration of the IMU state (position, velocity, orientation) over a leg, from the
// scanner pose `start` (mission frame, at rest) with `bias` removed. Returns the motion T_start⁻¹ · T_end in the
// frame of `start`: the initial guess of the next registration.
Eigen::Isometry3d IntegrateLeg(const std::vector<ImuReading>& leg, const Eigen::Isometry3d& start, const ImuBias& bias,
                               const ImuIntegrationSettings& settings = {});

}  // namespace vantage
