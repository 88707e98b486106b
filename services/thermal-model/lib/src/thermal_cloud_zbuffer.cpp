#include "thermal_cloud_zbuffer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vantage/thermal_model/calibration.hpp"

namespace vantage::thermal_model {

ShotCamera MakeShotCamera(const CameraCalibration& calibration, const ThermalShot& shot) {
  const Eigen::Matrix3d head_from_scanner = HeadFromScanner(shot.pan_deg, shot.tilt_deg);
  ShotCamera camera;
  camera.scanner_projection.leftCols<3>() = calibration.projection.leftCols<3>() * head_from_scanner;
  camera.scanner_projection.col(3) = calibration.projection.col(3);
  const CameraDecomposition decomposition = Decompose(calibration.projection);
  camera.centre_scanner_m = head_from_scanner.transpose() * decomposition.centre_in_head_m;
  camera.focal_px = 0.5 * (decomposition.intrinsics(0, 0) + decomposition.intrinsics(1, 1));
  // Depths in metres need M's third row scaled to a unit rotation row (Calibrate does so; a hand-made M may not).
  camera.scanner_projection /= calibration.projection.block<1, 3>(2, 0).norm();
  camera.width_px = shot.width_px;
  camera.height_px = shot.height_px;
  return camera;
}

DepthBuffer::DepthBuffer(const ShotCamera& camera, const std::vector<Eigen::Vector3d>& points_scanner,
                         const ThermalCloudSettings& settings)
    : width_px_(camera.width_px),
      height_px_(camera.height_px),
      depth_m_(static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px),
               std::numeric_limits<float>::infinity()) {
  const double step_rad = settings.scan_step_deg * std::numbers::pi / 180.0;
  const double footprint_scale = settings.splat_scale * camera.focal_px * step_rad;
  const double max_radius = settings.max_splat_radius_px;
  for (const Eigen::Vector3d& point : points_scanner) {
    const Eigen::Vector3d image = camera.scanner_projection * point.homogeneous();
    const double depth = image.z();
    if (depth < settings.min_depth_m || depth > settings.max_depth_m) continue;
    const double u = image.x() / depth, v = image.y() / depth;
    // The scanner's spacing at the point's range, seen from the camera's centre.
    const double radius = std::clamp(footprint_scale * point.norm() / depth, 0.5, max_radius);
    if (u + radius < 0 || v + radius < 0 || u - radius > width_px_ || v - radius > height_px_) continue;
    const int u0 = std::max(0, static_cast<int>(std::floor(u - radius)));
    const int u1 = std::min(width_px_ - 1, static_cast<int>(std::floor(u + radius)));
    const int v0 = std::max(0, static_cast<int>(std::floor(v - radius)));
    const int v1 = std::min(height_px_ - 1, static_cast<int>(std::floor(v + radius)));
    const double radius_squared = radius * radius;
    const auto depth_f = static_cast<float>(depth);
    for (int pv = v0; pv <= v1; ++pv) {
      const double dv = pv + 0.5 - v;
      float* row = depth_m_.data() + static_cast<std::size_t>(pv) * static_cast<std::size_t>(width_px_);
      for (int pu = u0; pu <= u1; ++pu) {
        const double du = pu + 0.5 - u;
        if (du * du + dv * dv > radius_squared) continue;
        row[pu] = std::min(row[pu], depth_f);
      }
    }
  }
}

}  // namespace vantage::thermal_model
