#include "vantage/wire/pose_conversion.hpp"

#include <cmath>

#include "vantage/geometry/settings_check.hpp"
#include "vantage/wire/codec.hpp"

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

std::optional<std::string> CheckPose(const v1::Pose& pose, std::string_view field) {
  const std::string name(field);
  SettingsCheck check;
  check.Range(name + ".x", pose.x(), -kMaxAbsCoordinateM, kMaxAbsCoordinateM, "m")
      .Range(name + ".y", pose.y(), -kMaxAbsCoordinateM, kMaxAbsCoordinateM, "m")
      .Range(name + ".z", pose.z(), -kMaxAbsCoordinateM, kMaxAbsCoordinateM, "m")
      .Range(name + ".qw", pose.qw(), -1.1, 1.1, "")
      .Range(name + ".qx", pose.qx(), -1.1, 1.1, "")
      .Range(name + ".qy", pose.qy(), -1.1, 1.1, "")
      .Range(name + ".qz", pose.qz(), -1.1, 1.1, "");
  if (check.error()) return check.error();
  const double norm = Eigen::Vector4d(pose.qw(), pose.qx(), pose.qy(), pose.qz()).norm();
  if (norm != 0.0 && std::abs(norm - 1.0) > 0.1) {
    return name + "'s quaternion has norm " + std::to_string(norm) + "; it must be a unit quaternion (or unset)";
  }
  return std::nullopt;
}

}  // namespace vantage
