#include "sim/base/sim_base.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vantage/geometry/pose.hpp"

namespace vantage::sim {
namespace {

Eigen::Isometry3d ToIsometry(const drivers::Waypoint& pose) { return PlanarPose(pose.x, pose.y, pose.yaw_rad); }

drivers::Waypoint ToWaypoint(const Eigen::Isometry3d& pose) {
  return {pose.translation().x(), pose.translation().y(), YawOf(pose)};
}

double WrapAngle(double angle) { return std::remainder(angle, 2 * std::numbers::pi); }

// An odometry pose along the commanded path and how far along the path (m) it is.
struct PathSample {
  drivers::Waypoint odometry;
  double travelled_m;
  int primitive;  // which turn or straight stretch of the path the sample belongs to
};

// The motion a differential drive makes for the path: turn to face each waypoint, drive to it, finally turn to the
// last waypoint's heading; sampled every `step_m` along straight stretches and `turn_step_rad` in turns.
std::vector<PathSample> SamplePath(const drivers::Waypoint& start, const std::vector<drivers::Waypoint>& path,
                                   double step_m, double turn_step_rad, double skip_within_m) {
  std::vector<PathSample> samples;
  drivers::Waypoint pose = start;
  double travelled = 0.0;
  int primitive = -1;
  auto turn_to = [&](double yaw) {
    const double delta = WrapAngle(yaw - pose.yaw_rad);
    const int steps = static_cast<int>(std::ceil(std::abs(delta) / turn_step_rad));
    const double from = pose.yaw_rad;
    if (steps > 0) ++primitive;
    for (int i = 1; i <= steps; ++i) {
      pose.yaw_rad = from + delta * i / steps;
      samples.push_back({pose, travelled, primitive});
    }
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const drivers::Waypoint& target = path[i];
    const double dx = target.x - pose.x, dy = target.y - pose.y, length = std::hypot(dx, dy);
    // A waypoint (but the goal) this near is where the base already stands, as a planner's start cell is: driving
    // there would mean turning on a spot the base may just have backed away from.
    if (i + 1 < path.size() && length < skip_within_m) continue;
    if (length > 1e-3) {
      turn_to(std::atan2(dy, dx));
      const drivers::Waypoint from = pose;
      const int steps = static_cast<int>(std::ceil(length / step_m));
      ++primitive;
      for (int i = 1; i <= steps; ++i) {
        pose.x = from.x + dx * i / steps;
        pose.y = from.y + dy * i / steps;
        samples.push_back({pose, travelled + length * i / steps, primitive});
      }
      travelled += length;
    }
  }
  turn_to(path.back().yaw_rad);
  if (!samples.empty()) samples.back().odometry = path.back();  // exactly the commanded end
  return samples;
}

}  // namespace

SimBase::SimBase(const World& world, const drivers::Waypoint& true_start, std::uint64_t seed, SimBaseSettings settings)
    : world_(world), rng_(seed), settings_(settings), state_{{0.0, 0.0, 0.0}, true_start}, timeline_(true_start) {}

drivers::DriveResult SimBase::Drive(const std::vector<drivers::Waypoint>& path_in_odom) {
  drivers::DriveResult result;
  if (path_in_odom.empty()) return result;
  const double recovery_s = BackOffUntilFreeToTurn();
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  const std::vector<PathSample> samples =
      SamplePath(state_.odometry, path_in_odom, settings_.check_step_m, settings_.check_turn_step_deg * kDegToRad,
                 settings_.skip_waypoint_within_m);
  const double length_m = samples.empty() ? 0.0 : samples.back().travelled_m;

  const Eigen::Isometry3d odometry_start = ToIsometry(state_.odometry);
  const Eigen::Isometry3d true_start = ToIsometry(state_.truth);
  const Eigen::Isometry3d motion = odometry_start.inverse() * ToIsometry(path_in_odom.back());

  Eigen::Vector3d error(0, 0, 0);  // x, y, yaw at the end of the leg, in the base frame
  const double turned_deg = std::abs(YawOf(motion)) / kDegToRad;
  if (length_m >= settings_.still_leg_m || turned_deg > 0.5) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double magnitude =
        settings_.leg_error_min_m + unit(rng_) * (settings_.leg_error_max_m - settings_.leg_error_min_m);
    const double direction = 2 * std::numbers::pi * unit(rng_);
    const double yaw_deg = settings_.leg_yaw_error_min_deg +
                           unit(rng_) * (settings_.leg_yaw_error_max_deg - settings_.leg_yaw_error_min_deg);
    const double yaw_sign = unit(rng_) < 0.5 ? -1.0 : 1.0;
    error = {magnitude * std::cos(direction), magnitude * std::sin(direction), yaw_sign * yaw_deg * kDegToRad};
  }
  // The error builds up with the distance driven (turns count as a share of the leg when it has no length).
  auto truth_at = [&](const drivers::Waypoint& odometry, double fraction, double scale) {
    const Eigen::Vector3d e = scale * fraction * error;
    return ToWaypoint(true_start * odometry_start.inverse() * ToIsometry(odometry) * PlanarPose(e.x(), e.y(), e.z()));
  };
  auto free = [&](const drivers::Waypoint& pose) {
    return FootprintFree(world_, pose.x, pose.y, pose.yaw_rad, settings_.footprint);
  };
  // The base ends at the truth of the last accepted sample; the timeline gets one smooth move per turn or straight
  // stretch, as long as the odometry says it takes.
  std::vector<drivers::Waypoint> truths;  // of the accepted samples
  const double turn_rate_rad_s = settings_.turn_rate_deg_s * kDegToRad;
  auto finish = [&](std::size_t accepted) {
    double time = clock_s_, travelled = 0.0, move_s = 0.0;
    drivers::Waypoint from = state_.truth, odometry = state_.odometry;
    for (std::size_t i = 0; i < accepted; ++i) {
      const double step_m = samples[i].travelled_m - travelled;
      const double step_rad = std::abs(WrapAngle(samples[i].odometry.yaw_rad - odometry.yaw_rad));
      travelled = samples[i].travelled_m;
      odometry = samples[i].odometry;
      move_s += step_m / settings_.speed_m_s + step_rad / turn_rate_rad_s;
      if (i + 1 == accepted || samples[i + 1].primitive != samples[i].primitive) {
        timeline_.Add({time, move_s, from, truths[i]});
        time += move_s;
        move_s = 0.0;
        from = truths[i];
      }
    }
    if (accepted > 0) {
      state_.odometry = samples[accepted - 1].odometry;
      state_.truth = truths[accepted - 1];
    }
    result.distance_m = travelled;
    result.duration_s = time - clock_s_ + recovery_s;
    clock_s_ = time;
  };

