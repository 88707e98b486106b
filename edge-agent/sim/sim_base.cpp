#include "sim/sim_base.hpp"

#include <cmath>
#include <numbers>

#include "vantage/common/pose.hpp"

namespace vantage::sim {
namespace {

Eigen::Isometry3d ToIsometry(const drivers::Waypoint& pose) { return PlanarPose(pose.x, pose.y, pose.yaw_rad); }

drivers::Waypoint ToWaypoint(const Eigen::Isometry3d& pose) {
  return {pose.translation().x(), pose.translation().y(), YawOf(pose)};
}

}  // namespace

SimBase::SimBase(const World& world, const drivers::Waypoint& true_start, std::uint64_t seed, SimBaseSettings settings)
    : world_(world), rng_(seed), settings_(settings), state_{{0.0, 0.0, 0.0}, true_start} {}

drivers::DriveResult SimBase::Drive(const std::vector<drivers::Waypoint>& path_in_odom) {
  drivers::DriveResult result;
  if (path_in_odom.empty()) return result;
  drivers::Waypoint previous = state_.odometry;
  for (const drivers::Waypoint& waypoint : path_in_odom) {
    result.distance_m += std::hypot(waypoint.x - previous.x, waypoint.y - previous.y);
    previous = waypoint;
  }

  const Eigen::Isometry3d odometry_start = ToIsometry(state_.odometry);
  const Eigen::Isometry3d odometry_end = ToIsometry(path_in_odom.back());
  const Eigen::Isometry3d motion = odometry_start.inverse() * odometry_end;
  const Eigen::Isometry3d true_start = ToIsometry(state_.truth);

  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
  const double turned_deg = std::abs(YawOf(motion)) * 180.0 / std::numbers::pi;
  if (result.distance_m >= settings_.still_leg_m || turned_deg > 0.5) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double magnitude =
        settings_.leg_error_min_m + unit(rng_) * (settings_.leg_error_max_m - settings_.leg_error_min_m);
    const double direction = 2 * std::numbers::pi * unit(rng_);
    const double yaw_deg = settings_.leg_yaw_error_min_deg +
                           unit(rng_) * (settings_.leg_yaw_error_max_deg - settings_.leg_yaw_error_min_deg);
    const double yaw_sign = unit(rng_) < 0.5 ? -1.0 : 1.0;
    error = PlanarPose(magnitude * std::cos(direction), magnitude * std::sin(direction),
                       yaw_sign * yaw_deg * std::numbers::pi / 180.0);
  }

  // Shrink the error until the true pose is collision-free; if even the exact commanded pose collides, stay put.
  const Eigen::Vector3d error_translation = error.translation();
  const double error_yaw = YawOf(error);
  for (double scale : {1.0, 0.8, 0.6, 0.4, 0.2, 0.0}) {
    const Eigen::Isometry3d scaled =
        PlanarPose(scale * error_translation.x(), scale * error_translation.y(), scale * error_yaw);
    const drivers::Waypoint truth = ToWaypoint(true_start * motion * scaled);
    if (FootprintFree(world_, truth.x, truth.y, truth.yaw_rad, settings_.footprint)) {
      state_.truth = truth;
      state_.odometry = path_in_odom.back();
      return result;
    }
  }
  result.reached = false;
  result.distance_m = 0.0;
  return result;
}

Eigen::Isometry3d SimBase::OdometryPose() const { return ToIsometry(state_.odometry); }

Eigen::Isometry3d SimBase::TruePose() const { return ToIsometry(state_.truth); }

}  // namespace vantage::sim
