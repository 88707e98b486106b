#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "drivers/imu.hpp"
#include "vantage/geometry/imu_integration.hpp"

namespace vantage::agent {

struct ImuLegSettings {
  // The biases come from the readings at rest before the drive (the previous scan's minutes on a TLS); fewer seconds
  // than this leave them too noisy to integrate a leg with.
  double min_rest_s = 1.0;
};

// The robot's IMU over one leg between two scans: the readings while it stood for the previous scan give the biases,
// the readings of the drive the motion (the wall-climbing paper's initial guess for NDT).
class ImuLeg {
 public:
  explicit ImuLeg(drivers::Imu& imu, ImuLegSettings settings = {}) : imu_(imu), settings_(settings) {}

  // Before the drive, at `imu_pose_odom` (level: the robot stands on the floor).
  void Start(const Eigen::Isometry3d& imu_pose_odom);
  // After the drive: the motion T_start⁻¹ · T_end in the frame of the start pose; nullopt without a Start or with too
  // short a rest before it.
  std::optional<Eigen::Isometry3d> Finish();

 private:
  drivers::Imu& imu_;
  ImuLegSettings settings_;
  std::optional<Eigen::Isometry3d> start_;
  std::vector<ImuReading> at_rest_;
};

// The driver's sample as the integration reads it (the IMU sits at the scanner's origin, axes aligned).
std::vector<ImuReading> ToReadings(const std::vector<drivers::ImuSample>& samples);

}  // namespace vantage::agent
