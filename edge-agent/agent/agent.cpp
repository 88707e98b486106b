#include "agent/agent.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "agent/step_times.hpp"
#include "agent/uuid.hpp"
#include "vantage/auth/grpc_auth.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/geometry/settings_check.hpp"
#include "vantage/rpc/retry.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::agent {
namespace {

using Clock = std::chrono::steady_clock;

std::chrono::system_clock::time_point DeadlineIn(double seconds) {
  return std::chrono::system_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
}

// Codes that mean "the cloud is restarting or busy", as opposed to "the cloud will never take this": the shared
// retryable codes, and those a gateway killed mid-call answers with (the robot retries for as long as it runs, so it
// errs on the side of trying again).
bool IsTransient(grpc::StatusCode code) {
  return IsRetryable(code) || code == grpc::StatusCode::INTERNAL || code == grpc::StatusCode::UNKNOWN ||
         code == grpc::StatusCode::CANCELLED;
}

double Seconds(Clock::duration duration) { return std::chrono::duration<double>(duration).count(); }

void SleepSeconds(double seconds) {
  if (seconds > 0) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long long>(seconds * 1e6)));
}

}  // namespace

Agent::Agent(AgentSettings settings, std::shared_ptr<grpc::Channel> channel, drivers::Base& base,
             drivers::Scanner& scanner, Spool& spool, StateFile& state, std::function<void()> after_drive,
             drivers::Imu* imu, drivers::ThermalCamera* camera)
    : settings_(std::move(settings)),
      stub_(v1::RobotGateway::NewStub(channel)),
      fleet_(v1::Fleet::NewStub(channel)),
      base_(base),
      scanner_(scanner),
      spool_(spool),
      state_(state),
      after_drive_(std::move(after_drive)),
      camera_(camera),
      uuid_rng_(std::random_device{}()),
      last_progress_(Clock::now()),
      odometry_pose_(base.OdometryPose()) {
  if (imu != nullptr) imu_leg_.emplace(*imu);
}

Agent::~Agent() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  stop_heartbeat_.notify_all();
  if (heartbeat_.joinable()) heartbeat_.join();
}

int Agent::Run() {
  if (!EnsureRegistered()) return 3;
  heartbeat_ = std::thread([this] { HeartbeatLoop(); });
  // Scans spooled before a restart go up first: they were taken, the cloud may be waiting for them.
  if (!FlushSpool()) return 3;

  double delay_s = settings_.backoff_initial_s;
  while (true) {
    if (IdleTooLong()) {
      spdlog::error("no task for {:.0f} s, giving up", settings_.max_idle_s);
      return 3;
    }
    v1::NextTaskRequest request;
    request.set_robot_id(robot_id_);
    request.set_last_scan_sequence(static_cast<std::uint32_t>(std::stoul(state_.Get("last_scan_sequence", "0"))));
    request.set_finished_mission_id(finished_mission_id_);
    grpc::ClientContext context;
    auth::AttachToken(context, settings_.token);
    context.set_deadline(DeadlineIn(settings_.next_task_deadline_s));
    v1::Task task;
    const grpc::Status status = stub_->NextTask(&context, request, &task);
    if (!status.ok()) {
      if (status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) continue;  // the long poll ran out: ask again
      spdlog::warn("robot={} NextTask failed ({}): {}", robot_id_, static_cast<int>(status.error_code()),
                   status.error_message());
      if (status.error_code() == grpc::StatusCode::NOT_FOUND && state_.Has("robot_id")) {
        // The cloud no longer knows this robot (a fresh database): register again.
        state_.Set("robot_id", "");
        if (!EnsureRegistered()) return 3;
      }
      Backoff(delay_s);
      continue;
    }
    delay_s = settings_.backoff_initial_s;
    switch (task.kind()) {
      case v1::Task::KIND_DONE:
        if (task.mission_id() == finished_mission_id_) {
          // Not news (a gateway that does not hold the poll for the next mission): ask again a little later.
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
          break;
        }
        finished_mission_id_ = task.mission_id();
        ++missions_done_;
        MarkProgress();
        spdlog::info("event=mission_done mission={} reason=\"{}\" missions_done={}", task.mission_id(), task.reason(),
                     missions_done_);
        std::printf("mission %s done (%s)\n", task.mission_id().c_str(), task.reason().c_str());
        std::fflush(stdout);
        if (settings_.max_missions > 0 && missions_done_ >= settings_.max_missions) return 0;
        break;
      case v1::Task::KIND_SCAN:
        if (task.mission_id() == refused_mission_id_) {
          // Refused and not ended: no progress, so an agent left with only this mission gives up at max_idle_s.
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
          break;
        }
        MarkProgress();
        if (const std::optional<std::string> invalid = CheckTask(task)) {
          // Carried out, such a task would crash or exhaust the robot; the mission ends with the reason instead.
          spdlog::error("event=task_refused mission={} sequence={} reason=\"{}\"", task.mission_id(),
                        task.scan_sequence(), *invalid);
          refused_mission_id_ = task.mission_id();
          EndMissionWithoutData(task.mission_id(), "the robot cannot carry out its task: " + *invalid);
          break;
        }
        if (!ExecuteScan(task)) {
          EndMissionWithoutData(task.mission_id(), "the scanner has no scan left");
          return 0;
        }
        break;
      case v1::Task::KIND_WAIT:
      case v1::Task::KIND_UNSPECIFIED:
      default:
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        break;
    }
  }
}

