#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "agent/imu_leg.hpp"
#include "agent/spool.hpp"
#include "agent/state_file.hpp"
#include "agent/thermal_sweep.hpp"
#include "drivers/base.hpp"
#include "drivers/imu.hpp"
#include "drivers/scan_presets.hpp"
#include "drivers/scanner.hpp"
#include "drivers/thermal_camera.hpp"
#include "sim/sensors/sim_thermal_camera_settings.hpp"
#include "vantage/v1/fleet.grpc.pb.h"
#include "vantage/v1/robot_gateway.grpc.pb.h"

namespace vantage::agent {

struct AgentSettings {
  std::string robot_name = "sim-1";
  // The robot's bearer token (a robot token of the mission service's admin API), sent with every call; never logged.
  std::string token;
  double next_task_deadline_s = 10.0;  // the long poll
  double call_deadline_s = 10.0;
  double upload_deadline_s = 120.0;
  double heartbeat_period_s = 3.0;
  double max_idle_s = 600.0;  // give up after this long without a task or an acknowledged upload
  // A fleet robot serves one mission after another (a calibration mission, then the scanning mission, ...): Run()
  // returns after this many missions are done; 0: it keeps serving until stopped or idle for max_idle_s.
  int max_missions = 0;
  double backoff_initial_s = 0.2;
  double backoff_max_s = 5.0;
  int permanent_failure_attempts = 5;  // a scan the cloud refuses this often for a non-transient reason is set aside
  drivers::ScanSettings default_scan;  // what a 0 in a task's scanner settings stands for
  // A resolution preset replaces the angular steps the task asks for; unset: the task's steps.
  std::optional<drivers::ResolutionPreset> preset;
  // Replayed scans were taken at one mast height whatever a task asks, and their priors round-trip only at it.
  std::optional<double> scanner_height_m;
  // False: the scan headers say 0 for the mast height (replayed scans whose mast nobody gave), and the cloud finds
  // the floor in the data; the height above still composes the odometry poses.
  bool scanner_height_known = true;
  // Sleep the drivers' simulated drive and scan durations, as the real robot would take them; off: run flat out.
  bool realtime = false;
  // Simulated step durations, one CSV row per scan taken (agent/step_times.hpp); empty: not written.
  std::filesystem::path step_times_path;
  // The thermal sweep after each scan, when the robot has a camera.
  ThermalSweepSettings thermal;
  // The simulated camera's sensor, intrinsics (fields of view), vignetting and noise; only the sim driver uses it.
  sim::SimThermalCameraSettings sim_camera;

  // Empty when every field is within its range; else the first one that is not, with its range and unit.
  std::optional<std::string> Validate() const;
};

// Empty when a sweep's settings are within their ranges and sweep no more directions than a scan may have points
// (kMaxScanPoints); else the first field that is not. For the agent's defaults and for every task's settings, which
// come from outside.
std::optional<std::string> CheckScanSettings(const drivers::ScanSettings& settings);

// The robot's side of stop-scan-plan-go: asks the mission service for a task, drives, scans (and, with a thermal
// camera, takes MoPATD's thermal sweep), spools, uploads.
// Every call may fail while the cloud restarts; the agent retries with backoff and carries on.
class Agent {
 public:
  Agent(AgentSettings settings, std::shared_ptr<grpc::Channel> channel, drivers::Base& base, drivers::Scanner& scanner,
        Spool& spool, StateFile& state, std::function<void()> after_drive = {}, drivers::Imu* imu = nullptr,
        drivers::ThermalCamera* camera = nullptr);
  ~Agent();

  // Serves missions: after one is done it waits for the robot's next. Returns 0 once max_missions are done or the
  // scanner has nothing left to scan (ends that mission), 3 when nothing happened for max_idle_s.
  int Run();

 private:
  enum class UploadOutcome { kComplete, kRetry, kRefused };

  bool EnsureRegistered();
  bool FlushSpool();
  bool UploadUntilAcknowledged(const std::filesystem::path& path);
  UploadOutcome TryUpload(const SpooledScan& scan, std::string& error);
  // False when the scanner has no scan left to give (a replay past its last recording).
  bool ExecuteScan(const v1::Task& task);
  void EndMissionWithoutData(const std::string& mission_id, const std::string& reason);
  // Empty when a scan task can be carried out: its scanner settings (as the robot would apply them), its path and
  // its frame are finite and in range; else what is wrong.
  std::optional<std::string> CheckTask(const v1::Task& task) const;
  drivers::ScanSettings EffectiveScanSettings(const v1::ScannerSettings& requested) const;

  void HeartbeatLoop();
  void MarkProgress();
  bool IdleTooLong() const;
  void Backoff(double& delay_s);

  AgentSettings settings_;
  std::unique_ptr<v1::RobotGateway::Stub> stub_;
  std::unique_ptr<v1::Fleet::Stub> fleet_;  // same server; only to end a mission the robot cannot continue
  drivers::Base& base_;
  drivers::Scanner& scanner_;
  Spool& spool_;
  StateFile& state_;
  std::function<void()> after_drive_;
  drivers::ThermalCamera* camera_;  // null: the robot has no thermal camera
  std::mt19937_64 uuid_rng_;
  // With an IMU, each scan carries the motion it measured since the robot's previous scan of the same mission.
  std::optional<ImuLeg> imu_leg_;
  std::string previous_scan_id_;
  std::string previous_mission_id_;
  // The last mission whose end the agent was told: the gateway holds the long poll until a newer one comes.
  std::string finished_mission_id_;
  std::string refused_mission_id_;  // a mission whose task this robot cannot carry out and could not end
  int missions_done_ = 0;

  std::chrono::steady_clock::time_point last_progress_;
  std::mutex mutex_;  // guards robot_id_ and odometry_pose_ for the heartbeat thread
  std::string robot_id_;
  Eigen::Isometry3d odometry_pose_ = Eigen::Isometry3d::Identity();
  std::condition_variable stop_heartbeat_;
  bool stopping_ = false;
  std::thread heartbeat_;
};

}  // namespace vantage::agent
