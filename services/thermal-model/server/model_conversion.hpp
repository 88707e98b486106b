#pragma once

#include <string>

#include <Eigen/Geometry>

#include "vantage/thermal_model/plane.hpp"
#include "vantage/v1/thermal_model.pb.h"

namespace vantage::thermal_model {

// The library's planes to and from the wire's (the fields are the same; the label is an enum on both sides, UNSPECIFIED
// read as other).
v1::Plane ToProto(const Plane& plane);
Plane FromProto(const v1::Plane& plane);
v1::PlaneLabel ToProto(PlaneLabel label);
PlaneLabel FromProto(v1::PlaneLabel label);

v1::Vector3 ToVector(const Eigen::Vector3d& vector);
Eigen::Vector3d FromVector(const v1::Vector3& vector);

// A pose from outside as a transform, refused (std::invalid_argument naming `what`) unless every number is finite,
// the position within `max_coordinate_m` of the origin and the quaternion of unit length.
Eigen::Isometry3d CheckedPose(const v1::Pose& pose, const std::string& what, double max_coordinate_m = 1e5);

}  // namespace vantage::thermal_model