bool Agent::EnsureRegistered() {
  std::string stored = state_.Get("robot_id");
  double delay_s = settings_.backoff_initial_s;
  while (stored.empty()) {
    if (IdleTooLong()) return false;
    v1::RegisterRobotRequest request;
    request.set_name(settings_.robot_name);
    v1::RegisterRobotResponse response;
    grpc::ClientContext context;
    auth::AttachToken(context, settings_.token);
    context.set_deadline(DeadlineIn(settings_.call_deadline_s));
    const grpc::Status status = stub_->RegisterRobot(&context, request, &response);
    if (status.ok() && !response.robot_id().empty()) {
      stored = response.robot_id();
      state_.Set("robot_id", stored);
      state_.Save();
      MarkProgress();
      spdlog::info("event=robot_registered robot={} name={}", stored, settings_.robot_name);
      break;
    }
    spdlog::warn("RegisterRobot failed: {}", status.ok() ? "empty robot id" : status.error_message());
    Backoff(delay_s);
  }
  std::lock_guard lock(mutex_);
  robot_id_ = stored;
  std::printf("robot %s (%s)\n", robot_id_.c_str(), settings_.robot_name.c_str());
  std::fflush(stdout);
  return true;
}

bool Agent::FlushSpool() {
  for (const std::filesystem::path& path : spool_.Pending()) {
    if (!UploadUntilAcknowledged(path)) return false;
  }
  return true;
}

