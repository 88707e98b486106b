#include "vantage/thermal_model/plane_projection.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace vantage::thermal_model {

namespace {
// Planes steeper than this (|normal.z| below it) are walls for the frame: axis_u is horizontal, axis_v points up.
// Flatter ones take axis_u along world X so a slightly tilted floor keeps the frame a level floor has.
constexpr double kWallNormalZ = 0.9;
}  // namespace

PlaneFrame FrameOnPlane(const Eigen::Vector3d& normal, double offset_m, const Eigen::Vector3d& near) {
  PlaneFrame frame;
  const double length = normal.norm();
  frame.normal = length > 0.0 ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::UnitZ();
  const double offset = length > 0.0 ? offset_m / length : offset_m;
  frame.origin = near - (frame.normal.dot(near) - offset) * frame.normal;
  if (std::abs(frame.normal.z()) < kWallNormalZ) {
    frame.axis_u = Eigen::Vector3d::UnitZ().cross(frame.normal).normalized();
  } else {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    frame.axis_u = (x - x.dot(frame.normal) * frame.normal).normalized();
  }
  frame.axis_v = frame.normal.cross(frame.axis_u);
  return frame;
}

std::vector<Eigen::Vector2d> ProjectOntoPlane(const std::vector<Eigen::Vector3d>& points, const PlaneFrame& frame) {
  std::vector<Eigen::Vector2d> projected;
  projected.reserve(points.size());
  for (const Eigen::Vector3d& point : points) {
    const Eigen::Vector3d relative = point - frame.origin;
    projected.emplace_back(relative.dot(frame.axis_u), relative.dot(frame.axis_v));
  }
  return projected;
}

Eigen::Vector3d LiftFromPlane(const Eigen::Vector2d& uv, const PlaneFrame& frame) {
  return frame.origin + uv.x() * frame.axis_u + uv.y() * frame.axis_v;
}

}  // namespace vantage::thermal_model
