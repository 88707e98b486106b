#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "sim/base/sim_base.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_lidar.hpp"
#include "sim/worlds/building.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::sim {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(SimLidar, RingsAndColumnsAreTheVlp16sAnglesAndRangesHaveItsNoise) {
  const World world = MakeWorld("narrow", 1);
  const RayCaster caster(world.mesh);
  const Eigen::Isometry3d pose = PlanarPose(1.5, 1.4, 0.2) * Eigen::Translation3d(0, 0, 0.6);
  SimLidar lidar(
      caster, [&](double) { return pose; }, 2);
  const drivers::LidarFrame frame = lidar.NextFrame();
  const SimLidarSettings settings;
  EXPECT_DOUBLE_EQ(frame.duration_s, 0.1);
  ASSERT_EQ(frame.points.size(), 16u * 1800u);  // a closed room: every beam returns
  double sum_squared = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const Eigen::Vector3d& p = frame.points.points[i];
    const double elevation_deg = std::atan2(p.z(), std::hypot(p.x(), p.y())) * kDeg;
    EXPECT_NEAR(elevation_deg, -15.0 + 2.0 * frame.rings[i], 1e-6);
    const double azimuth_deg = std::atan2(p.y(), p.x()) * kDeg;
    EXPECT_NEAR(std::remainder(azimuth_deg - 0.2 * frame.columns_of_points[i], 360.0), 0.0, 1e-6);
    const RayHit hit = caster.Cast(pose.translation(), pose.linear() * p.normalized(), 100.0);
    ASSERT_TRUE(hit.hit);
    sum_squared += std::pow(p.norm() - hit.distance_m, 2);
  }
  EXPECT_NEAR(std::sqrt(sum_squared / static_cast<double>(frame.points.size())), settings.range_noise_sigma_m, 0.002);
  EXPECT_NEAR(BeamElevationDeg(settings, 15), 15.0, 1e-12);
}

TEST(SimLidar, AMovingSensorCastsEachColumnFromWhereItIsWhenTheColumnFires) {
  BuildingBuilder builder("empty", 1, BuildingSettings{});
  builder.AddRoom({0, 0, 14, 5});
  builder.SetStart({1.5, 2.5, 0.0});
  const World world = builder.Build();
  const RayCaster caster(world.mesh);
  SimBase base(world, world.default_start, 4);
  ASSERT_TRUE(base.Drive({{1.5, 0.0, 0.0}}).reached);
  const auto sensor_at = [&](double t) { return base.true_motion().PoseAt(t) * Eigen::Translation3d(0, 0, 0.5); };
  SimLidar lidar(caster, sensor_at, 6);
  const auto frames = lidar.FramesUntil(base.clock_s());
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(std::floor(base.clock_s() * 10 + 1e-9)));
  const drivers::LidarFrame& frame = frames[frames.size() / 2];  // mid-drive, at full speed
  EXPECT_NEAR(frame.time_s, 0.1 * static_cast<double>(frames.size() / 2), 1e-12);
  double firing_error = 0, start_error = 0;
  for (std::size_t i = 0; i < frame.points.size(); i += 7) {
    const double t = frame.time_s + frame.duration_s * frame.columns_of_points[i] / frame.columns;
    const Eigen::Vector3d& p = frame.points.points[i];
    for (const auto& [pose, error] :
         {std::pair{sensor_at(t), &firing_error}, std::pair{*frame.true_pose_world, &start_error}}) {
      const RayHit hit = caster.Cast(pose.translation(), pose.linear() * p.normalized(), 100.0);
      if (hit.hit) *error = std::max(*error, std::abs(p.norm() - hit.distance_m));
    }
  }
  EXPECT_LT(firing_error, 5 * 0.03);
  EXPECT_GT(start_error, firing_error);  // the frame start pose does not explain the points: the sweep is skewed
}

TEST(SimLidar, SameSeedSameFramesWhateverTheThreads) {
  const World world = MakeWorld("narrow", 1);
  const RayCaster caster(world.mesh);
  const auto pose = [](double t) { return PlanarPose(1.5, 1.5, 0.1 * t) * Eigen::Translation3d(0, 0, 0.6); };
  drivers::LidarFrame serial;
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    SimLidar lidar(caster, pose, 9);
    lidar.NextFrame();
    serial = lidar.NextFrame();
  }
  SimLidar lidar(caster, pose, 9);
  lidar.NextFrame();
  const drivers::LidarFrame parallel = lidar.NextFrame();
  EXPECT_EQ(serial.points.points, parallel.points.points);
  EXPECT_EQ(serial.rings, parallel.rings);
  EXPECT_DOUBLE_EQ(parallel.time_s, 0.1);
}

}  // namespace
}  // namespace vantage::sim
