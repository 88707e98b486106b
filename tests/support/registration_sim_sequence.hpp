#pragma once

// A simulated scanning mission for registration tests and benchmarks: scan positions spread over a sim world's free
// floor, each within line of sight of an earlier one (so it can be registered against the map), the ray-cast scans
// from their true poses, and odometry priors off by a fixed translation and yaw in seeded random directions.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/imu_integration.hpp"
#include "vantage/geometry/point_cloud.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::registration::testing {

struct SimSequenceSettings {
  std::string world = "lab";
  std::uint64_t world_seed = 1;
  std::size_t scans = 8;
  double spacing_m = 2.2;  // least distance between scan positions
  double wall_clearance_m = 0.3;
  drivers::ScanSettings scan;
  double odometry_error_m = 0.4;
  double odometry_error_deg = 5.0;
  std::uint64_t seed = 11;
};

struct SimScan {
  Eigen::Isometry3d truth;  // scanner pose, world frame
  Eigen::Isometry3d prior;  // truth with odometry error
  PointCloud points;        // scanner frame
};

inline bool LineOfSight(const sim::RayCaster& caster, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  return !caster.Cast(a, d.normalized(), d.norm()).hit;
}

// Scan positions: cells of a 0.4 m grid where the base fits with clearance, from the world's start, each next one the
// nearest to the last that is seen from an earlier position and at least `spacing_m` from all; yaws vary so scans are
// not all axis-aligned.
inline std::vector<Eigen::Isometry3d> SequencePoses(const sim::World& world, const sim::RayCaster& caster,
                                                    const SimSequenceSettings& settings) {
  const sim::FloorGrid& floor = world.floor;
  const double max_x = floor.origin_x_m + floor.width * floor.resolution_m;
  const double max_y = floor.origin_y_m + floor.height * floor.resolution_m;
  const double h = settings.scan.scanner_height_m;
  std::vector<Eigen::Vector3d> candidates;
  const double step_m = 0.4;
  for (double x = floor.origin_x_m + step_m / 2; x < max_x; x += step_m) {
    for (double y = floor.origin_y_m + step_m / 2; y < max_y; y += step_m) {
      sim::Footprint footprint;
      footprint.clearance_m = settings.wall_clearance_m;
      if (sim::FootprintFree(world, x, y, 0.0, footprint)) candidates.emplace_back(x, y, h);
    }
  }
  std::mt19937_64 random(settings.seed);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::vector<Eigen::Vector3d> chosen = {Eigen::Vector3d(world.default_start.x, world.default_start.y, h)};
  while (chosen.size() < settings.scans) {
    std::size_t best = candidates.size();
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      bool seen = false;
      for (const Eigen::Vector3d& c : chosen) {
        const double d = (candidates[i] - c).norm();
        nearest = std::min(nearest, d);
        if (d < 2.5 * settings.spacing_m && LineOfSight(caster, c, candidates[i])) seen = true;
      }
      if (!seen || nearest < settings.spacing_m) continue;
      const double from_last = (candidates[i] - chosen.back()).norm();
      if (from_last < best_distance) {
        best_distance = from_last;
        best = i;
      }
    }
    if (best == candidates.size()) break;
    chosen.push_back(candidates[best]);
    candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(best));
  }
  std::vector<Eigen::Isometry3d> poses;
  for (const Eigen::Vector3d& p : chosen) poses.push_back(PlanarPose(p.x(), p.y(), yaw(random), p.z()));
  return poses;
}

inline Eigen::Isometry3d WithOdometryError(const Eigen::Isometry3d& truth, double error_m, double error_deg,
                                           std::mt19937_64& random) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const double direction = angle(random);
  const double sign = angle(random) < 0 ? -1.0 : 1.0;
  Eigen::Isometry3d prior = truth;
  prior.linear() = Eigen::AngleAxisd(sign * error_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) * truth.linear();
  prior.translation() += error_m * Eigen::Vector3d(std::cos(direction), std::sin(direction), 0.0);
  return prior;
}

