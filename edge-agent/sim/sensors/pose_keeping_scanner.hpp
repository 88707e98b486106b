#pragma once

#include <Eigen/Geometry>

#include "drivers/scanner.hpp"

namespace vantage::sim {

// A scanner that remembers the true pose of its last scan, so the thermal sweep after it is rendered from the same
// scanner pose (the head turns in place; the simulated camera is given LastPoseWorld).
class PoseKeepingScanner : public drivers::Scanner {
 public:
  explicit PoseKeepingScanner(drivers::Scanner& scanner) : scanner_(scanner) {}
  drivers::Scan Capture(const drivers::ScanSettings& settings) override {
    drivers::Scan scan = scanner_.Capture(settings);
    if (scan.true_pose_world) last_pose_world_ = *scan.true_pose_world;
    return scan;
  }
  Eigen::Isometry3d LastPoseWorld() const { return last_pose_world_; }

 private:
  drivers::Scanner& scanner_;
  Eigen::Isometry3d last_pose_world_ = Eigen::Isometry3d::Identity();
};

}  // namespace vantage::sim
