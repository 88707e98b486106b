#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "drivers/base.hpp"

namespace vantage::sim {

// A planar pose and its time derivatives, world frame: (x, y, yaw), (ẋ, ẏ, yaw rate), (ẍ, ÿ, yaw acceleration).
struct PlanarMotion {
  drivers::Waypoint pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

// One move between two planar poses that starts and ends at rest with zero acceleration: a raised-cosine speed
// profile (peak twice the mean), so an IMU riding along sees finite, smooth accelerations. Yaw goes the short way.
struct MotionSegment {
  double start_s = 0.0;
  double duration_s = 0.0;
  drivers::Waypoint from;
  drivers::Waypoint to;
};

// The true motion of a base over time: at rest at `initial` until the first segment, between segments at the last
// one's end, and after the last.
class MotionTimeline {
 public:
  explicit MotionTimeline(const drivers::Waypoint& initial = {}) : initial_(initial) {}

  // Segments must come in time order, each starting at or after the previous one's end.
  void Add(const MotionSegment& segment);
  PlanarMotion At(double time_s) const;
  Eigen::Isometry3d PoseAt(double time_s) const;
  // When the last segment ends (0 when there is none).
  double end_s() const { return segments_.empty() ? 0.0 : segments_.back().start_s + segments_.back().duration_s; }

 private:
  drivers::Waypoint initial_;
  std::vector<MotionSegment> segments_;
};

}  // namespace vantage::sim
