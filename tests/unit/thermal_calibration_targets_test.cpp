// Calibration on simulated targets (MoPATD 58.3.1): cold retro-reflective discs placed through the camera's view,
// scanned and shot from one pose; detection, matching and the DLT must recover the simulator's camera.

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sim/worlds/calibration_target.hpp"
#include "thermal_calibration_scene.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/thermal_model/calibration.hpp"

namespace vantage::thermal_model {
namespace {

using testing::NominalOf;
using testing::ToShot;
using testing::TrueProjection;

struct View {
  double pan_deg;
  double tilt_deg;
};

// Targets placed through each view of the narrow room from its centre, one scan, one shot a view; the pairs of all
// views in the head frame.
struct TargetScene {
  std::vector<Correspondence> correspondences;
  std::size_t targets_placed = 0;
  std::size_t targets_scanned = 0;
};

TargetScene Shoot(const std::vector<View>& views, int grid = 4) {
  sim::World world = sim::MakeWorld("narrow", 1);
  const Eigen::Isometry3d scanner_pose = PlanarPose(1.5, 1.5, 0.0) * Eigen::Translation3d(0, 0, 1.4);
  const sim::SimThermalCameraSettings camera_settings;
  TargetScene scene;
  for (const View& view : views) {
    sim::TargetLayout layout;
    layout.pan_deg = view.pan_deg;
    layout.tilt_deg = view.tilt_deg;
    layout.rows = layout.columns = grid;
    layout.fov_fraction = 0.6;  // the discs (~40 px across at 1.5 m) stay clear of the image border
    scene.targets_placed += sim::PlaceTargetsInView(world, scanner_pose.translation(), layout).size();
  }
  const sim::RayCaster caster(world.mesh);
  sim::SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, 7);
  const drivers::Scan scan = scanner.CaptureAt(scanner_pose, testing::CoarseScan());
  const std::vector<ScanTarget> targets = DetectScanTargets(scan.points);
  scene.targets_scanned = targets.size();
  sim::SimThermalCamera camera(
      world, caster, [&] { return scanner_pose; }, 11, camera_settings);
  for (const View& view : views) {
    const ThermalShot shot = ToShot(camera.Shoot(view.pan_deg, view.tilt_deg));
    const std::vector<Correspondence> pairs =
        MatchTargets(targets, DetectColdBlobs(shot), shot, NominalOf(camera_settings));
    scene.correspondences.insert(scene.correspondences.end(), pairs.begin(), pairs.end());
  }
  return scene;
}

TEST(ThermalCalibrationTargets, RecoversTheSimulatorsCameraFromTargetsInTwoShots) {
  // Two walls, one view looking down on the floor as well: targets on three surfaces, none clipped by a corner.
  const TargetScene scene = Shoot({{20.0, -5.0}, {-110.0, -35.0}});
  ASSERT_EQ(scene.targets_placed, 32u);
  EXPECT_EQ(scene.targets_scanned, scene.targets_placed);
  EXPECT_EQ(scene.correspondences.size(), scene.targets_placed);

  const CameraCalibration calibration = Calibrate(scene.correspondences, 640, 512);
  EXPECT_LE(calibration.reprojection_rms_px, 0.3);
  EXPECT_LE(calibration.reprojection_max_px, 0.6);
  EXPECT_EQ(calibration.correspondences, scene.correspondences.size());

  // Against the true camera, through the part of the image and the depths the targets spanned.
  const sim::SimThermalCameraSettings settings;
  const testing::AgainstTruth against =
      testing::CompareWithTruth(calibration.projection, scene.correspondences, settings, 1.4, 2.2);
  std::printf(
      "%zu pairs: reprojection RMS %.3f px, max %.3f px; against the true camera over the targets' span %.3f px\n",
      scene.correspondences.size(), calibration.reprojection_rms_px, calibration.reprojection_max_px, against.worst_px);
  EXPECT_LE(against.worst_px, 0.3) << "over the targets' span";
  EXPECT_LE(against.worst_depth_share, 0.01);

  // The decomposition gives the camera's centre, 12 cm beside and 10 cm above the scanner's.
  const CameraDecomposition decomposition = Decompose(calibration.projection);
  EXPECT_LT((decomposition.centre_in_head_m - sim::CameraPoseInScanner(settings, 0.0, 0.0).translation()).norm(), 0.01);
  const double fx_px = sim::NominalIntrinsics(settings).fx_px;
  EXPECT_NEAR(decomposition.intrinsics(0, 0), fx_px, 0.01 * fx_px);
}

TEST(ThermalCalibrationTargets, TargetsOnOneWallAreRejectedAsCoplanar) {
  // Straight at the wall 1.5 m away: the floor is out of this view, so all nine targets are on the wall.
  const TargetScene scene = Shoot({{0.0, -5.0}});
  ASSERT_GE(scene.correspondences.size(), 6u);
  try {
    Calibrate(scene.correspondences, 640, 512);
    FAIL() << "a coplanar layout must be rejected";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find("coplanar"), std::string::npos) << error.what();
  }
}

TEST(ThermalCalibrationTargets, TwoByTwoTargetsAreTooFew) {
  // Four targets on the wall and the floor: off one plane, yet 8 equations for M's 11 unknowns.
  const TargetScene scene = Shoot({{-110.0, -35.0}}, 2);
  ASSERT_EQ(scene.correspondences.size(), 4u);
  try {
    Calibrate(scene.correspondences, 640, 512);
    FAIL() << "four pairs must be rejected";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find("too few"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace vantage::thermal_model