bool Agent::ExecuteScan(const v1::Task& task) {
  // 1. Drive: the path is in the mission frame; the base takes odometry-frame waypoints.
  const Eigen::Isometry3d odom_from_mission = ToIsometry(task.odom_from_mission());
  const double yaw_offset = YawOf(odom_from_mission);
  std::vector<drivers::Waypoint> path;
  for (const v1::Pose2D& waypoint : task.path()) {
    const Eigen::Vector3d odom = odom_from_mission * Eigen::Vector3d(waypoint.x(), waypoint.y(), 0.0);
    path.push_back({odom.x(), odom.y(), waypoint.yaw_rad() + yaw_offset});
  }
  const auto drive_start = Clock::now();
  if (imu_leg_) imu_leg_->Start(base_.OdometryPose());
  const drivers::DriveResult drive = base_.Drive(path);
  const std::optional<Eigen::Isometry3d> imu_motion = imu_leg_ ? imu_leg_->Finish() : std::nullopt;
  if (!drive.reached) spdlog::warn("mission={} the base stopped short of the last waypoint", task.mission_id());
  if (after_drive_) after_drive_();
  const double drive_wall_s = Seconds(Clock::now() - drive_start);
  if (settings_.realtime) SleepSeconds(drive.duration_s);
  {
    std::lock_guard lock(mutex_);
    odometry_pose_ = base_.OdometryPose();
  }

  // 2. Scan with the task's settings.
  const drivers::ScanSettings scan_settings = EffectiveScanSettings(task.scanner());
  const auto scan_start = Clock::now();
  drivers::Scan scan;
  try {
    scan = scanner_.Capture(scan_settings);
  } catch (const std::out_of_range& exhausted) {
    // A replay scanner past its last recording: there is nothing more this robot can scan.
    spdlog::info("event=scanner_exhausted mission={} sequence={} reason=\"{}\"", task.mission_id(),
                 task.scan_sequence(), exhausted.what());
    return false;
  }
  const double scan_wall_s = Seconds(Clock::now() - scan_start);

  // 3. MoPATD's 360° thermal sweep, the robot standing where it scanned.
  SpooledScan spooled;
  ThermalSweep sweep = camera_ != nullptr && settings_.thermal.enabled
                           ? TakeThermalSweep(*camera_, settings_.thermal, scan.duration_s)
                           : ThermalSweep{};
  if (camera_ != nullptr && settings_.thermal.enabled && task.flat_target_shot()) {
    AddFlatTargetShot(*camera_, settings_.thermal, scan.duration_s + sweep.duration_s, sweep);
  }
  spooled.thermal_shots = sweep.shots;
  base_.StandStill(scan.duration_s + sweep.duration_s);
  if (settings_.realtime) SleepSeconds(scan.duration_s + sweep.duration_s);

  // 4. Header, chunks and shots, spooled before the first byte goes out.
  spooled.chunks = PackChunks(scan.points);
  v1::ScanHeader& header = spooled.header;
  header.set_scan_id(RandomUuid(uuid_rng_));
  header.set_robot_id(robot_id_);
  header.set_mission_id(task.mission_id());
  header.set_sequence(task.scan_sequence());
  *header.mutable_odometry_pose() =
      ToProto(drivers::ScannerPoseOnBase(base_.OdometryPose(), scan_settings.scanner_height_m), "odom");
  if (scan.true_pose_world) *header.mutable_true_pose() = ToProto(*scan.true_pose_world, "world");
  if (imu_motion && previous_mission_id_ == task.mission_id() && !previous_scan_id_.empty()) {
    *header.mutable_imu_motion() = ToProto(*imu_motion, "scan:" + previous_scan_id_);
    header.set_imu_motion_from_scan_id(previous_scan_id_);
  }
  previous_scan_id_ = header.scan_id();
  previous_mission_id_ = task.mission_id();
  v1::ScannerSettings& scanner = *header.mutable_scanner();
  scanner.set_horizontal_step_deg(scan_settings.horizontal_step_deg);
  scanner.set_vertical_step_deg(scan_settings.vertical_step_deg);
  scanner.set_fov_min_deg(scan_settings.fov_min_deg);
  scanner.set_fov_max_deg(scan_settings.fov_max_deg);
  scanner.set_min_range_m(scan_settings.min_range_m);
  scanner.set_max_range_m(scan_settings.max_range_m);
  scanner.set_scanner_height_m(settings_.scanner_height_known ? scan_settings.scanner_height_m : 0.0);
  header.set_chunk_count(static_cast<std::uint32_t>(spooled.chunks.size()));
  header.set_point_count(scan.points.size());
  header.set_thermal_shot_count(static_cast<std::uint32_t>(spooled.thermal_shots.size()));
  const std::filesystem::path path_on_disk = spool_.Write(spooled);
  // Durations: *_s are the drivers' simulated times (what the robot would spend), *_wall_s what the computer took.
  spdlog::info(
      "event=scan_spooled scan={} mission={} sequence={} points={} drove_m={:.3f} reached={} drive_s={:.1f} "
      "scan_s={:.1f} drive_wall_s={:.3f} scan_wall_s={:.3f}",
      header.scan_id(), header.mission_id(), header.sequence(), header.point_count(), drive.distance_m, drive.reached,
      drive.duration_s, scan.duration_s, drive_wall_s, scan_wall_s);
  std::printf(
      "scan %u: %zu points, %.1f s simulated (%.2f s computed); %zu thermal shots, %.1f s simulated (%.2f s "
      "computed); drove %.2f m, %.1f s simulated%s\n",
      task.scan_sequence(), scan.points.size(), scan.duration_s, scan_wall_s, sweep.shots.size(), sweep.duration_s,
      sweep.wall_s, drive.distance_m, drive.duration_s, drive.reached ? "" : " (stopped short)");
  std::fflush(stdout);
  if (!settings_.step_times_path.empty()) {
    try {
      AppendStepTimes(settings_.step_times_path,
                      {task.scan_sequence(), header.scan_id(), header.point_count(), drive.distance_m, drive.duration_s,
                       drive.reached, scan.duration_s, drive_wall_s, scan_wall_s});
    } catch (const std::exception& error) {
      spdlog::warn("{}", error.what());  // a report file must not stop the mission
    }
  }

  // 5. Upload until acknowledged.
  UploadUntilAcknowledged(path_on_disk);
  return true;
}

