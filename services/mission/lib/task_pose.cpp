#include "mission/lib/task_pose.hpp"

#include "vantage/geometry/pose.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::mission {

v1::Pose OdomFromMission(const RegisteredScan& last) {
  return ToProto(ToIsometry(last.odometry_pose) * ToIsometry(last.estimated_pose).inverse(), "odom");
}

Eigen::Isometry3d PriorFromOdometry(const RegisteredScan& previous, const v1::Pose& odometry_pose) {
  return ToIsometry(previous.estimated_pose) * ToIsometry(previous.odometry_pose).inverse() * ToIsometry(odometry_pose);
}

}  // namespace vantage::mission
