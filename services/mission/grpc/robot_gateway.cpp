#include "mission/grpc/robot_gateway.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>

#include <spdlog/spdlog.h>

#include "mission/lib/state_machine.hpp"
#include "mission/lib/task_pose.hpp"
#include "vantage/auth/grpc_auth.hpp"
#include "vantage/geometry/settings_check.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::mission {
namespace {

grpc::Status Error(grpc::StatusCode code, const std::string& message) { return grpc::Status(code, message); }

// A header's numbers come from the robot and go on to the store and the services, which must never see a NaN:
// poses finite and in range, scanner settings as a scanner could have them (0: not reported).
std::optional<std::string> CheckHeaderNumbers(const v1::ScanHeader& header) {
  for (const auto& [pose, field] :
       {std::pair{&header.odometry_pose(), "odometry_pose"}, std::pair{&header.true_pose(), "true_pose"},
        std::pair{&header.imu_motion(), "imu_motion"}}) {
    if (std::optional<std::string> invalid = CheckPose(*pose, field)) return invalid;
  }
  const v1::ScannerSettings& scanner = header.scanner();
  SettingsCheck check;
  check.Range("scanner.horizontal_step_deg", scanner.horizontal_step_deg(), 0.0, 10.0, "deg")
      .Range("scanner.vertical_step_deg", scanner.vertical_step_deg(), 0.0, 10.0, "deg")
      .Range("scanner.fov_min_deg", scanner.fov_min_deg(), -90.0, 90.0, "deg")
      .Range("scanner.fov_max_deg", scanner.fov_max_deg(), -90.0, 90.0, "deg")
      .Range("scanner.min_range_m", scanner.min_range_m(), 0.0, 1000.0, "m")
      .Range("scanner.max_range_m", scanner.max_range_m(), 0.0, 1000.0, "m")
      .Range("scanner.scanner_height_m", scanner.scanner_height_m(), 0.0, 10.0, "m");
  return check.error();
}

// The robot a call is about is the token's. A message may name it (the agent does) but not another one.
grpc::Status CheckSameRobot(const auth::Principal& caller, const std::string& claimed_robot_id) {
  const std::string& robot_id = caller.robot_id;
  if (!claimed_robot_id.empty() && claimed_robot_id != robot_id) {
    return Error(grpc::StatusCode::PERMISSION_DENIED, "the token is robot " + robot_id + "'s, the call names robot '" +
                                                          claimed_robot_id + "'; a robot speaks only for itself");
  }
  return grpc::Status::OK;
}

}  // namespace

RobotGateway::RobotGateway(Store& store, ChangeNotifier& notifier, const auth::Authenticator& authenticator,
                           RobotGatewaySettings settings)
    : store_(store), notifier_(notifier), authenticator_(authenticator), settings_(std::move(settings)) {}

grpc::Status RobotGateway::RegisterRobot(grpc::ServerContext* context, const v1::RegisterRobotRequest* request,
                                         v1::RegisterRobotResponse* response) {
  const auth::Authorization authorization =
      auth::AuthorizeCall(*context, authenticator_, {auth::Role::kRobot, auth::Role::kAdmin});
  if (!authorization) return auth::StatusOf(authorization);
  if (authorization.caller->role == auth::Role::kRobot) {
    // A robot's token already says which robot it is; registering only tells the agent its id.
    const std::optional<v1::Robot> robot = store_.GetRobot(authorization.caller->robot_id);
    if (!robot) return Error(grpc::StatusCode::NOT_FOUND, "the token's robot no longer exists");
    if (!request->name().empty() && request->name() != robot->name()) {
      return Error(grpc::StatusCode::PERMISSION_DENIED,
                   "the token is robot '" + robot->name() + "''s, not '" + request->name() + "''s");
    }
    response->set_robot_id(robot->robot_id());
    return grpc::Status::OK;
  }
  if (request->name().empty()) return Error(grpc::StatusCode::INVALID_ARGUMENT, "robot name is empty");
  const v1::Robot robot = store_.RegisterRobot(request->name());
  response->set_robot_id(robot.robot_id());
  spdlog::info("event=robot_registered robot={} name={} by_token={}", robot.robot_id(), robot.name(),
               authorization.caller->token_id);
  return grpc::Status::OK;
}

