#pragma once

#include <Eigen/Geometry>

namespace vantage {

// A planar pose (x, y, yaw) at height z, as a 3D transform.
Eigen::Isometry3d PlanarPose(double x, double y, double yaw_rad, double z = 0.0);
double YawOf(const Eigen::Isometry3d& transform);
// [v]×: the matrix with [v]× w = v × w.
Eigen::Matrix3d SkewSymmetric(const Eigen::Vector3d& v);

// Translation (m) and rotation (deg) between two poses, for error reports.
double TranslationDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
double RotationAngleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace vantage
