#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/geometry/scanner_defaults.hpp"

namespace vantage::drivers {

// How a terrestrial laser scanner sweeps: 360° in azimuth, a vertical fan of elevations (from the horizon).
struct ScanSettings {
  double horizontal_step_deg = 0.25;
  double vertical_step_deg = 0.25;
  double fov_min_deg = -60.0;
  double fov_max_deg = 90.0;
  double min_range_m = 0.6;
  double max_range_m = 70.0;
  double scanner_height_m = kDefaultScannerHeightM;
};

struct Scan {
  PointCloud points;        // scanner frame (x forward, z up, origin at the scanner centre), in sweep order
  double duration_s = 0.0;  // simulated time the sweep takes (reported, not slept)
  // Ground truth scanner pose in the world frame; only a simulator knows it.
  std::optional<Eigen::Isometry3d> true_pose_world;
};

class Scanner {
 public:
  virtual ~Scanner() = default;
  virtual Scan Capture(const ScanSettings& settings) = 0;
};

}  // namespace vantage::drivers