grpc::Status RobotGateway::Heartbeat(grpc::ServerContext* context, const v1::HeartbeatRequest* request,
                                     v1::HeartbeatResponse*) {
  const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kRobot});
  if (!authorization) return auth::StatusOf(authorization);
  if (grpc::Status refused = CheckSameRobot(*authorization.caller, request->robot_id()); !refused.ok()) return refused;
  const std::string& robot_id = authorization.caller->robot_id;
  if (std::optional<std::string> invalid = CheckPose(request->odometry_pose(), "odometry_pose")) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, *invalid);
  }
  if (!store_.Heartbeat(robot_id, request->odometry_pose())) {
    return Error(grpc::StatusCode::NOT_FOUND, "robot " + robot_id + " is not registered");
  }
  return grpc::Status::OK;
}

grpc::Status RobotGateway::CheckHeader(const v1::ScanHeader& header, bool& already_complete,
                                       v1::UploadScanResponse& response) {
  already_complete = false;
  if (header.scan_id().empty()) return Error(grpc::StatusCode::INVALID_ARGUMENT, "scan header has no scan_id");
  const std::optional<v1::Mission> mission = store_.GetMission(header.mission_id());
  if (!mission) return Error(grpc::StatusCode::NOT_FOUND, "mission '" + header.mission_id() + "' does not exist");
  if (mission->robot_id() != header.robot_id()) {
    return Error(grpc::StatusCode::PERMISSION_DENIED, "mission " + mission->mission_id() + " belongs to robot " +
                                                          mission->robot_id() + ", not to '" + header.robot_id() + "'");
  }
  const std::optional<StoredScanStatus> stored = store_.FindScan(header.scan_id());
  if (stored) {
    if (stored->header.mission_id() != header.mission_id()) {
      return Error(grpc::StatusCode::FAILED_PRECONDITION,
                   "scan " + header.scan_id() + " belongs to mission " + stored->header.mission_id());
    }
    if (stored->complete) {
      already_complete = true;
      response.set_scan_id(header.scan_id());
      response.set_chunks_stored(stored->chunks_stored);
      response.set_thermal_shots_stored(stored->thermal_shots_stored);
      response.set_complete(true);
      return grpc::Status::OK;
    }
  }
  if (!AcceptsUploads(mission->state())) {
    return Error(grpc::StatusCode::FAILED_PRECONDITION,
                 "mission " + mission->mission_id() + " is " + StateName(mission->state()) + ", not expecting a scan");
  }
  const std::uint32_t expected = store_.ExpectedSequence(mission->mission_id());
  const std::uint32_t sequence = stored ? stored->header.sequence() : header.sequence();
  if (sequence != expected) {
    return Error(grpc::StatusCode::FAILED_PRECONDITION, "scan " + header.scan_id() + " has sequence " +
                                                            std::to_string(sequence) + ", mission expects " +
                                                            std::to_string(expected));
  }
  const UploadLimits& limits = settings_.limits;
  if (header.chunk_count() == 0) return Error(grpc::StatusCode::INVALID_ARGUMENT, "scan header has chunk_count 0");
  if (const std::optional<std::string> invalid = CheckHeaderNumbers(header)) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, "scan " + header.scan_id() + ": " + *invalid);
  }
  if (header.chunk_count() > limits.max_chunks_per_scan) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, "scan has " + std::to_string(header.chunk_count()) +
                                                         " chunks, the limit is " +
                                                         std::to_string(limits.max_chunks_per_scan));
  }
  if (header.point_count() > limits.max_points_per_scan) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, "scan has " + std::to_string(header.point_count()) +
                                                         " points, the limit is " +
                                                         std::to_string(limits.max_points_per_scan));
  }
  if (header.thermal_shot_count() > limits.max_thermal_shots_per_scan) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, "scan has " + std::to_string(header.thermal_shot_count()) +
                                                         " thermal shots, the limit is " +
                                                         std::to_string(limits.max_thermal_shots_per_scan));
  }
  return grpc::Status::OK;
}

