#include "vantage/wire/pose_conversion.hpp"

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

}  // namespace vantage
