#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/thermal_cloud.hpp"
#include "vantage/thermal_model/thermal_shot.hpp"

namespace vantage::thermal_model {

// One shot's camera in the scanner frame: M · HeadFromScanner(pan, tilt), so a scanner point projects in one product.
struct ShotCamera {
  Eigen::Matrix<double, 3, 4> scanner_projection;
  Eigen::Vector3d centre_scanner_m;
  double focal_px = 0.0;  // the mean of fx and fy
  int width_px = 0;
  int height_px = 0;
};

ShotCamera MakeShotCamera(const CameraCalibration& calibration, const ThermalShot& shot);

// The depth of the nearest scan point over each pixel of one shot (infinity where none falls): every point is splatted
// as a disc of its footprint, so a foreground surface covers its pixels without gaps.
class DepthBuffer {
 public:
  DepthBuffer(const ShotCamera& camera, const std::vector<Eigen::Vector3d>& points_scanner,
              const ThermalCloudSettings& settings);

  float At(int u, int v) const {
    return depth_m_[static_cast<std::size_t>(v) * static_cast<std::size_t>(width_px_) + static_cast<std::size_t>(u)];
  }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  int width_px_;
  int height_px_;
  std::vector<float> depth_m_;
};

}  // namespace vantage::thermal_model