grpc::Status RobotGateway::CheckThermalShot(const v1::ScanHeader& header, const v1::UploadScanRequest& message) const {
  const std::string where = "thermal shot " + std::to_string(message.shot_index()) + " of scan " + header.scan_id();
  if (message.has_chunk()) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, where + ": a message carries a chunk or a thermal shot, not both");
  }
  if (message.shot_index() >= header.thermal_shot_count()) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, where + ": index out of range, the scan has " +
                                                         std::to_string(header.thermal_shot_count()) + " shots");
  }
  try {
    DecodeThermalShot(message.thermal_shot(), settings_.limits.max_pixels_per_thermal_shot);
  } catch (const CodecError& error) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, where + ": " + error.what());
  }
  return grpc::Status::OK;
}

grpc::Status RobotGateway::CheckChunk(const v1::ScanHeader& header, const v1::UploadScanRequest& message,
                                      std::uint64_t& points_so_far) const {
  const UploadLimits& limits = settings_.limits;
  const std::string where = "chunk " + std::to_string(message.chunk_index()) + " of scan " + header.scan_id();
  if (message.chunk_index() >= header.chunk_count()) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT,
                 where + ": index out of range, the scan has " + std::to_string(header.chunk_count()) + " chunks");
  }
  if (message.chunk().point_count() > limits.max_points_per_chunk) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, where + " has " + std::to_string(message.chunk().point_count()) +
                                                         " points, the limit is " +
                                                         std::to_string(limits.max_points_per_chunk));
  }
  points_so_far += message.chunk().point_count();
  if (points_so_far > limits.max_points_per_scan) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, "scan " + header.scan_id() + " exceeds the limit of " +
                                                         std::to_string(limits.max_points_per_scan) + " points");
  }
  try {
    UnpackCloud(message.chunk(), limits.max_points_per_chunk);
  } catch (const CodecError& error) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, where + ": " + error.what());
  }
  return grpc::Status::OK;
}

bool RobotGateway::TakeUploadSlot(const std::string& robot_id) {
  const std::lock_guard lock(uploads_mutex_);
  std::uint32_t& uploads = uploads_in_progress_[robot_id];
  if (uploads >= settings_.limits.max_concurrent_uploads_per_robot) return false;
  ++uploads;
  return true;
}

void RobotGateway::GiveBackUploadSlot(const std::string& robot_id) {
  const std::lock_guard lock(uploads_mutex_);
  if (--uploads_in_progress_[robot_id] == 0) uploads_in_progress_.erase(robot_id);
}