  // The leg's error is shrunk (to none at worst) where the full error would put the footprint into something: the
  // simulated base has no local obstacle avoidance, which a real one uses to the same end. Only a commanded path that
  // itself collides stops the base short.
  if (samples.empty()) return result;  // already there
  for (double scale : {1.0, 0.8, 0.6, 0.4, 0.2, 0.0}) {
    truths.clear();
    std::size_t blocked = samples.size();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double fraction = length_m > 0 ? samples[i].travelled_m / length_m
                                           : static_cast<double>(i + 1) / static_cast<double>(samples.size());
      const drivers::Waypoint truth = truth_at(samples[i].odometry, fraction, scale);
      if (!free(truth)) {
        blocked = i;
        break;
      }
      truths.push_back(truth);
    }
    const bool clear = blocked == samples.size();
    if (clear) {
      finish(samples.size());
      return result;
    }
    if (scale == 0.0) {
      result.reached = false;
      finish(blocked);
      return result;
    }
  }
  return result;
}

double SimBase::BackOffUntilFreeToTurn() {
  const auto free_to_turn = [&](const drivers::Waypoint& pose) {
    for (int step = 0; step < 24; ++step) {
      if (!FootprintFree(world_, pose.x, pose.y, pose.yaw_rad + step * std::numbers::pi / 12.0, settings_.footprint))
        return false;
    }
    return true;
  };
  if (free_to_turn(state_.truth)) return 0.0;
  // Like a real base's recovery: straight back (or forward) along its heading, in small steps, until it can turn.
  // Wheel odometry measures the move, so odometry and truth move alike.
  const double step_m = settings_.check_step_m;
  for (double direction : {-1.0, 1.0}) {
    for (double distance = step_m; distance <= settings_.max_back_off_m + 1e-9; distance += step_m) {
      const auto moved = [&](const drivers::Waypoint& pose, double d) {
        return drivers::Waypoint{pose.x + direction * d * std::cos(pose.yaw_rad),
                                 pose.y + direction * d * std::sin(pose.yaw_rad), pose.yaw_rad};
      };
      const drivers::Waypoint truth = moved(state_.truth, distance);
      if (!FootprintFree(world_, truth.x, truth.y, truth.yaw_rad, settings_.footprint)) break;
      if (!free_to_turn(truth)) continue;
      const double duration_s = distance / settings_.speed_m_s;
      timeline_.Add({clock_s_, duration_s, state_.truth, truth});
      clock_s_ += duration_s;
      state_.truth = truth;
      state_.odometry = moved(state_.odometry, distance);
      return duration_s;
    }
  }
  return 0.0;
}

void SimBase::Wait(double duration_s) { clock_s_ += std::max(0.0, duration_s); }

void SimBase::SetState(const State& state) {
  state_ = state;
  timeline_ = MotionTimeline(state.truth);
  clock_s_ = 0.0;
}

Eigen::Isometry3d SimBase::OdometryPose() const { return ToIsometry(state_.odometry); }

Eigen::Isometry3d SimBase::TruePose() const { return ToIsometry(state_.truth); }

}  // namespace vantage::sim
