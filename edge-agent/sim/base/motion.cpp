#include "sim/base/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vantage/geometry/pose.hpp"

namespace vantage::sim {

void MotionTimeline::Add(const MotionSegment& segment) {
  if (segment.duration_s < 0) throw std::invalid_argument("motion segment with a negative duration");
  if (segment.start_s < end_s() - 1e-9) throw std::invalid_argument("motion segment starts before the last one ends");
  segments_.push_back(segment);
}

PlanarMotion MotionTimeline::At(double time_s) const {
  // The last segment starting at or before time_s.
  const auto after = std::upper_bound(segments_.begin(), segments_.end(), time_s,
                                      [](double t, const MotionSegment& s) { return t < s.start_s; });
  PlanarMotion motion;
  if (after == segments_.begin()) {
    motion.pose = initial_;
    return motion;
  }
  const MotionSegment& segment = *std::prev(after);
  const double elapsed = time_s - segment.start_s;
  if (segment.duration_s <= 0 || elapsed >= segment.duration_s) {
    motion.pose = segment.to;
    return motion;
  }
  // s(τ) = τ − sin(2πτ)/2π: s and its first two derivatives are 0 at τ = 0, and s = 1, ṡ = s̈ = 0 at τ = 1.
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const double tau = elapsed / segment.duration_s, duration = segment.duration_s;
  const double s = tau - std::sin(kTwoPi * tau) / kTwoPi;
  const double s_dot = (1 - std::cos(kTwoPi * tau)) / duration;
  const double s_ddot = kTwoPi * std::sin(kTwoPi * tau) / (duration * duration);
  const Eigen::Vector3d delta(segment.to.x - segment.from.x, segment.to.y - segment.from.y,
                              std::remainder(segment.to.yaw_rad - segment.from.yaw_rad, 2 * std::numbers::pi));
  motion.pose = {segment.from.x + s * delta.x(), segment.from.y + s * delta.y(), segment.from.yaw_rad + s * delta.z()};
  motion.velocity = s_dot * delta;
  motion.acceleration = s_ddot * delta;
  return motion;
}

Eigen::Isometry3d MotionTimeline::PoseAt(double time_s) const {
  const drivers::Waypoint pose = At(time_s).pose;
  return PlanarPose(pose.x, pose.y, pose.yaw_rad);
}

}  // namespace vantage::sim