grpc::Status RobotGateway::UploadScan(grpc::ServerContext* context, grpc::ServerReader<v1::UploadScanRequest>* reader,
                                      v1::UploadScanResponse* response) {
  // Checked before a message is read: an unauthorized stream is not even looked at.
  const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kRobot});
  if (!authorization) return auth::StatusOf(authorization);
  const std::string& robot_id = authorization.caller->robot_id;
  if (!TakeUploadSlot(robot_id)) {
    return Error(grpc::StatusCode::RESOURCE_EXHAUSTED,
                 "robot " + robot_id + " already has " +
                     std::to_string(settings_.limits.max_concurrent_uploads_per_robot) +
                     " uploads in progress, the most it may; try again when one has ended");
  }
  struct SlotGivenBack {  // however the upload ends
    RobotGateway& gateway;
    const std::string& robot_id;
    ~SlotGivenBack() { gateway.GiveBackUploadSlot(robot_id); }
  } slot{*this, robot_id};
  v1::UploadScanRequest message;
  if (!reader->Read(&message)) return Error(grpc::StatusCode::INVALID_ARGUMENT, "upload stream has no messages");
  if (!message.has_header()) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, "the first message of an upload must carry the scan header");
  }
  if (grpc::Status refused = CheckSameRobot(*authorization.caller, message.header().robot_id()); !refused.ok()) {
    return refused;
  }
  v1::ScanHeader header = message.header();
  header.set_robot_id(authorization.caller->robot_id);  // what is stored is the token's robot, whatever the header said
  bool already_complete = false;
  if (grpc::Status status = CheckHeader(header, already_complete, *response); !status.ok()) {
    spdlog::warn("event=upload_rejected mission={} scan={} code={} reason=\"{}\"", header.mission_id(),
                 header.scan_id(), static_cast<int>(status.error_code()), status.error_message());
    return status;
  }
  if (already_complete) {
    // A re-send of a stored scan: the robot missed the acknowledgement. Drain the stream, answer what is stored.
    while (reader->Read(&message)) {
    }
    spdlog::info("event=upload_repeated mission={} scan={}", header.mission_id(), header.scan_id());
    return grpc::Status::OK;
  }

  // Every chunk and shot is decoded and checked before anything of the stream is written (bad input changes
  // nothing).
  std::map<std::uint32_t, v1::PackedCloud> chunks;
  std::map<std::uint32_t, v1::ThermalShot> shots;
  std::uint64_t points = 0, bytes = 0;
  do {
    bytes += message.ByteSizeLong();
    if (bytes > settings_.limits.max_bytes_per_scan) {
      const grpc::Status status =
          Error(grpc::StatusCode::INVALID_ARGUMENT,
                "scan " + header.scan_id() + " is larger than " + std::to_string(settings_.limits.max_bytes_per_scan) +
                    " bytes, the most the services take in one call; take it with coarser steps");
      spdlog::warn("event=upload_rejected mission={} scan={} code={} reason=\"{}\"", header.mission_id(),
                   header.scan_id(), static_cast<int>(status.error_code()), status.error_message());
      return status;
    }
    if (message.has_thermal_shot()) {
      if (grpc::Status status = CheckThermalShot(header, message); !status.ok()) {
        spdlog::warn("event=upload_rejected mission={} scan={} code={} reason=\"{}\"", header.mission_id(),
                     header.scan_id(), static_cast<int>(status.error_code()), status.error_message());
        return status;
      }
      shots.emplace(message.shot_index(), std::move(*message.mutable_thermal_shot()));
      continue;
    }
    if (!message.has_chunk()) continue;
    if (grpc::Status status = CheckChunk(header, message, points); !status.ok()) {
      spdlog::warn("event=upload_rejected mission={} scan={} code={} reason=\"{}\"", header.mission_id(),
                   header.scan_id(), static_cast<int>(status.error_code()), status.error_message());
      return status;
    }
    chunks.emplace(message.chunk_index(), std::move(*message.mutable_chunk()));
  } while (reader->Read(&message));
  if (context->IsCancelled()) return Error(grpc::StatusCode::CANCELLED, "upload cancelled; nothing stored");

  try {
    const StoreScanResult result = store_.StoreScan(header, chunks, shots);
    response->set_scan_id(header.scan_id());
    response->set_chunks_stored(result.chunks_stored);
    response->set_thermal_shots_stored(result.thermal_shots_stored);
    response->set_complete(result.complete);
    if (result.newly_complete) notifier_.Notify();
    spdlog::info(
        "event=scan_upload mission={} scan={} sequence={} chunks_stored={}/{} thermal_shots_stored={}/{} complete={}",
        header.mission_id(), header.scan_id(), header.sequence(), result.chunks_stored, header.chunk_count(),
        result.thermal_shots_stored, header.thermal_shot_count(), result.complete);
  } catch (const store::Conflict& error) {
    return Error(grpc::StatusCode::FAILED_PRECONDITION, error.what());
  } catch (const store::Invalid& error) {
    return Error(grpc::StatusCode::INVALID_ARGUMENT, error.what());
  } catch (const TransitionError& error) {
    return Error(grpc::StatusCode::FAILED_PRECONDITION, error.what());
  } catch (const store::Concurrent&) {
    return Error(grpc::StatusCode::ABORTED, "another upload of this mission's scan " +
                                                std::to_string(header.sequence()) + " committed first; ask NextTask");
  } catch (const store::Unavailable& error) {
    return Error(grpc::StatusCode::UNAVAILABLE, std::string("database unreachable, nothing stored: ") + error.what());
  }
  return grpc::Status::OK;
}

