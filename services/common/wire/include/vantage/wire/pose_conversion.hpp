#pragma once

#include <string>

#include <Eigen/Geometry>

#include "vantage/v1/geometry.pb.h"

namespace vantage {

// The wire's pose (translation + unit quaternion, with its frame's name) to and from the geometry library's transform.
Eigen::Isometry3d ToIsometry(const v1::Pose& pose);
v1::Pose ToProto(const Eigen::Isometry3d& transform, const std::string& frame);

}  // namespace vantage
