#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/thermal_model/target_detection.hpp"
#include "vantage/thermal_model/thermal_shot.hpp"

namespace vantage::thermal_model {

// A layout the 3 × 4 matrix cannot be recovered from; what() names the reason ("coplanar", "collinear", "too few",
// "poorly conditioned").
class CalibrationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct CalibrationSettings {
  int min_correspondences = 6;  // 11 unknowns, two equations a pair
  // The targets' spread off their best plane (the smallest over the largest singular value of the centred points):
  // below this they are coplanar and M is not unique (MoPATD places them at different depths for that reason).
  double min_off_plane_ratio = 0.02;
  double min_off_line_ratio = 0.05;       // the middle over the largest: below, the targets lie on a line
  double max_condition_number = 1e7;      // of the normalized DLT system, its largest over its 11th singular value
  int refinement_iterations = 50;         // Levenberg–Marquardt on the reprojection error
  double refinement_tolerance_px = 1e-9;  // stops when the RMS changes less than this

  std::optional<std::string> Validate() const;
};

// MoPATD Eq. 58.2–58.3: M from the correspondences by the normalized DLT (Hartley: points and pixels centred and
// scaled to √3 and √2), refined by Levenberg–Marquardt on the 11 degrees of freedom of M against the reprojection
// error. M is scaled so its third row's rotation part has unit norm and points in front of the camera have a positive
// third coordinate (their depth in metres). Throws CalibrationError for a degenerate layout, std::invalid_argument for
// invalid settings.
CameraCalibration Calibrate(const std::vector<Correspondence>& correspondences, int width_px, int height_px,
                            const CalibrationSettings& settings = {});

// The pixel a head-frame point projects to, and its depth along the optical axis in metres (negative: behind).
struct Projected {
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();
  double depth_m = 0.0;
};
Projected Project(const Eigen::Matrix<double, 3, 4>& projection, const Eigen::Vector3d& head_m);

// M = K [R | t] taken apart (RQ decomposition): the intrinsics, the camera's orientation and its centre in the head
// frame.
struct CameraDecomposition {
  Eigen::Matrix3d intrinsics = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d camera_from_head = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre_in_head_m = Eigen::Vector3d::Zero();
};
CameraDecomposition Decompose(const Eigen::Matrix<double, 3, 4>& projection);

// The reprojection error of M over the correspondences.
struct ReprojectionError {
  double rms_px = 0.0;
  double max_px = 0.0;
};
ReprojectionError MeasureReprojection(const Eigen::Matrix<double, 3, 4>& projection,
                                      const std::vector<Correspondence>& correspondences);

}  // namespace vantage::thermal_model