void Agent::EndMissionWithoutData(const std::string& mission_id, const std::string& reason) {
  // The robot gateway has no call for "this robot can scan no more", so the mission is ended through the fleet API
  // of the same server: aborted, with everything taken so far stored and registered.
  spdlog::info("event=mission_end_requested mission={} reason=\"{}\"", mission_id, reason);
  double delay_s = settings_.backoff_initial_s;
  for (int attempt = 0; attempt < settings_.permanent_failure_attempts; ++attempt) {
    v1::GetMissionRequest request;
    request.set_mission_id(mission_id);
    v1::Mission mission;
    grpc::ClientContext context;
    auth::AttachToken(context, settings_.token);
    context.set_deadline(DeadlineIn(settings_.call_deadline_s));
    const grpc::Status status = fleet_->AbortMission(&context, request, &mission);
    if (status.ok()) {
      std::printf("mission %s ended: %s (state %s)\n", mission_id.c_str(), reason.c_str(),
                  v1::MissionState_Name(mission.state()).c_str());
      std::fflush(stdout);
      return;
    }
    spdlog::warn("mission={} AbortMission failed: {}", mission_id, status.error_message());
    if (!IsTransient(status.error_code())) break;
    Backoff(delay_s);
  }
  std::printf("mission %s: %s; the mission could not be ended from here\n", mission_id.c_str(), reason.c_str());
  std::fflush(stdout);
}

bool Agent::UploadUntilAcknowledged(const std::filesystem::path& path) {
  SpooledScan scan;
  try {
    scan = spool_.Read(path);
  } catch (const std::exception& error) {
    spdlog::error("unreadable spool file set aside: {}", error.what());
    spool_.Reject(path);
    return true;
  }
  std::size_t bytes = 0;
  for (const auto& chunk : scan.chunks) bytes += chunk.data().size();
  double delay_s = settings_.backoff_initial_s;
  int refusals = 0;
  const auto start = Clock::now();
  while (true) {
    std::string error;
    const auto attempt_start = Clock::now();
    const UploadOutcome outcome = TryUpload(scan, error);
    if (outcome == UploadOutcome::kComplete) {
      spool_.Remove(path);
      state_.Set("last_scan_sequence", std::to_string(scan.header.sequence()));
      state_.Set("mission_id", scan.header.mission_id());
      state_.Save();
      MarkProgress();
      spdlog::info("event=scan_acknowledged scan={} mission={} sequence={} chunks={} bytes={} upload_s={:.3f}",
                   scan.header.scan_id(), scan.header.mission_id(), scan.header.sequence(), scan.chunks.size(), bytes,
                   Seconds(Clock::now() - attempt_start));
      std::printf("scan %u uploaded: %zu chunks, %.1f MB, %.2f s (%.2f s since the first attempt)\n",
                  scan.header.sequence(), scan.chunks.size(), static_cast<double>(bytes) / 1e6,
                  Seconds(Clock::now() - attempt_start), Seconds(Clock::now() - start));
      std::fflush(stdout);
      return true;
    }
    spdlog::warn("mission={} scan={} upload failed: {}", scan.header.mission_id(), scan.header.scan_id(), error);
    if (outcome == UploadOutcome::kRefused && ++refusals >= settings_.permanent_failure_attempts) {
      spdlog::error("mission={} scan={} refused {} times, set aside in {}", scan.header.mission_id(),
                    scan.header.scan_id(), refusals, (spool_.directory() / "rejected").string());
      spool_.Reject(path);
      return true;
    }
    if (IdleTooLong()) return false;
    Backoff(delay_s);
  }
}

