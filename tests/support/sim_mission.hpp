#pragma once

// A whole simulated mission in-process, for the NBV benchmark and the reachability test: scan with the simulated
// scanner at the true pose, insert into the occupancy map, plan (both phases), drive the planned path (true pose:
// this measures the planner, not registration), repeat until the planner stops or a scan cap.

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/nbv/phases.hpp"

namespace vantage::nbv::testing {

struct SimMissionSettings {
  PhasedSettings planner;
  drivers::ScanSettings scan;  // fov is set per phase
  std::uint32_t max_scans = 30;
  std::uint64_t scanner_seed = 1;
};

struct SimStep {
  int scan = 0;                      // 1-based
  Phase phase = Phase::kStructural;  // the phase the scan was taken in
  drivers::Waypoint pose;            // where it was taken (true pose)
  PointCloud world_points;           // the scan in the world frame (emptied by callers that keep only figures)
  double insert_time_s = 0.0;
  double insert_resolution_m = 0.0;
  double plan_time_s = 0.0;           // the whole planning call, including a rebuild at a phase switch
  PhasedPlan plan;                    // planned after this scan
  double leg_length_m = 0.0;          // the path driven after it
  const OccupancyMap* map = nullptr;  // the mission's map as planned on (valid during the callback only)
};

inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs the mission, calling `on_step` after every scan is planned (before the robot drives). Returns the steps.
inline std::vector<SimStep> RunSimMission(const sim::World& world, const sim::RayCaster& caster,
                                          const SimMissionSettings& settings,
                                          const std::function<void(SimStep&)>& on_step = {}) {
  drivers::Waypoint pose = world.default_start;
  sim::SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, settings.scanner_seed);
  OccupancyMap map(OccupancyMapSettings{settings.planner.structural.resolution_m});
  Phase phase = Phase::kStructural;
  std::vector<SimStep> steps;
  for (std::uint32_t scan = 1; scan <= settings.max_scans; ++scan) {
    SimStep step;
    step.scan = static_cast<int>(scan);
    step.phase = phase;
    step.pose = pose;
    const PhaseSettings& phase_settings = phase == Phase::kMep ? settings.planner.mep : settings.planner.structural;
    drivers::ScanSettings scan_settings = settings.scan;
    scan_settings.fov_min_deg = phase_settings.fov_min_deg;
    scan_settings.fov_max_deg = phase_settings.fov_max_deg;
    const Eigen::Isometry3d base =
        Eigen::Translation3d(pose.x, pose.y, 0.0) * Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d scanner_pose = drivers::ScannerPoseOnBase(base, scan_settings.scanner_height_m);
    const drivers::Scan captured = scanner.CaptureAt(scanner_pose, scan_settings);
    step.world_points = Transformed(captured.points, scanner_pose);

    const auto insert_start = std::chrono::steady_clock::now();
    map.InsertScan(step.world_points, scanner_pose.translation(), scan_settings.max_range_m);
    step.insert_time_s = SecondsSince(insert_start);
    step.insert_resolution_m = map.resolution_m();

    PhasedSettings planner = settings.planner;
    planner.common.scanner_height_m = scan_settings.scanner_height_m;
    planner.common.max_range_m = scan_settings.max_range_m;
    planner.common.min_range_m = scan_settings.min_range_m;
    planner.common.scan_step_deg = std::max(scan_settings.horizontal_step_deg, scan_settings.vertical_step_deg);
    planner.common.max_scans = settings.max_scans;
    const auto plan_start = std::chrono::steady_clock::now();
    step.plan = PlanPhased(map, {pose.x, pose.y, pose.yaw_rad}, phase, planner);
    step.plan_time_s = SecondsSince(plan_start);
    step.leg_length_m = step.plan.plan.stop ? 0.0 : step.plan.plan.path_length_m;
    step.map = &map;
    if (on_step) on_step(step);
    const bool done = step.plan.mission_complete;
    if (!done) {
      phase = step.plan.phase;
      pose = {step.plan.plan.next_pose.x, step.plan.plan.next_pose.y, step.plan.plan.next_pose.yaw_rad};
    }
    steps.push_back(std::move(step));
    if (done) break;
  }
  return steps;
}

// The yaw of each leg of a path and sample points every `spacing_m` along it, for collision checks.
struct PathSample {
  Eigen::Vector2d xy;
  double yaw_rad;
};
inline std::vector<PathSample> SamplePath(const std::vector<Eigen::Vector2d>& path, double spacing_m) {
  std::vector<PathSample> samples;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d leg = path[i] - path[i - 1];
    const double yaw = std::atan2(leg.y(), leg.x());
    const int count = std::max(1, static_cast<int>(std::ceil(leg.norm() / spacing_m)));
    for (int k = 0; k <= count; ++k) samples.push_back({path[i - 1] + leg * (static_cast<double>(k) / count), yaw});
  }
  return samples;
}

}  // namespace vantage::nbv::testing
