// Pose normalization of the first scan (BIMBot 3.2.3) in a ray-cast room with a known pose.

#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "registration_test_world.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/registration/normalize_pose.hpp"
#include "vantage/registration/register_scan.hpp"

namespace vantage::registration {
namespace {

TEST(NormalizePose, LevelsTheFloorAndSquaresTheDominantWall) {
  // Scanner tilted 2° (about a horizontal axis) and turned 30° in the room.
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = (Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(2 * kDeg, Eigen::Vector3d(1, 1, 0).normalized()))
                       .toRotationMatrix();
  truth.translation() = Eigen::Vector3d(3.0, 2.5, 1.4);
  const PointCloud scan = ScanWorld(LabRoom(), truth, 0.4);
  const auto start = std::chrono::steady_clock::now();
  const NormalizedPose normalized = NormalizePose(Preprocess(scan), 1.4);
  std::printf("normalize: %.2f s, floor %zu points, wall %zu points\n", Seconds(start), normalized.floor_points,
              normalized.wall_points);
  ASSERT_TRUE(normalized.ok) << normalized.reason;
  // World → mission rotation: must be a pure turn about Z by a multiple of 90°.
  const Eigen::Matrix3d world_to_mission = normalized.scanner_pose.linear() * truth.linear().transpose();
  const double tilt_deg = std::acos(std::min(1.0, (world_to_mission * Eigen::Vector3d::UnitZ()).z())) / kDeg;
  const double yaw_deg = std::atan2(world_to_mission(1, 0), world_to_mission(0, 0)) / kDeg;
  const double yaw_off_axis_deg = std::abs(std::remainder(yaw_deg, 90.0));
  std::printf("normalize: tilt %.4f deg, wall off-axis %.4f deg, scanner z %.4f m\n", tilt_deg, yaw_off_axis_deg,
              normalized.scanner_pose.translation().z());
  EXPECT_LE(tilt_deg, 0.05);
  EXPECT_LE(yaw_off_axis_deg, 0.2);
  EXPECT_NEAR(normalized.scanner_pose.translation().z(), 1.4, 0.005);
  EXPECT_NEAR(normalized.scanner_pose.translation().head<2>().norm(), 0.0, 1e-9);
}

TEST(NormalizePose, FirstScanThroughRegisterScan) {
  // No mast height given (0): the floor comes from the data.
  const PointCloud scan = ScanWorld(LabRoom(), PlanarPose(3.0, 2.5, 10 * kDeg, 1.4), 0.5);
  const RegistrationResult result = RegisterScan({scan, true, Eigen::Isometry3d::Identity(), 0.0}, CombinedMap(), {});
  EXPECT_TRUE(result.quality.passed) << result.quality.reason;
  EXPECT_NEAR(result.pose.translation().z(), 1.4, 0.005);
  EXPECT_NEAR(std::abs(std::remainder(YawOf(result.pose) / kDeg - 10.0, 90.0)), 0.0, 0.2);
}

// Tilt of the mission frame's Z against the world's, and the scanner's height in the mission frame, for a scan taken
// at `truth` in a world whose floor is z = 0.
struct Levelling {
  double tilt_deg = 0.0;
  double scanner_z_m = 0.0;
};

Levelling LevellingOf(const NormalizedPose& normalized, const Eigen::Isometry3d& truth) {
  const Eigen::Matrix3d world_to_mission = normalized.scanner_pose.linear() * truth.linear().transpose();
  return {std::acos(std::min(1.0, (world_to_mission * Eigen::Vector3d::UnitZ()).z())) / kDeg,
          normalized.scanner_pose.translation().z()};
}

TEST(NormalizePose, FindsTheFloorFromTheDataAtAnyScannerHeight) {
  // A small robot's low mast, the usual tripod, KITTI's roof: no height given, each tilted 3° and turned.
  for (const double height_m : {0.42, 1.4, 1.73}) {
    Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
    truth.linear() = (Eigen::AngleAxisd(25 * kDeg, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(3 * kDeg, Eigen::Vector3d(1, -1, 0).normalized()))
                         .toRotationMatrix();
    truth.translation() = Eigen::Vector3d(4.2, 2.6, height_m);
    const NormalizedPose normalized = NormalizePose(Preprocess(ScanWorld(LabRoom(), truth, 0.5)), 0.0);
    ASSERT_TRUE(normalized.ok) << normalized.reason;
    EXPECT_TRUE(normalized.warning.empty()) << normalized.warning;
    const Levelling levelling = LevellingOf(normalized, truth);
    std::printf("floor from the data, mast %.2f m: tilt %.4f deg, scanner z %.4f m, %zu floor points\n", height_m,
                levelling.tilt_deg, levelling.scanner_z_m, normalized.floor_points);
    EXPECT_LE(levelling.tilt_deg, 0.05);
    EXPECT_NEAR(levelling.scanner_z_m, height_m, 0.005);
  }
}

TEST(NormalizePose, AGivenHeightStillOverrides) {
  // The band around the given height finds the floor; a height where the room has no surface finds none, and says so
  // rather than failing.
  const Eigen::Isometry3d truth = PlanarPose(4.2, 2.6, 0.0, 1.4);
  const PointCloud scan = Preprocess(ScanWorld(LabRoom(), truth, 0.5));
  const NormalizedPose given = NormalizePose(scan, 1.4);
  ASSERT_TRUE(given.ok) << given.reason;
  EXPECT_NEAR(given.scanner_pose.translation().z(), 1.4, 0.005);
  const NormalizedPose wrong = NormalizePose(scan, 6.0);
  ASSERT_TRUE(wrong.ok) << wrong.reason;
  EXPECT_NE(wrong.warning.find("no floor"), std::string::npos) << wrong.warning;
}

TEST(NormalizePose, AScanWithoutAFloorWarnsAndGoesOn) {
  // A stair well: the scanner 25 m up a 30 m shaft, its floor out of the 10 m range; walls and the ceiling only.
  World shaft;
  shaft.room = {{0, 0, 0}, {8, 6, 30}};
  const Eigen::Isometry3d truth = PlanarPose(3.0, 2.0, 15 * kDeg, 25.0);
  const PointCloud scan = Preprocess(ScanWorld(shaft, truth, 0.5, 10.0));
  ASSERT_GT(scan.size(), 1000u);
  const NormalizedPose normalized = NormalizePose(scan, 0.0);
  ASSERT_TRUE(normalized.ok) << normalized.reason;
  EXPECT_NE(normalized.warning.find("no floor"), std::string::npos) << normalized.warning;
  // Left unlevelled: no tilt is added, and the wall still squares the heading.
  EXPECT_LE(LevellingOf(normalized, truth).tilt_deg, 1e-6);
  const RegistrationResult result = RegisterScan({scan, true, Eigen::Isometry3d::Identity(), 0.0}, CombinedMap(), {});
  EXPECT_TRUE(result.quality.passed) << result.quality.reason;
}

}  // namespace
}  // namespace vantage::registration
