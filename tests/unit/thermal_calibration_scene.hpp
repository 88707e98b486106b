#pragma once

// Simulated scenes for the calibration and thermal-cloud tests: a world, a scan of it and thermal shots taken from the
// same scanner pose, with the simulator's true camera as the reference.

#include <algorithm>
#include <vector>

#include <Eigen/Geometry>

#include "drivers/scanner.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/thermal_model/calibration.hpp"
#include "vantage/thermal_model/target_detection.hpp"
#include "vantage/thermal_model/thermal_shot.hpp"

namespace vantage::thermal_model::testing {

inline ThermalShot ToShot(const drivers::ThermalImage& image) {
  ThermalShot shot;
  shot.width_px = image.width;
  shot.height_px = image.height;
  shot.pan_deg = image.pan_deg;
  shot.tilt_deg = image.tilt_deg;
  shot.kelvin = image.kelvin;
  return shot;
}

// The simulator's camera as the calibration M (pan 0, tilt 0: the head frame is the scanner frame).
inline Eigen::Matrix<double, 3, 4> TrueProjection(const sim::SimThermalCameraSettings& settings) {
  const drivers::CameraIntrinsics k = sim::NominalIntrinsics(settings);
  Eigen::Matrix3d intrinsics;
  intrinsics << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1;
  const Eigen::Isometry3d camera_from_head = sim::CameraPoseInScanner(settings, 0.0, 0.0).inverse();
  Eigen::Matrix<double, 3, 4> extrinsics;
  extrinsics << camera_from_head.linear(), camera_from_head.translation();
  return intrinsics * extrinsics;
}

// The vignetting the simulator applies, as the contract's model (a loss of corner_loss · r²).
inline VignettingModel TrueVignetting(const sim::SimThermalCameraSettings& settings) {
  VignettingModel model;
  model.centre_u_px = settings.width_px / 2.0;
  model.centre_v_px = settings.height_px / 2.0;
  model.half_diagonal_px = std::hypot(model.centre_u_px, model.centre_v_px);
  model.coefficients_k = {settings.vignetting_corner_loss_k};
  return model;
}

inline CameraCalibration TrueCalibration(const sim::SimThermalCameraSettings& settings) {
  CameraCalibration calibration;
  calibration.projection = TrueProjection(settings);
  calibration.width_px = settings.width_px;
  calibration.height_px = settings.height_px;
  calibration.vignetting = TrueVignetting(settings);
  return calibration;
}

// What the user states before calibrating: the data sheet's pinhole and the mount as designed (no mounting error).
inline NominalCamera NominalOf(const sim::SimThermalCameraSettings& settings) {
  sim::SimThermalCameraSettings designed = settings;
  designed.mount_error_rpy_deg = Eigen::Vector3d::Zero();
  const drivers::CameraIntrinsics k = sim::NominalIntrinsics(settings);
  NominalCamera nominal;
  nominal.fx_px = k.fx_px;
  nominal.fy_px = k.fy_px;
  nominal.cx_px = k.cx_px;
  nominal.cy_px = k.cy_px;
  nominal.camera_in_head = sim::CameraPoseInScanner(designed, 0.0, 0.0);
  return nominal;
}

// How far a calibrated M is from the true camera over the part of the image the pairs spanned, at camera depths from
// min_depth_m to max_depth_m (M is a fit; outside the targets' span it extrapolates): the largest pixel distance and
// the largest depth error as a share of the depth.
struct AgainstTruth {
  double worst_px = 0.0;
  double worst_depth_share = 0.0;
};

inline AgainstTruth CompareWithTruth(const Eigen::Matrix<double, 3, 4>& projection,
                                     const std::vector<Correspondence>& pairs,
                                     const sim::SimThermalCameraSettings& settings, double min_depth_m,
                                     double max_depth_m) {
  const Eigen::Matrix<double, 3, 4> truth = TrueProjection(settings);
  const Eigen::Isometry3d camera_in_head = sim::CameraPoseInScanner(settings, 0.0, 0.0);
  const drivers::CameraIntrinsics k = sim::NominalIntrinsics(settings);
  Eigen::Vector2d low(1e9, 1e9), high(-1e9, -1e9);
  for (const Correspondence& c : pairs) {
    low = low.cwiseMin(c.pixel_px);
    high = high.cwiseMax(c.pixel_px);
  }
  AgainstTruth result;
  const double depth_step_m = (max_depth_m - min_depth_m) / 4.0;
  for (double depth = min_depth_m; depth <= max_depth_m + 1e-9; depth += depth_step_m) {
    for (double v = low.y(); v <= high.y(); v += 20) {
      for (double u = low.x(); u <= high.x(); u += 20) {
        // The true camera's ray through (u, v) at this depth, so the true projection is (u, v) itself.
        const Eigen::Vector3d optical((u - k.cx_px) / k.fx_px * depth, (v - k.cy_px) / k.fy_px * depth, depth);
        const Eigen::Vector3d head = camera_in_head * optical;
        const Projected expected = Project(truth, head);
        const Projected got = Project(projection, head);
        result.worst_px = std::max(result.worst_px, (got.pixel_px - expected.pixel_px).norm());
        result.worst_depth_share = std::max(result.worst_depth_share, std::abs(got.depth_m - depth) / depth);
      }
    }
    if (depth_step_m <= 0) break;
  }
  return result;
}

// A coarse sweep (0.2°) over part of the elevations, enough for targets and rooms within a few metres.
inline drivers::ScanSettings CoarseScan(double step_deg = 0.2, double fov_min_deg = -60, double fov_max_deg = 60) {
  drivers::ScanSettings settings;
  settings.horizontal_step_deg = settings.vertical_step_deg = step_deg;
  settings.fov_min_deg = fov_min_deg;
  settings.fov_max_deg = fov_max_deg;
  return settings;
}

// A closed axis-aligned box appended to the world's mesh (outward faces), at one temperature.
inline void AddBox(sim::World& world, const Eigen::Vector3d& min, const Eigen::Vector3d& max, double temperature_k) {
  sim::TriangleMesh& mesh = world.mesh;
  const auto first_triangle = mesh.triangle_count();
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(), (i & 4) ? max.z() : min.z());
  const std::uint32_t faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                     {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
    mesh.triangles.push_back({base + f[0], base + f[2], base + f[3]});
    mesh.classes.push_back(sim::SurfaceClass::kFurniture);
    mesh.classes.push_back(sim::SurfaceClass::kFurniture);
  }
  if (!mesh.reflectance.empty()) mesh.reflectance.resize(mesh.triangle_count(), -1.0f);
  world.thermal.base_k.resize(first_triangle);
  world.thermal.base_k.resize(mesh.triangle_count(), static_cast<float>(temperature_k));
}

}  // namespace vantage::thermal_model::testing
