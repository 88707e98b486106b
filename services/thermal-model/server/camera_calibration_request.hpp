#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/thermal_model/calibration.hpp"
#include "vantage/thermal_model/target_detection.hpp"
#include "vantage/thermal_model/thermal_shot.hpp"
#include "vantage/v1/thermal_model.pb.h"

namespace vantage::thermal_model {

// The camera as designed when a request names none: the simulated FLIR A65 (its fields of view over a 640 × 512
// sensor, the mount 12 cm beside and 10 cm above the scanner centre, looking along the head's x axis).
struct NominalCameraDefaults {
  int width_px = 640;
  int height_px = 512;
  double horizontal_fov_deg = 45.0;
  double vertical_fov_deg = 37.0;
  Eigen::Vector3d mount_offset_m = Eigen::Vector3d(0.0, -0.12, 0.10);

  NominalCamera Camera() const;
};

NominalCamera FromProto(const v1::NominalCamera& nominal);

// What a calibration scan gave: the calibration, or the reason it cannot give one, with what was found on the way.
struct CalibrationOutcome {
  std::optional<CameraCalibration> calibration;
  std::string reason;  // set when there is no calibration
  std::size_t scan_targets = 0;
  std::size_t correspondences = 0;
};

// MoPATD 58.3.1: the scan's saturated reflective discs, each shot's cold blobs, paired through the nominal camera,
// then Eq. 58.2–58.3 over the pairs of every shot. A degenerate layout (too few targets, coplanar, collinear) is an
// outcome with its reason, not an exception; `flat_target`, when given, estimates the vignetting model.
CalibrationOutcome CalibrateFromScan(const PointCloud& scan, const std::vector<ThermalShot>& shots,
                                     const NominalCamera& nominal, const std::optional<ThermalShot>& flat_target,
                                     const CalibrationSettings& settings = {});

}  // namespace vantage::thermal_model
