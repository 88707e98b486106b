#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace vantage::thermal_model {

// One radiometric image of the thermal camera on the scanner head (MoPATD 58.3.2): the head was panned by pan_deg
// about the scanner's z axis and the camera tilted by tilt_deg (up positive) about the head's horizontal axis through
// the scanner centre. Apparent temperatures in kelvin, row-major from the top-left pixel; pixel (u, v) has its centre
// at (u + 0.5, v + 0.5), v grows downwards.
struct ThermalShot {
  int width_px = 0;
  int height_px = 0;
  double pan_deg = 0.0;
  double tilt_deg = 0.0;
  double time_s = 0.0;  // since the scan started
  std::vector<float> kelvin;

  float At(int u, int v) const {
    return kelvin[static_cast<std::size_t>(v) * static_cast<std::size_t>(width_px) + static_cast<std::size_t>(u)];
  }
};

// The head's rotation for a shot: maps a point of the scanner frame into the head frame at pan 0, tilt 0, the
// frame the calibration matrix M is defined in.
Eigen::Matrix3d HeadFromScanner(double pan_deg, double tilt_deg);

// The camera's radial temperature loss (MoPATD corrects it from a flat uniform target): loss_k(r) =
// Σ_i coefficients_k[i] · r^(2(i+1)), r the distance from (centre_u_px, centre_v_px) over the half-diagonal.
struct VignettingModel {
  double centre_u_px = 0.0;
  double centre_v_px = 0.0;
  double half_diagonal_px = 1.0;
  std::vector<double> coefficients_k;  // empty: no correction

  double LossK(double u_px, double v_px) const;
};

// A robot's camera calibration (MoPATD Eq. 58.2–58.3): the 3 × 4 projective matrix M taking a homogeneous point of the
// head frame at pan 0, tilt 0 (see HeadFromScanner) to homogeneous pixel coordinates, and the vignetting model.
struct CameraCalibration {
  Eigen::Matrix<double, 3, 4> projection = Eigen::Matrix<double, 3, 4>::Zero();
  double reprojection_rms_px = 0.0;
  double reprojection_max_px = 0.0;
  std::uint32_t correspondences = 0;
  int width_px = 0;
  int height_px = 0;
  VignettingModel vignetting;
};

}  // namespace vantage::thermal_model
