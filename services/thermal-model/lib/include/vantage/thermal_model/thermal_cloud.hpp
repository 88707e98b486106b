#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/thermal_shot.hpp"

namespace vantage::thermal_model {

struct ThermalCloudSettings {
  // The scan's angular step: a point stands for a patch this wide seen from the scanner, which the z-buffer splats over
  // the pixels it covers in each shot (the camera sits close to the scanner, so about f · step pixels).
  double scan_step_deg = 0.25;
  double splat_scale = 0.75;  // of that footprint's width, as the splat's radius (≥ 0.71 closes the gaps of a grid)
  int max_splat_radius_px = 8;
  // A point is hidden when the z-buffer at its pixel is nearer than its depth by more than this plus a share of it.
  double occlusion_margin_m = 0.05;
  double occlusion_margin_fraction = 0.02;
  // Points with a depth edge (a z-buffer pixel off their depth by more than the margin) within a splat radius + 1 px of
  // their pixel get nothing from that shot: the splats overhang a foreground's true edge, so those pixels may mix two
  // surfaces.
  bool skip_depth_edges = true;
  double min_depth_m = 0.3;
  double max_depth_m = 60.0;
  double max_viewing_angle_deg = 80.0;  // between the ray from the camera and the surface normal
  int image_border_px = 1;
  bool correct_vignetting = true;
  // Normals for the viewing angle when none are given: PCA of the points in cubes of this size.
  double normal_voxel_m = 0.15;
  // A shot's weight for a point: cos(viewing angle) / (1 + (depth / reference)²).
  double reference_distance_m = 5.0;

  std::optional<std::string> Validate() const;
};

// Per point (in the input order): the fused temperature in °C (NaN: no shot sees it) and the summed weight of the
// shots that did (0 where none), a viewing quality.
struct PointTemperatures {
  std::vector<float> celsius;
  std::vector<float> weight;
  std::size_t with_temperature = 0;
};

// MoPATD 58.3.2, the 360° thermal point cloud: each scanner-frame point is projected into every shot through
// M · HeadFromScanner(pan, tilt); a z-buffer of the scan splatted into each shot's image keeps the points the camera
// cannot see from its own centre (it sits ~12 cm off the scanner's) from taking an occluder's temperature; pixels are
// vignetting-corrected; shots seeing a point are fused by viewing angle and distance. `normals` (unit, scanner frame,
// one per point) may be empty: they are then estimated locally. Throws std::invalid_argument on invalid settings, a
// shot whose size differs from the calibration's, or normals of the wrong count.
PointTemperatures TemperaturesOfScan(const std::vector<Eigen::Vector3d>& points_scanner,
                                     const std::vector<ThermalShot>& shots, const CameraCalibration& calibration,
                                     const ThermalCloudSettings& settings = {},
                                     const std::vector<Eigen::Vector3f>& normals = {});

}  // namespace vantage::thermal_model
