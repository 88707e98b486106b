#pragma once

#include <cstdint>
#include <random>

#include "drivers/base.hpp"
#include "sim/base/motion.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

// How wrong the odometry is at the end of each Drive (one leg between two scan positions): BIMBot reports 20–40 cm
// and a few degrees.
struct SimBaseSettings {
  Footprint footprint;
  double leg_error_min_m = 0.20;
  double leg_error_max_m = 0.40;
  double leg_yaw_error_min_deg = 1.0;
  double leg_yaw_error_max_deg = 3.0;
  double still_leg_m = 0.01;  // a leg shorter than this is no motion and gets no error
  // How finely the path is checked for collisions: along straight stretches and in turns on the spot.
  double check_step_m = 0.05;
  double check_turn_step_deg = 5.0;
  double speed_m_s = 0.4;  // a cautious indoor speed for a Volta
  double turn_rate_deg_s = 30.0;
  double max_back_off_m = 0.5;          // how far the base backs (or creeps forward) out of a spot where it cannot turn
  double skip_waypoint_within_m = 0.1;  // waypoints (but the goal) nearer than this count as reached
};

// A differential-drive base in a simulated world. It turns on the spot to face each waypoint, drives straight to it,
// and at the last one turns to its heading. Odometry reports exactly the commanded poses; the true pose gets a seeded
// error per leg that grows along the path. The footprint is checked against the world along the whole true path. An
// error that would make the base hit something is shrunk (a real base's local obstacle avoidance does as much); where
// the commanded path itself collides the base stops at the last free pose and reports the path as not reached. A base
// that stands where it cannot turn backs off first (BackOffUntilFreeToTurn).
class SimBase : public drivers::Base {
 public:
  // The odometry frame starts at the base's start pose (odometry pose = identity there).
  SimBase(const World& world, const drivers::Waypoint& true_start, std::uint64_t seed, SimBaseSettings settings = {});

  drivers::DriveResult Drive(const std::vector<drivers::Waypoint>& path_in_odom) override;
  Eigen::Isometry3d OdometryPose() const override;
  void StandStill(double duration_s) override { Wait(duration_s); }
  Eigen::Isometry3d TruePose() const;

  // The planar state, so a restarted simulator carries on where the robot really is.
  struct State {
    drivers::Waypoint odometry;
    drivers::Waypoint truth;
  };
  State GetState() const { return state_; }
  // Also restarts the clock and the timeline at the new true pose.
  void SetState(const State& state);

  // Simulated time: each Drive moves along the timeline from the current clock and advances it by the drive's
  // duration; Wait lets time pass at rest (a scan). Sensors riding on the base (SimImu, SimLidar) read the timeline,
  // and should not be read past clock_s(): the motion after it is not decided yet.
  double clock_s() const { return clock_s_; }
  void Wait(double duration_s);
  const MotionTimeline& true_motion() const { return timeline_; }

 private:
  // Moves the base straight back or forward (up to max_back_off_m) when its footprint cannot turn where it stands;
  // returns the time it took (0 when it could already turn, or found no such spot).
  double BackOffUntilFreeToTurn();

  const World& world_;
  std::mt19937_64 rng_;
  SimBaseSettings settings_;
  State state_;
  MotionTimeline timeline_;
  double clock_s_ = 0.0;
};

}  // namespace vantage::sim
