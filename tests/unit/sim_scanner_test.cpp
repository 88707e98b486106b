#include <gtest/gtest.h>

#include "sim/ray_caster.hpp"
#include "sim/sim_scanner.hpp"
#include "sim/world.hpp"
#include "vantage/common/pose.hpp"

namespace vantage::sim {
namespace {

drivers::ScanSettings CoarseSettings() {
  drivers::ScanSettings settings;
  settings.horizontal_step_deg = 1.0;
  settings.vertical_step_deg = 1.0;
  return settings;
}

TEST(SimScanner, SameSeedAndPoseGiveIdenticalScans) {
  const World world = MakeTwoRooms(4);
  const RayCaster caster(world.mesh);
  const Eigen::Isometry3d base = PlanarPose(2.0, 2.5, 0.3);
  SimScanner first(
      caster, [&] { return base; }, 42),
      second(
          caster, [&] { return base; }, 42);
  SimScanner other(
      caster, [&] { return base; }, 43);
  const auto a = first.Capture(CoarseSettings()), b = second.Capture(CoarseSettings());
  const auto c = other.Capture(CoarseSettings());
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(a.points.points, b.points.points);
  EXPECT_EQ(a.points.intensities, b.points.intensities);
  EXPECT_NE(a.points.points, c.points.points);
  ASSERT_TRUE(a.true_pose_world.has_value());
  EXPECT_NEAR(a.true_pose_world->translation().z(), 1.4, 1e-12);
}

TEST(SimScanner, PointsLieOnTheWorldWithMillimetreNoise) {
  const World world = MakeTwoRooms(4);
  const RayCaster caster(world.mesh);
  SimScanner scanner(
      caster, [] { return PlanarPose(3.0, 2.0, 0.0); }, 1);
  const auto scan = scanner.Capture(CoarseSettings());
  // 360 azimuths × 151 elevations, all inside the closed rooms and beyond the minimum range.
  EXPECT_EQ(scan.points.size(), 360u * 151u);
  // Re-cast each point's direction from the true pose: the measured range differs by the noise only.
  double sum_squared = 0;
  for (std::size_t i = 0; i < scan.points.size(); i += 17) {
    const Eigen::Vector3d& local = scan.points.points[i];
    const Eigen::Vector3d direction = scan.true_pose_world->rotation() * local.normalized();
    const RayHit hit = caster.Cast(scan.true_pose_world->translation(), direction, 70.0);
    ASSERT_TRUE(hit.hit);
    const double error = local.norm() - hit.distance_m;
    EXPECT_LT(std::abs(error), 0.006);
    sum_squared += error * error;
  }
  const double rms = std::sqrt(sum_squared / (scan.points.size() / 17.0));
  EXPECT_NEAR(rms, 0.001, 0.0003);
  for (float intensity : scan.points.intensities) {
    EXPECT_GE(intensity, 0.0f);
    EXPECT_LE(intensity, 1.0f);
  }
}

TEST(SimScanner, NarrowFieldOfViewLooksUpOnly) {
  const World world = MakeTwoRooms(4);
  const RayCaster caster(world.mesh);
  SimScanner scanner(
      caster, [] { return PlanarPose(3.0, 2.0, 0.0); }, 1);
  drivers::ScanSettings settings = CoarseSettings();
  settings.fov_min_deg = 30;
  const auto scan = scanner.Capture(settings);
  for (const auto& point : scan.points.points) EXPECT_GT(point.z(), 0.0);
}

}  // namespace
}  // namespace vantage::sim
