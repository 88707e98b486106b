#pragma once

#include <vector>

#include <Eigen/Geometry>

namespace vantage::drivers {

struct Waypoint {
  double x = 0.0;
  double y = 0.0;
  double yaw_rad = 0.0;
};

struct DriveResult {
  double distance_m = 0.0;  // driven, as the odometry measures it
  bool reached = true;      // false when the base had to stop short of the last waypoint
  double duration_s = 0.0;  // simulated time the drive takes, turns included (reported, not slept)
};

// A mobile base: follows waypoints given in its odometry frame and reports its odometry pose (planar, z = 0).
class Base {
 public:
  virtual ~Base() = default;
  virtual DriveResult Drive(const std::vector<Waypoint>& path_in_odom) = 0;
  virtual Eigen::Isometry3d OdometryPose() const = 0;
  // The robot stands still this long while the scanner works: a real base just waits, the simulator's clock runs
  // (so an IMU riding on it reads those seconds at rest).
  virtual void StandStill(double duration_s) { (void)duration_s; }
};

// The scanner sits on a mast straight above the base origin.
inline Eigen::Isometry3d ScannerPoseOnBase(const Eigen::Isometry3d& base_pose, double scanner_height_m) {
  return base_pose * Eigen::Translation3d(0.0, 0.0, scanner_height_m);
}

}  // namespace vantage::drivers
