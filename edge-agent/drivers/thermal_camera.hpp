#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

namespace vantage::drivers {

// Pinhole intrinsics in pixels; pixel (u, v) has its centre at (u + 0.5, v + 0.5), v grows downwards.
struct CameraIntrinsics {
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

// One radiometric image: apparent temperatures in kelvin, row-major from the top-left pixel.
struct ThermalImage {
  int width = 0;
  int height = 0;
  double pan_deg = 0.0;         // of the scanner head about its vertical axis when the shot was taken
  double tilt_deg = 0.0;        // of the camera, up positive
  CameraIntrinsics intrinsics;  // nominal (the camera's data sheet); a calibration refines them
  std::vector<float> kelvin;
  // Ground truth, only a simulator knows it: the camera's optical frame (x right, y down, z along the view) in the
  // scanner frame at this pan and tilt.
  std::optional<Eigen::Isometry3d> true_pose_in_scanner;
  // When a recording says when it was taken (seconds since its scan started); unset: the agent times the sweep.
  std::optional<double> time_s;

  float At(int u, int v) const { return kelvin[static_cast<std::size_t>(v) * width + u]; }
};

// A FLIR A65-class camera on the scanner head: it turns with the head (pan) and can tilt on its bracket.
class ThermalCamera {
 public:
  virtual ~ThermalCamera() = default;
  virtual ThermalImage Shoot(double pan_deg, double tilt_deg) = 0;
  // The sweep after a scan (ShootAround below); a camera that cannot be steered, a recording, returns the shots it
  // has for the current position instead, whatever their number (none: no shot recorded there).
  virtual std::vector<ThermalImage> Sweep(int shots, double tilt_deg);
  // A shot of a flat target at one uniform temperature filling the view (MoPATD 58.3.2: the vignetting model comes
  // from it). Unset when this camera cannot take one unattended (a real camera needs a plate or a closed shutter in
  // front of the lens; a recording has none): the calibration then has no vignetting model.
  virtual std::optional<ThermalImage> ShootFlatTarget() { return std::nullopt; }
};

// MoPATD's 360° thermal sweep: m shots at pans 0, 360/m, … with the same tilt.
inline std::vector<ThermalImage> ShootAround(ThermalCamera& camera, int shots, double tilt_deg = 0.0) {
  std::vector<ThermalImage> images;
  for (int k = 0; k < shots; ++k) images.push_back(camera.Shoot(360.0 * k / shots, tilt_deg));
  return images;
}

inline std::vector<ThermalImage> ThermalCamera::Sweep(int shots, double tilt_deg) {
  return ShootAround(*this, shots, tilt_deg);
}

}  // namespace vantage::drivers
