#include "vantage/common/pose.hpp"

#include <cmath>
#include <numbers>

namespace vantage {

Eigen::Isometry3d ToIsometry(const v1::Pose& pose) {
  Eigen::Quaterniond q(pose.qw(), pose.qx(), pose.qy(), pose.qz());
  // An unset pose arrives as all zeros: read it as the identity rather than a degenerate rotation.
  if (q.squaredNorm() < 1e-12) q = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = q.normalized().toRotationMatrix();
  transform.translation() = Eigen::Vector3d(pose.x(), pose.y(), pose.z());
  return transform;
}

v1::Pose ToProto(const Eigen::Isometry3d& transform, const std::string& frame) {
  const Eigen::Quaterniond q(transform.rotation());
  v1::Pose pose;
  pose.set_x(transform.translation().x());
  pose.set_y(transform.translation().y());
  pose.set_z(transform.translation().z());
  pose.set_qw(q.w());
  pose.set_qx(q.x());
  pose.set_qy(q.y());
  pose.set_qz(q.z());
  pose.set_frame(frame);
  return pose;
}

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
  return std::abs(delta.angle()) * 180.0 / std::numbers::pi;
}

Eigen::Matrix3d SkewSymmetric(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace vantage
