// The calibration mission's set-up in a deep room: lab from its start pose, where the far wall is 14 m away and the
// floor is seen at 13° or less in the camera's view. The simulated operator's layout (sim::CalibrationSetUp, what the
// agent places for a calibration mission) must give targets that the scan and the shots both find, off one plane, so
// the calibration recovers the simulator's camera; targets stuck on lab's surfaces alone cannot.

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

struct LabScene {
  std::size_t targets_placed = 0;
  std::size_t targets_scanned = 0;
  std::vector<Correspondence> correspondences;
  double min_depth_m = 1e9;  // of the matched targets, along the true camera's axis
  double max_depth_m = 0.0;
};

// The agent's calibration scan and sweep at lab's start: the missions' 0.25° scan and, of its 10 shots at tilt 0, the
// three that can see the targets (pans 0 and ±36°; the others look away from the grid spread over ±13.5°).
LabScene ShootLab(const sim::TargetLayout& layout) {
  sim::World world = sim::MakeWorld("lab", 1);
  const drivers::Waypoint start = world.default_start;
  const Eigen::Isometry3d scanner_pose =
      PlanarPose(start.x, start.y, start.yaw_rad) * Eigen::Translation3d(0, 0, kDefaultScannerHeightM);
  LabScene scene;
  scene.targets_placed = sim::PlaceTargetsInView(world, scanner_pose.translation(), layout).size();
  const sim::RayCaster caster(world.mesh);
  sim::SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, 7);
  drivers::ScanSettings scan_settings;  // 0.25° steps, as a mission's scan
  scan_settings.fov_min_deg = -60;
  scan_settings.fov_max_deg = 60;
  const drivers::Scan scan = scanner.CaptureAt(scanner_pose, scan_settings);
  const std::vector<ScanTarget> targets = DetectScanTargets(scan.points);
  scene.targets_scanned = targets.size();
  const sim::SimThermalCameraSettings camera_settings;
  sim::SimThermalCamera camera(
      world, caster, [&] { return scanner_pose; }, 11, camera_settings);
  const Eigen::Matrix<double, 3, 4> truth = testing::TrueProjection(camera_settings);
  for (const double pan_deg : {0.0, 36.0, 324.0}) {
    const ThermalShot shot = ToShot(camera.Shoot(pan_deg, 0.0));
    for (const Correspondence& pair : MatchTargets(targets, DetectColdBlobs(shot), shot, NominalOf(camera_settings))) {
      const double depth_m = Project(truth, pair.head_m).depth_m;
      scene.min_depth_m = std::min(scene.min_depth_m, depth_m);
      scene.max_depth_m = std::max(scene.max_depth_m, depth_m);
      scene.correspondences.push_back(pair);
    }
  }
  return scene;
}

sim::TargetLayout AgentsLayout() {
  const sim::SimThermalCameraSettings camera;
  return sim::CalibrationSetUp(0.0, 0.0, camera.horizontal_fov_deg, camera.vertical_fov_deg);
}

TEST(ThermalCalibrationLab, TheCalibrationSetUpInLabIsFoundMatchedAndRecoversTheCamera) {
  const LabScene scene = ShootLab(AgentsLayout());
  EXPECT_EQ(scene.targets_placed, 16u);
  EXPECT_EQ(scene.targets_scanned, scene.targets_placed);
  // Every target in the first shot; those near the sides of its view again in the shots on either side.
  EXPECT_GE(scene.correspondences.size(), scene.targets_placed);

  const CameraCalibration calibration = Calibrate(scene.correspondences, 640, 512);
  const testing::AgainstTruth against =
      testing::CompareWithTruth(calibration.projection, scene.correspondences, sim::SimThermalCameraSettings{},
                                scene.min_depth_m, scene.max_depth_m);
  std::printf(
      "lab: %zu targets placed, %zu scanned, %zu pairs at %.1f-%.1f m: reprojection RMS %.3f px, max %.3f px; "
      "against the true camera %.3f px\n",
      scene.targets_placed, scene.targets_scanned, scene.correspondences.size(), scene.min_depth_m, scene.max_depth_m,
      calibration.reprojection_rms_px, calibration.reprojection_max_px, against.worst_px);
  EXPECT_LE(calibration.reprojection_rms_px, 0.3);
  EXPECT_LE(against.worst_px, 0.3) << "over the targets' span";
  EXPECT_LE(against.worst_depth_share, 0.01);
}

TEST(ThermalCalibrationLab, TheAgentsFormerLayoutIsRefusedAsTooFew) {
  // What the agent placed before CalibrationSetUp: a 4 × 4 grid on surfaces only, at the layout's default tilt of
  // -15° while the shots are taken at 0°. Its two lower rows are below the camera's view; of the rest, the far wall's
  // targets, 14 m away, get 7 scan samples each, and one is hidden from the camera by a column.
  sim::TargetLayout layout;
  layout.rows = layout.columns = 4;
  const LabScene scene = ShootLab(layout);
  std::printf("lab, the former layout: %zu placed, %zu scanned, %zu pairs\n", scene.targets_placed,
              scene.targets_scanned, scene.correspondences.size());
  EXPECT_EQ(scene.targets_placed, 12u);
  EXPECT_LT(scene.targets_scanned, scene.targets_placed);
  try {
    Calibrate(scene.correspondences, 640, 512);
    FAIL() << "a calibration from " << scene.correspondences.size() << " pairs must be refused";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find("too few"), std::string::npos) << error.what();
  }
}

TEST(ThermalCalibrationLab, TargetsOnLabsSurfacesInTheShotsViewAreRefusedAsCoplanar) {
  // The set-up's grid without stands: in view at tilt 0 are only the far wall and the floor and ceiling at grazing
  // angles, so every target is on the far wall.
  sim::TargetLayout layout = AgentsLayout();
  layout.stand_depths_m.clear();
  layout.max_distance_m = 100.0;
  const LabScene scene = ShootLab(layout);
  try {
    Calibrate(scene.correspondences, 640, 512);
    FAIL() << "a calibration from " << scene.correspondences.size() << " pairs must be refused";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find("coplanar"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace vantage::thermal_model
