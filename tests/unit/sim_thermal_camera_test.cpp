#include <cmath>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Eigenvalues>

#include "drivers/scan_presets.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/calibration_target.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::sim {
namespace {

// The narrow room's scanner pose: (1.5, 1.5) at 1.4 m, looking along +x at the wall x = 3.
Eigen::Isometry3d ScannerPose() { return PlanarPose(1.5, 1.5, 0.0) * Eigen::Translation3d(0, 0, 1.4); }

struct Patch {
  double mean = 0;
  int count = 0;
};

Patch MeanOver(const drivers::ThermalImage& image, int u0, int v0, int size) {
  Patch patch;
  for (int v = v0; v < v0 + size; ++v) {
    for (int u = u0; u < u0 + size; ++u) {
      patch.mean += image.At(u, v);
      ++patch.count;
    }
  }
  patch.mean /= patch.count;
  return patch;
}

TEST(SimThermalCamera, PixelsReadTheTemperatureOfTheSurfaceTheySee) {
  const World world = MakeWorld("narrow", 1);
  const RayCaster caster(world.mesh);
  SimThermalCamera camera(world, caster, ScannerPose, 5);
  const drivers::ThermalImage image = camera.Shoot(30.0, 10.0);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 512);
  const SimThermalCameraSettings settings;
  // Re-cast pixel centres independently from the true pose: the reading differs from the surface's temperature by
  // the vignetting and the noise only.
  const Eigen::Isometry3d camera_world = ScannerPose() * *image.true_pose_in_scanner;
  const drivers::CameraIntrinsics& k = image.intrinsics;
  double sum = 0, sum_squared = 0, spread = 0;
  int count = 0;
  for (int v = 3; v < image.height; v += 13) {
    for (int u = 5; u < image.width; u += 11) {
      const Eigen::Vector3d ray =
          camera_world.rotation() * Eigen::Vector3d((u + 0.5 - k.cx_px) / k.fx_px, (v + 0.5 - k.cy_px) / k.fy_px, 1);
      const RayHit hit = caster.Cast(camera_world.translation(), ray, 100.0);
      ASSERT_TRUE(hit.hit);
      const double truth = world.thermal.TemperatureK(world.mesh, hit.triangle,
                                                      camera_world.translation() + hit.distance_m * ray.normalized());
      const double error = image.At(u, v) + VignettingLossK(settings, u, v) - truth;
      sum += error;
      sum_squared += error * error;
      spread = std::max(spread, std::abs(error));
      ++count;
    }
  }
  EXPECT_NEAR(sum / count, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum_squared / count), 0.4, 0.04);
  EXPECT_LT(spread, 5 * 0.4);
}

TEST(SimThermalCamera, VignettingDarkensTheCornersByTheModelledLoss) {
  World world = MakeWorld("narrow", 1);
  world.thermal = UniformThermalField(world.mesh, 295.0);
  const RayCaster caster(world.mesh);
  SimThermalCameraSettings settings;
  settings.vignetting_corner_loss_k = 2.0;
  SimThermalCamera camera(world, caster, ScannerPose, 2, settings);
  const drivers::ThermalImage image = camera.Shoot(0.0, 0.0);
  constexpr int kSize = 16;
  const Patch centre = MeanOver(image, 320 - kSize / 2, 256 - kSize / 2, kSize);
  const Patch corner = MeanOver(image, 0, 0, kSize);
  // The mean squared distance to the centre over the corner patch, relative to the corner's.
  double rho_squared = 0;
  for (int v = 0; v < kSize; ++v) {
    for (int u = 0; u < kSize; ++u) rho_squared += (std::pow(u + 0.5 - 320, 2) + std::pow(v + 0.5 - 256, 2));
  }
  rho_squared /= kSize * kSize * (320.0 * 320.0 + 256.0 * 256.0);
  const double noise_of_mean = 0.4 / kSize;
  EXPECT_NEAR(centre.mean, 295.0, 4 * noise_of_mean + 0.001);
  EXPECT_NEAR(corner.mean, 295.0 - 2.0 * rho_squared, 4 * noise_of_mean);
  EXPECT_GT(rho_squared, 0.9);
}

