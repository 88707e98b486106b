#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace vantage::eval {

struct ScanPoses {
  std::uint32_t sequence = 0;
  Eigen::Isometry3d estimated_mission = Eigen::Isometry3d::Identity();  // registered scanner pose, mission frame
  Eigen::Isometry3d true_world = Eigen::Isometry3d::Identity();         // ground truth scanner pose, world frame
};

struct ScanError {
  std::uint32_t sequence = 0;
  double translation_m = 0.0;
  double rotation_deg = 0.0;
};

struct RegistrationErrors {
  Eigen::Isometry3d world_from_mission = Eigen::Isometry3d::Identity();
  std::vector<ScanError> per_scan;
  double max_translation_m = 0.0;
  double max_rotation_deg = 0.0;
};

// The mission frame is fixed by the first scan (lowest sequence): T_world_mission = T_true(1) · T_est(1)⁻¹; every
// scan's error is T_world_mission · T_est(i) against T_true(i). Empty input gives an empty result.
RegistrationErrors ComputeRegistrationErrors(std::vector<ScanPoses> scans);

}  // namespace vantage::eval
