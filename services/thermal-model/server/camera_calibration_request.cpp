#include "camera_calibration_request.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model_conversion.hpp"
#include "vantage/thermal_model/vignetting_estimation.hpp"

namespace vantage::thermal_model {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

NominalCamera NominalCameraDefaults::Camera() const {
  NominalCamera camera;
  camera.fx_px = 0.5 * width_px / std::tan(0.5 * horizontal_fov_deg * kDegToRad);
  camera.fy_px = 0.5 * height_px / std::tan(0.5 * vertical_fov_deg * kDegToRad);
  camera.cx_px = 0.5 * width_px;
  camera.cy_px = 0.5 * height_px;
  // The optical frame (x right, y down, z the view) looking along the head's x axis: x = -y_head, y = -z_head.
  Eigen::Matrix3d head_from_camera;
  head_from_camera.col(0) = -Eigen::Vector3d::UnitY();
  head_from_camera.col(1) = -Eigen::Vector3d::UnitZ();
  head_from_camera.col(2) = Eigen::Vector3d::UnitX();
  camera.camera_in_head = Eigen::Isometry3d::Identity();
  camera.camera_in_head.linear() = head_from_camera;
  camera.camera_in_head.translation() = mount_offset_m;
  return camera;
}

NominalCamera FromProto(const v1::NominalCamera& nominal) {
  for (const double value : {nominal.fx_px(), nominal.fy_px(), nominal.cx_px(), nominal.cy_px()}) {
    if (!std::isfinite(value)) throw std::invalid_argument("the nominal camera is not finite");
  }
  if (nominal.fx_px() <= 0 || nominal.fy_px() <= 0) {
    throw std::invalid_argument("the nominal camera's focal lengths must be positive");
  }
  NominalCamera camera;
  camera.fx_px = nominal.fx_px();
  camera.fy_px = nominal.fy_px();
  camera.cx_px = nominal.cx_px();
  camera.cy_px = nominal.cy_px();
  camera.camera_in_head = CheckedPose(nominal.camera_in_head(), "the nominal camera's mount", 10.0);
  return camera;
}

CalibrationOutcome CalibrateFromScan(const PointCloud& scan, const std::vector<ThermalShot>& shots,
                                     const NominalCamera& nominal, const std::optional<ThermalShot>& flat_target,
                                     const CalibrationSettings& settings) {
  if (shots.empty()) throw std::invalid_argument("the calibration scan has no thermal shots");
  if (!scan.has_intensity()) {
    throw std::invalid_argument("the calibration scan has no reflectance (intensity) to find the targets in");
  }
  const int width_px = shots.front().width_px;
  const int height_px = shots.front().height_px;
  for (const ThermalShot& shot : shots) {
    if (shot.width_px != width_px || shot.height_px != height_px) {
      throw std::invalid_argument(fmt::format("the shots differ in size ({} x {} and {} x {} px)", width_px, height_px,
                                              shot.width_px, shot.height_px));
    }
  }
  CalibrationOutcome outcome;
  const std::vector<ScanTarget> targets = DetectScanTargets(scan);
  outcome.scan_targets = targets.size();
  std::vector<Correspondence> correspondences;
  for (const ThermalShot& shot : shots) {
    const std::vector<Correspondence> pairs = MatchTargets(targets, DetectColdBlobs(shot), shot, nominal);
    correspondences.insert(correspondences.end(), pairs.begin(), pairs.end());
  }
  outcome.correspondences = correspondences.size();
  try {
    CameraCalibration calibration = Calibrate(correspondences, width_px, height_px, settings);
    if (flat_target) calibration.vignetting = EstimateVignetting(*flat_target);
    outcome.calibration = std::move(calibration);
  } catch (const CalibrationError& error) {
    outcome.reason = fmt::format("{} ({} targets in the scan, {} matched in {} shots)", error.what(), targets.size(),
                                 correspondences.size(), shots.size());
  }
  return outcome;
}

}  // namespace vantage::thermal_model