inline std::vector<SimScan> MakeSimSequence(const sim::World& world, const sim::RayCaster& caster,
                                            const SimSequenceSettings& settings) {
  std::vector<SimScan> scans;
  std::mt19937_64 random(settings.seed + 1);
  sim::SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, settings.seed + 2);
  for (const Eigen::Isometry3d& truth : SequencePoses(world, caster, settings)) {
    SimScan scan;
    scan.truth = truth;
    scan.prior = WithOdometryError(truth, settings.odometry_error_m, settings.odometry_error_deg, random);
    scan.points = scanner.CaptureAt(truth, settings.scan).points;
    scans.push_back(std::move(scan));
  }
  return scans;
}

// A simulated IMU on the scanner (the simulator's driver does not exist yet): readings of the true motion of a leg
// between two scan poses, with constant biases and white noise, and a stretch at rest before the leg (the robot
// stands still for its scan) from which the biases are estimated.
struct SimImuSettings {
  double rate_hz = 100.0;
  double rest_s = 10.0;
  double speed_m_s = 0.3;
  double turn_rate_rad_s = 0.4;
  // A consumer MEMS unit: ≈ 0.2–0.3 °/s gyro bias, ≈ 5 mg accelerometer bias.
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d(0.004, -0.003, 0.005);
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d(0.05, -0.04, 0.03);
  double gyro_noise_rad_s = 0.003;  // per sample
  double accel_noise_m_s2 = 0.02;   // per sample
};

struct SimImuLeg {
  std::vector<ImuReading> at_rest;  // before the leg, at `from`
  std::vector<ImuReading> leg;      // from `from` to `to`, starting and ending at rest
  double duration_s = 0.0;
};

// Planar legs (the truth poses differ by a yaw and a translation): position and yaw follow a minimum-jerk profile,
// so velocity and acceleration are zero at both ends and the readings have closed forms.
inline SimImuLeg SimulateImuLeg(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                const SimImuSettings& settings, std::mt19937_64& random) {
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  const Eigen::Vector3d travel = to.translation() - from.translation();
  const Eigen::AngleAxisd turn(to.linear() * from.linear().transpose());
  const double yaw = turn.angle() * (turn.axis().z() < 0 ? -1.0 : 1.0);
  // A minimum-jerk profile peaks at 1.875 × its mean rate.
  const double duration_s =
      std::max(1.0, 1.875 * std::max(travel.norm() / settings.speed_m_s, std::abs(yaw) / settings.turn_rate_rad_s));
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto noisy = [&](const Eigen::Vector3d& v, const Eigen::Vector3d& bias, double sigma) {
    return Eigen::Vector3d(v + bias + sigma * Eigen::Vector3d(unit(random), unit(random), unit(random)));
  };
  const auto reading = [&](double t, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& omega_world,
                           const Eigen::Vector3d& acceleration_world) {
    ImuReading r;
    r.time_s = t;
    r.angular_velocity_rad_s =
        noisy(rotation.transpose() * omega_world, settings.gyro_bias_rad_s, settings.gyro_noise_rad_s);
    r.specific_force_m_s2 = noisy(rotation.transpose() * (acceleration_world - gravity), settings.accel_bias_m_s2,
                                  settings.accel_noise_m_s2);
    return r;
  };
  SimImuLeg out;
  out.duration_s = duration_s;
  const double dt = 1.0 / settings.rate_hz;
  const int rest_samples = static_cast<int>(settings.rest_s * settings.rate_hz);
  for (int i = 0; i < rest_samples; ++i) {
    out.at_rest.push_back(
        reading(i * dt - settings.rest_s, from.linear(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  }
  const int samples = static_cast<int>(std::ceil(duration_s * settings.rate_hz));
  for (int i = 0; i <= samples; ++i) {
    const double t = std::min(duration_s, i * dt);
    const double x = t / duration_s;
    const double s = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
    const double s_dot = 30.0 * x * x * (1.0 - x) * (1.0 - x) / duration_s;
    const double s_ddot = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (duration_s * duration_s);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(yaw * s, Eigen::Vector3d::UnitZ()) * from.linear();
    out.leg.push_back(reading(t, rotation, Eigen::Vector3d(0.0, 0.0, yaw * s_dot), travel * s_ddot));
  }
  return out;
}

}  // namespace vantage::registration::testing
