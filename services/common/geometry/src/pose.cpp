#include "vantage/geometry/pose.hpp"

#include <cmath>

#include "vantage/geometry/angles.hpp"

namespace vantage {

Eigen::Isometry3d PlanarPose(double x, double y, double yaw_rad, double z) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  transform.translation() = Eigen::Vector3d(x, y, z);
  return transform;
}

double YawOf(const Eigen::Isometry3d& transform) {
  const Eigen::Vector3d x_axis = transform.rotation().col(0);
  return std::atan2(x_axis.y(), x_axis.x());
}

double TranslationDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double RotationAngleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::AngleAxisd delta(a.rotation().transpose() * b.rotation());
  return Degrees(std::abs(delta.angle()));
}

Eigen::Matrix3d SkewSymmetric(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace vantage
