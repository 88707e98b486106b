// MatchTargets pairs a scan target with a cold blob only when the blob's size fits the disc's image in the nominal
// camera: a cold region of the room near a target's projection (a window, a chilled surface) is not a target.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "thermal_calibration_scene.hpp"
#include "vantage/thermal_model/calibration.hpp"
#include "vantage/thermal_model/target_detection.hpp"

namespace vantage::thermal_model {
namespace {

constexpr double kRadiusM = 0.08;
constexpr double kDistanceM = 3.0;

// A 16 cm disc 3 m straight ahead of the scanner, facing it, sampled on the scanner's 0.25° grid.
ScanTarget DiscAhead() {
  ScanTarget target;
  const double step_rad = 0.25 * std::numbers::pi / 180.0;
  for (double azimuth = -0.05; azimuth <= 0.05; azimuth += step_rad) {
    for (double elevation = -0.05; elevation <= 0.05; elevation += step_rad) {
      const Eigen::Vector3d point(kDistanceM, kDistanceM * std::tan(azimuth), kDistanceM * std::tan(elevation));
      if (point.tail<2>().norm() <= kRadiusM) target.points_m.push_back(point);
    }
  }
  for (const Eigen::Vector3d& point : target.points_m) target.centre_m += point;
  target.centre_m /= static_cast<double>(target.points_m.size());
  target.normal = -Eigen::Vector3d::UnitX();
  return target;
}

// The pairs of the disc with one blob at its projection, `pixels` large.
std::size_t PairsWithBlobOf(int pixels) {
  const NominalCamera nominal = testing::NominalOf(sim::SimThermalCameraSettings{});
  const ScanTarget target = DiscAhead();
  ThermalShot shot;
  shot.width_px = 640;
  shot.height_px = 512;
  ColdBlob blob;
  blob.centre_px = Project(nominal.Projection(), target.centre_m).pixel_px;
  blob.pixels = pixels;
  blob.contrast_k = 20.0;
  return MatchTargets({target}, {blob}, shot, nominal).size();
}

TEST(ThermalCalibrationMatching, ABlobTheSizeOfTheDiscsImageIsItsTarget) {
  // π (f r / d)² with f = 772.5 px: ~1330 px.
  const double expected_px = std::numbers::pi * std::pow(772.5 * kRadiusM / kDistanceM, 2);
  EXPECT_EQ(PairsWithBlobOf(static_cast<int>(expected_px)), 1u);
  EXPECT_EQ(PairsWithBlobOf(static_cast<int>(0.6 * expected_px)), 1u);
  EXPECT_EQ(PairsWithBlobOf(static_cast<int>(1.6 * expected_px)), 1u);
}

TEST(ThermalCalibrationMatching, ABlobFourTimesLargerOrSmallerIsNot) {
  const double expected_px = std::numbers::pi * std::pow(772.5 * kRadiusM / kDistanceM, 2);
  EXPECT_EQ(PairsWithBlobOf(static_cast<int>(4.0 * expected_px)), 0u);
  EXPECT_EQ(PairsWithBlobOf(static_cast<int>(0.25 * expected_px)), 0u);
}

TEST(ThermalCalibrationMatching, AnAreaRatioBelowOneIsRefused) {
  TargetMatchSettings settings;
  settings.max_area_ratio = 0.5;
  EXPECT_TRUE(settings.Validate().has_value());
}

}  // namespace
}  // namespace vantage::thermal_model