TEST(SimThermalCamera, CalibrationTargetShowsInReflectanceAndThermalImageAtTheSamePlace) {
  World world = MakeWorld("narrow", 1);
  CalibrationTarget target;
  target.centre = Eigen::Vector3d(3.0, 1.9, 1.65);
  target.normal = -Eigen::Vector3d::UnitX();
  PlaceCalibrationTarget(world, target);
  ASSERT_EQ(world.calibration_targets.size(), 1u);
  const RayCaster caster(world.mesh);

  // The scanner: the target's points are the only saturated ones (plaster returns at most 0.75).
  SimScanner scanner(
      caster, [] { return PlanarPose(1.5, 1.5, 0.0); }, 3);
  drivers::ScanSettings scan_settings;
  scan_settings.horizontal_step_deg = scan_settings.vertical_step_deg = 0.2;
  scan_settings.fov_min_deg = -10;
  scan_settings.fov_max_deg = 30;
  const drivers::Scan scan = scanner.Capture(scan_settings);
  Eigen::Vector3d bright = Eigen::Vector3d::Zero();
  int bright_count = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.points.intensities[i] < 0.999f) continue;
    bright += scan.points.points[i];
    ++bright_count;
  }
  ASSERT_GT(bright_count, 100);
  bright /= bright_count;
  const Eigen::Vector3d disc_world = target.centre + target.standoff_m * target.normal;
  EXPECT_LT((*scan.true_pose_world * bright - disc_world).norm(), 0.01);

  // The camera: the target's pixels are the only cold ones.
  SimThermalCamera camera(world, caster, ScannerPose, 4);
  const drivers::ThermalImage image = camera.Shoot(0.0, 0.0);
  double u_sum = 0, v_sum = 0, cold_sum = 0;
  int cold_count = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      if (image.At(u, v) > 280.0f) continue;
      u_sum += u + 0.5;
      v_sum += v + 0.5;
      cold_sum += image.At(u, v) + VignettingLossK({}, u, v);
      ++cold_count;
    }
  }
  ASSERT_GT(cold_count, 500);
  EXPECT_NEAR(cold_sum / cold_count, 273.15, 0.1);
  // The target is left of and above the camera's axis, so left of and above the image centre.
  const double u_mean = u_sum / cold_count, v_mean = v_sum / cold_count;
  EXPECT_LT(u_mean, 320.0);
  EXPECT_LT(v_mean, 256.0);
  // The scanner's target centre, projected with the true extrinsic and the intrinsics, lands on the cold spot.
  const Eigen::Vector3d in_camera = image.true_pose_in_scanner->inverse() * bright;
  const drivers::CameraIntrinsics& k = image.intrinsics;
  EXPECT_NEAR(k.fx_px * in_camera.x() / in_camera.z() + k.cx_px, u_mean, 1.0);
  EXPECT_NEAR(k.fy_px * in_camera.y() / in_camera.z() + k.cy_px, v_mean, 1.0);
}

TEST(SimThermalCamera, TargetsSpreadThroughOneViewShowInBothImagesWhereTheyProject) {
  World world = MakeWorld("lab", 1);
  const Eigen::Isometry3d scanner_pose =
      PlanarPose(world.default_start.x, world.default_start.y, 0.0) * Eigen::Translation3d(0, 0, 1.4);
  TargetLayout layout;  // the camera's view at pan 0, tilt −15°
  const std::vector<CalibrationTarget> targets = PlaceTargetsInView(world, scanner_pose.translation(), layout);
  ASSERT_GE(targets.size(), 6u);
  // Off a single plane, as the projective calibration needs: the spread's thinnest direction is still wide.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& target : targets) mean += target.centre / static_cast<double>(targets.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& target : targets) scatter += (target.centre - mean) * (target.centre - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(scatter / static_cast<double>(targets.size()));
  EXPECT_GT(std::sqrt(spread.eigenvalues()[0]), 0.1);

  const RayCaster caster(world.mesh);
  SimScanner scanner(
      caster, [&] { return PlanarPose(world.default_start.x, world.default_start.y, 0.0); }, 1);
  drivers::ScanSettings scan_settings = drivers::WithPreset({}, drivers::ResolutionPreset::kOneSixteenth);
  scan_settings.fov_min_deg = -45;
  scan_settings.fov_max_deg = 15;
  const drivers::Scan scan = scanner.Capture(scan_settings);
  SimThermalCamera camera(
      world, caster, [&] { return scanner_pose; }, 2);
  const drivers::ThermalImage image = camera.Shoot(layout.pan_deg, layout.tilt_deg);
  const drivers::CameraIntrinsics& k = image.intrinsics;
  for (const CalibrationTarget& target : targets) {
    const Eigen::Vector3d disc = target.centre + target.standoff_m * target.normal;
    int near = 0, saturated = 0;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      if ((*scan.true_pose_world * scan.points.points[i] - disc).norm() > 0.8 * target.radius_m) continue;
      ++near;
      saturated += scan.points.intensities[i] >= 0.999f ? 1 : 0;
    }
    EXPECT_GE(near, 3) << disc.transpose();
    EXPECT_EQ(saturated, near) << disc.transpose();
    const Eigen::Vector3d in_camera = (scanner_pose * *image.true_pose_in_scanner).inverse() * disc;
    ASSERT_GT(in_camera.z(), 0.0);
    const int u = static_cast<int>(std::floor(k.fx_px * in_camera.x() / in_camera.z() + k.cx_px));
    const int v = static_cast<int>(std::floor(k.fy_px * in_camera.y() / in_camera.z() + k.cy_px));
    ASSERT_TRUE(u >= 0 && u < image.width && v >= 0 && v < image.height) << u << " " << v;
    EXPECT_LT(image.At(u, v), 276.0f) << disc.transpose();
  }
}

TEST(SimThermalCamera, SameSeedSameImagesWhateverTheThreadsAndShotsAroundPan) {
  const World world = MakeWorld("narrow", 1);
  const RayCaster caster(world.mesh);
  SimThermalCameraSettings small;  // a quarter of the sensor each way keeps the test quick
  small.width_px = 160;
  small.height_px = 128;
  std::vector<drivers::ThermalImage> serial;
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    SimThermalCamera camera(world, caster, ScannerPose, 8, small);
    serial = drivers::ShootAround(camera, 3, 15.0);
  }
  SimThermalCamera camera(world, caster, ScannerPose, 8, small);
  const auto parallel = drivers::ShootAround(camera, 3, 15.0);
  ASSERT_EQ(serial.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(parallel[k].pan_deg, 120.0 * k);
    EXPECT_EQ(serial[k].kelvin, parallel[k].kelvin);
  }
  EXPECT_NE(serial[0].kelvin, serial[1].kelvin);
}

}  // namespace
}  // namespace vantage::sim
