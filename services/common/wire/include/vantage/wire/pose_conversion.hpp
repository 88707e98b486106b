#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "vantage/v1/geometry.pb.h"

namespace vantage {

// The wire's pose (translation + unit quaternion, with its frame's name) to and from the geometry library's transform.
Eigen::Isometry3d ToIsometry(const v1::Pose& pose);
// Empty when a pose from outside can be used: every number finite, the translation within kMaxAbsCoordinateM, and
// the quaternion unset (all zero, which ToIsometry reads as the identity) or of norm 1 within 10 % (ToIsometry
// normalizes it); else what is wrong, under `field`.
std::optional<std::string> CheckPose(const v1::Pose& pose, std::string_view field);
v1::Pose ToProto(const Eigen::Isometry3d& transform, const std::string& frame);

}  // namespace vantage
