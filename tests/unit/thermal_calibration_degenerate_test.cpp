// The normalized DLT on exact synthetic correspondences, and each degenerate layout rejected with its reason.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "vantage/thermal_model/calibration.hpp"

namespace vantage::thermal_model {
namespace {

// A camera 12 cm beside the head's centre looking along x (pixels: x right = −y, y down = −z), slightly turned.
Eigen::Matrix<double, 3, 4> Camera() {
  Eigen::Matrix3d intrinsics;
  intrinsics << 770, 0, 321, 0, 765, 254, 0, 0, 1;
  Eigen::Matrix3d optical;
  optical << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.01, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  const Eigen::Matrix3d rotation = turn * optical;
  const Eigen::Vector3d centre(0.0, -0.12, 0.10);
  Eigen::Matrix<double, 3, 4> m;
  m << rotation, -rotation * centre;
  return intrinsics * m;
}

Correspondence Pair(const Eigen::Vector3d& head) {
  const Eigen::Vector3d image = Camera() * head.homogeneous();
  return {head, image.head<2>() / image.z()};
}

std::string ReasonOf(const std::vector<Correspondence>& correspondences) {
  try {
    Calibrate(correspondences, 640, 512);
  } catch (const CalibrationError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(ThermalCalibrationDegenerate, ExactPairsGiveTheCameraBackWithNoiseWithinItsLevel) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> across(-1.0, 1.0), depth(1.5, 6.0);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<Correspondence> pairs;
  for (int i = 0; i < 30; ++i) {
    const double x = depth(random);
    Correspondence pair = Pair(Eigen::Vector3d(x, across(random) * 0.35 * x, across(random) * 0.3 * x));
    pair.pixel_px += Eigen::Vector2d(noise(random), noise(random));
    pairs.push_back(pair);
  }
  const CameraCalibration calibration = Calibrate(pairs, 640, 512);
  EXPECT_LT(calibration.reprojection_rms_px, 0.12);
  const Eigen::Matrix<double, 3, 4> truth = Camera();
  for (const Correspondence& pair : pairs) {
    EXPECT_LT((Project(calibration.projection, pair.head_m).pixel_px - Project(truth, pair.head_m).pixel_px).norm(),
              0.25);
  }
  const CameraDecomposition decomposition = Decompose(calibration.projection);
  EXPECT_LT((decomposition.centre_in_head_m - Eigen::Vector3d(0.0, -0.12, 0.10)).norm(), 0.02);
  EXPECT_NEAR(decomposition.intrinsics(0, 0), 770, 5);
  EXPECT_NEAR(decomposition.intrinsics(1, 2), 254, 2);
}

TEST(ThermalCalibrationDegenerate, FewerThanSixPairsAreTooFew) {
  std::vector<Correspondence> pairs;
  for (int i = 0; i < 5; ++i) pairs.push_back(Pair(Eigen::Vector3d(2.0 + i * 0.5, 0.1 * i * i - 0.5, 0.3 * (i % 2))));
  EXPECT_NE(ReasonOf(pairs).find("too few"), std::string::npos) << ReasonOf(pairs);
}

TEST(ThermalCalibrationDegenerate, TargetsOnOnePlaneAreCoplanarEvenWithinNoise) {
  std::vector<Correspondence> pairs;
  for (int i = 0; i < 12; ++i) {
    // A wall 3 m ahead, a millimetre of scatter off it.
    pairs.push_back(Pair(Eigen::Vector3d(3.0 + 0.001 * ((i * 7) % 3 - 1), -1.0 + 0.2 * i, 0.4 * (i % 4) - 0.6)));
  }
  EXPECT_NE(ReasonOf(pairs).find("coplanar"), std::string::npos) << ReasonOf(pairs);
}

TEST(ThermalCalibrationDegenerate, TargetsOnOneLineAreCollinear) {
  std::vector<Correspondence> pairs;
  for (int i = 0; i < 8; ++i) pairs.push_back(Pair(Eigen::Vector3d(2.0 + 0.3 * i, -0.5 + 0.1 * i, 0.2 - 0.05 * i)));
  EXPECT_NE(ReasonOf(pairs).find("collinear"), std::string::npos) << ReasonOf(pairs);
}

TEST(ThermalCalibrationDegenerate, APlanePlusALineThroughTheCameraIsPoorlyConditioned) {
  // Hartley & Zisserman 7.1: the targets are neither coplanar nor collinear, yet M is not unique.
  std::vector<Correspondence> pairs;
  for (int i = 0; i < 8; ++i) pairs.push_back(Pair(Eigen::Vector3d(3.0, -1.0 + 0.3 * i, 0.5 * (i % 3) - 0.5)));
  const Eigen::Vector3d centre(0.0, -0.12, 0.10), towards(1.0, 0.2, -0.1);
  for (int i = 1; i <= 4; ++i) pairs.push_back(Pair(centre + 0.6 * i * towards));
  EXPECT_NE(ReasonOf(pairs).find("poorly conditioned"), std::string::npos) << ReasonOf(pairs);
}

TEST(ThermalCalibrationDegenerate, InvalidSettingsAreRefusedByField) {
  CalibrationSettings settings;
  settings.min_correspondences = 3;
  ASSERT_TRUE(settings.Validate().has_value());
  EXPECT_NE(settings.Validate()->find("min_correspondences"), std::string::npos);
  EXPECT_THROW(Calibrate({}, 640, 512, settings), std::invalid_argument);
}

}  // namespace
}  // namespace vantage::thermal_model
