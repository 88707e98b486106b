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
  const PointCloud scan = ScanWorld(LabRoom(), PlanarPose(3.0, 2.5, 10 * kDeg, 1.4), 0.5);
  const RegistrationResult result = RegisterScan({scan, true, Eigen::Isometry3d::Identity(), 1.4}, CombinedMap(), {});
  EXPECT_TRUE(result.quality.passed) << result.quality.reason;
  EXPECT_NEAR(result.pose.translation().z(), 1.4, 0.005);
  EXPECT_NEAR(std::abs(std::remainder(YawOf(result.pose) / kDeg - 10.0, 90.0)), 0.0, 0.2);
}

}  // namespace
}  // namespace vantage::registration