v1::Task RobotGateway::CurrentTask(const std::string& robot_id, const std::string& finished_mission_id) {
  v1::Task task;
  const std::optional<v1::Mission> mission = store_.CurrentMissionOfRobot(robot_id);
  if (!mission) {
    task.set_kind(v1::Task::KIND_WAIT);
    task.set_reason("no mission for this robot yet");
    return task;
  }
  task.set_mission_id(mission->mission_id());
  task.set_mission_state(mission->state());
  if (IsTerminal(mission->state()) && mission->mission_id() == finished_mission_id) {
    task.set_kind(v1::Task::KIND_WAIT);
    task.set_reason("mission " + StateName(mission->state()) + "; waiting for this robot's next mission");
    return task;
  }
  if (IsTerminal(mission->state())) {
    task.set_kind(v1::Task::KIND_DONE);
    task.set_reason(mission->stop_reason().empty() ? "mission " + StateName(mission->state()) : mission->stop_reason());
    return task;
  }
  if (!AcceptsUploads(mission->state()) || store_.NextUnregisteredScan(mission->mission_id())) {
    task.set_kind(v1::Task::KIND_WAIT);
    task.set_reason("mission is " + StateName(mission->state()));
    return task;
  }
  const std::uint32_t sequence = store_.ExpectedSequence(mission->mission_id());
  task.set_kind(v1::Task::KIND_SCAN);
  task.set_scan_sequence(sequence);
  *task.mutable_scanner() = ScannerSettingsFor(mission->settings(), mission->phase(), settings_.defaults);
  task.set_reason(sequence == 1 ? "first scan at the start position" : "next best view");
  task.set_flat_target_shot(mission->settings().kind() == v1::MISSION_KIND_CALIBRATION);
  if (const std::optional<StoredPlan> plan = store_.LatestPlan(mission->mission_id());
      plan && plan->plan.after_scan() + 1 == sequence && !plan->plan.stop()) {
    *task.mutable_path() = plan->plan.path();
    if (plan->kind == "rescan") task.set_reason("the last scan failed registration; rescan nearer the registered map");
  }
  const std::vector<RegisteredScan> registered = store_.RegisteredScans(mission->mission_id());
  if (!registered.empty()) *task.mutable_odom_from_mission() = OdomFromMission(registered.back());
  if (mission->state() != v1::MISSION_STATE_SCANNING) {
    store_.TransitionMission(mission->mission_id(), v1::MISSION_STATE_SCANNING,
                             "robot told to take scan " + std::to_string(sequence));
    task.set_mission_state(v1::MISSION_STATE_SCANNING);
    notifier_.Notify();
  }
  return task;
}

grpc::Status RobotGateway::NextTask(grpc::ServerContext* context, const v1::NextTaskRequest* request,
                                    v1::Task* response) {
  const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kRobot});
  if (!authorization) return auth::StatusOf(authorization);
  if (grpc::Status refused = CheckSameRobot(*authorization.caller, request->robot_id()); !refused.ok()) return refused;
  const std::string& robot_id = authorization.caller->robot_id;
  if (!store_.GetRobot(robot_id)) {
    return Error(grpc::StatusCode::NOT_FOUND, "robot '" + robot_id + "' is not registered");
  }
  using Clock = std::chrono::system_clock;
  // Answer a little before the caller's deadline so the WAIT reaches it instead of DEADLINE_EXCEEDED.
  Clock::time_point until = Clock::now() + settings_.max_long_poll;
  const Clock::time_point caller_deadline = context->deadline() - std::chrono::milliseconds(300);
  if (caller_deadline < until) until = caller_deadline;
  try {
    for (;;) {
      const std::uint64_t seen = notifier_.Version();
      *response = CurrentTask(robot_id, request->finished_mission_id());
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      if (response->kind() != v1::Task::KIND_WAIT || left.count() <= 0 || context->IsCancelled()) break;
      notifier_.WaitForChange(seen, std::min(left, settings_.poll_interval));
    }
  } catch (const TransitionError& error) {
    return Error(grpc::StatusCode::FAILED_PRECONDITION, error.what());
  } catch (const store::Conflict& error) {
    return Error(grpc::StatusCode::FAILED_PRECONDITION, error.what());
  } catch (const store::Unavailable& error) {
    return Error(grpc::StatusCode::UNAVAILABLE, std::string("database unreachable: ") + error.what());
  }
  return grpc::Status::OK;
}

}  // namespace vantage::mission
