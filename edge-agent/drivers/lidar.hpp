#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage::drivers {

// One revolution of a multi-beam spinning lidar. Each point is in the sensor frame (x forward, z up) at the moment
// its column fired: a moving sensor's revolution is not deskewed, as on the real device.
struct LidarFrame {
  double time_s = 0.0;      // when the revolution began (column 0 fired)
  double duration_s = 0.0;  // of the revolution; column c fires at time_s + duration_s · c / columns
  int beams = 0;
  int columns = 0;
  PointCloud points;
  std::vector<std::uint16_t> rings;              // per point: the beam, 0 the lowest
  std::vector<std::uint16_t> columns_of_points;  // per point: the azimuth step, 0 at azimuth 0 (x), counter-clockwise
  // Ground truth, only a simulator knows it: the sensor's pose in the world when column 0 fired.
  std::optional<Eigen::Isometry3d> true_pose_world;
};

class SpinningLidar {
 public:
  virtual ~SpinningLidar() = default;
  // The next revolution (on hardware: waits for it).
  virtual LidarFrame NextFrame() = 0;
  // Every revolution not read yet that has ended by time_s (the mission clock).
  virtual std::vector<LidarFrame> FramesUntil(double time_s) = 0;
};

}  // namespace vantage::drivers