Agent::UploadOutcome Agent::TryUpload(const SpooledScan& scan, std::string& error) {
  grpc::ClientContext context;
  auth::AttachToken(context, settings_.token);
  context.set_deadline(DeadlineIn(settings_.upload_deadline_s));
  v1::UploadScanResponse response;
  auto writer = stub_->UploadScan(&context, &response);
  for (std::size_t i = 0; i < UploadMessageCount(scan); ++i) {
    if (!writer->Write(UploadMessage(scan, i))) break;  // the stream broke; Finish says why
  }
  writer->WritesDone();
  const grpc::Status status = writer->Finish();
  if (status.ok()) {
    if (response.complete()) return UploadOutcome::kComplete;
    error = "acknowledged " + std::to_string(response.chunks_stored()) + " of " +
            std::to_string(scan.header.chunk_count()) + " chunks and " +
            std::to_string(response.thermal_shots_stored()) + " of " +
            std::to_string(scan.header.thermal_shot_count()) + " thermal shots, not complete";
    return UploadOutcome::kRetry;
  }
  error = status.error_message() + " (code " + std::to_string(static_cast<int>(status.error_code())) + ")";
  return IsTransient(status.error_code()) ? UploadOutcome::kRetry : UploadOutcome::kRefused;
}

std::optional<std::string> Agent::CheckTask(const v1::Task& task) const {
  if (const auto error = CheckScanSettings(EffectiveScanSettings(task.scanner()))) {
    return "the scanner settings (with this robot's defaults): " + *error;
  }
  if (const auto error = CheckPose(task.odom_from_mission(), "odom_from_mission")) return error;
  constexpr int kMaxWaypoints = 100'000;
  if (task.path_size() > kMaxWaypoints) {
    return "the path has " + std::to_string(task.path_size()) + " waypoints, more than " +
           std::to_string(kMaxWaypoints);
  }
  SettingsCheck check;
  for (int i = 0; i < task.path_size() && !check.error(); ++i) {
    const std::string name = "path[" + std::to_string(i) + "]";
    check.Range(name + ".x", task.path(i).x(), -kMaxAbsCoordinateM, kMaxAbsCoordinateM, "m")
        .Range(name + ".y", task.path(i).y(), -kMaxAbsCoordinateM, kMaxAbsCoordinateM, "m")
        .Range(name + ".yaw_rad", task.path(i).yaw_rad(), -1000.0, 1000.0, "rad");
  }
  return check.error();
}

drivers::ScanSettings Agent::EffectiveScanSettings(const v1::ScannerSettings& requested) const {
  drivers::ScanSettings settings = settings_.default_scan;
  auto take = [](double value, double& into) {
    if (value != 0.0) into = value;
  };
  take(requested.horizontal_step_deg(), settings.horizontal_step_deg);
  take(requested.vertical_step_deg(), settings.vertical_step_deg);
  take(requested.min_range_m(), settings.min_range_m);
  take(requested.max_range_m(), settings.max_range_m);
  take(requested.scanner_height_m(), settings.scanner_height_m);
  if (settings_.preset) settings = drivers::WithPreset(settings, *settings_.preset);
  if (settings_.scanner_height_m) settings.scanner_height_m = *settings_.scanner_height_m;
  // A field of view is given as a pair; 0…0 means unset, while e.g. 0…90 is a real request.
  if (requested.fov_min_deg() != 0.0 || requested.fov_max_deg() != 0.0) {
    settings.fov_min_deg = requested.fov_min_deg();
    settings.fov_max_deg = requested.fov_max_deg();
  }
  return settings;
}

void Agent::HeartbeatLoop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    v1::HeartbeatRequest request;
    request.set_robot_id(robot_id_);
    *request.mutable_odometry_pose() = ToProto(odometry_pose_, "odom");
    lock.unlock();
    grpc::ClientContext context;
    auth::AttachToken(context, settings_.token);
    context.set_deadline(DeadlineIn(std::min(settings_.call_deadline_s, settings_.heartbeat_period_s)));
    v1::HeartbeatResponse response;
    const grpc::Status status = stub_->Heartbeat(&context, request, &response);
    if (!status.ok()) spdlog::debug("heartbeat failed: {}", status.error_message());
    lock.lock();
    stop_heartbeat_.wait_for(lock, std::chrono::milliseconds(static_cast<long>(settings_.heartbeat_period_s * 1000)),
                             [this] { return stopping_; });
  }
}

void Agent::MarkProgress() { last_progress_ = Clock::now(); }

bool Agent::IdleTooLong() const { return Seconds(Clock::now() - last_progress_) > settings_.max_idle_s; }

void Agent::Backoff(double& delay_s) {
  std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<long>(delay_s * 1000)));
  delay_s = NextBackoff(delay_s, settings_.backoff_max_s);
}

}  // namespace vantage::agent
