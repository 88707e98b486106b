#pragma once

#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"

namespace vantage::thermal_model {

// A frame on the plane normal · x = offset_m with its origin at the projection of `near` and axis_u horizontal when
// the plane is not (so walls' polygons read upright); deterministic for the same plane.
PlaneFrame FrameOnPlane(const Eigen::Vector3d& normal, double offset_m, const Eigen::Vector3d& near);
// The points projected onto the plane along its normal (which removes their scatter across it), in the frame's (u, v).
std::vector<Eigen::Vector2d> ProjectOntoPlane(const std::vector<Eigen::Vector3d>& points, const PlaneFrame& frame);
Eigen::Vector3d LiftFromPlane(const Eigen::Vector2d& uv, const PlaneFrame& frame);

}  // namespace vantage::thermal_model
