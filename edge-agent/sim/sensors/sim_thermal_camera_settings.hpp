#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "vantage/geometry/settings_check.hpp"

namespace vantage::sim {

// A FLIR A65 (MoPATD's camera) on the scanner head.
struct SimThermalCameraSettings {
  int width_px = 640;
  int height_px = 512;
  double horizontal_fov_deg = 45.0;
  double vertical_fov_deg = 37.0;
  double noise_sigma_k = 0.4;
  // The radial temperature loss MoPATD corrects for: zero at the image centre, growing with the squared distance
  // from it to this much at the corners.
  double vignetting_corner_loss_k = 1.5;
  // The mount, in the head frame at pan 0 (the scanner frame: x forward, z up, origin at the scanner centre): where
  // the camera sits, and its small mounting error (roll, pitch, yaw about x, y, z) from looking straight along x.
  Eigen::Vector3d mount_offset_m = Eigen::Vector3d(0.0, -0.12, 0.10);
  Eigen::Vector3d mount_error_rpy_deg = Eigen::Vector3d(0.3, -0.4, 0.5);
  double max_range_m = 100.0;
  double no_return_k = 250.0;  // what a pixel reads where no surface is (an open mesh)
};

// Empty when every field is within its range; else the first that is not, with its range and unit. Header-only, so
// the agent's settings check it without linking the simulator.
inline std::optional<std::string> Validate(const SimThermalCameraSettings& settings) {
  SettingsCheck check;
  check.Count("width_px", static_cast<std::uint64_t>(std::max(settings.width_px, 0)), 8, 4096, "px")
      .Count("height_px", static_cast<std::uint64_t>(std::max(settings.height_px, 0)), 8, 4096, "px")
      .Above("horizontal_fov_deg", settings.horizontal_fov_deg, 1.0, 170.0, "deg")
      .Above("vertical_fov_deg", settings.vertical_fov_deg, 1.0, 170.0, "deg")
      .Range("noise_sigma_k", settings.noise_sigma_k, 0.0, 10.0, "K")
      .Range("vignetting_corner_loss_k", settings.vignetting_corner_loss_k, -20.0, 20.0, "K")
      .Above("max_range_m", settings.max_range_m, 0.0, 1000.0, "m")
      .Range("no_return_k", settings.no_return_k, 0.0, 600.0, "K");
  for (int axis = 0; axis < 3; ++axis) {
    check.Range("mount_offset_m", settings.mount_offset_m[axis], -1.0, 1.0, "m")
        .Range("mount_error_rpy_deg", settings.mount_error_rpy_deg[axis], -10.0, 10.0, "deg");
  }
  return check.error();
}

}  // namespace vantage::sim
