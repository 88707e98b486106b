#include "mission/grpc/fleet_service.hpp"

#include <spdlog/spdlog.h>

#include "mission/lib/combined_cloud.hpp"
#include "mission/lib/state_machine.hpp"
#include "vantage/wire/codec.hpp"

namespace vantage::mission {
namespace {

grpc::Status MissionNotFound(const std::string& mission_id) {
  return grpc::Status(grpc::StatusCode::NOT_FOUND, "mission '" + mission_id + "' does not exist");
}

}  // namespace

FleetService::FleetService(Store& store, ChangeNotifier& notifier, FleetSettings settings)
    : store_(store), notifier_(notifier), settings_(std::move(settings)) {}

grpc::Status FleetService::ListRobots(grpc::ServerContext*, const v1::ListRobotsRequest*,
                                      v1::ListRobotsResponse* response) {
  for (v1::Robot& robot : store_.ListRobots()) *response->add_robots() = std::move(robot);
  return grpc::Status::OK;
}

grpc::Status FleetService::GetRobot(grpc::ServerContext*, const v1::GetRobotRequest* request, v1::Robot* response) {
  std::optional<v1::Robot> robot = store_.GetRobot(request->robot_id());
  if (!robot) return grpc::Status(grpc::StatusCode::NOT_FOUND, "robot '" + request->robot_id() + "' does not exist");
  *response = std::move(*robot);
  return grpc::Status::OK;
}

grpc::Status FleetService::CreateMission(grpc::ServerContext*, const v1::CreateMissionRequest* request,
                                         v1::Mission* response) {
  if (!store_.GetRobot(request->robot_id())) {
    return grpc::Status(grpc::StatusCode::NOT_FOUND, "robot '" + request->robot_id() + "' does not exist");
  }
  const v1::MissionSettings settings = WithDefaults(request->settings(), settings_.defaults);
  if (const std::optional<std::string> invalid = Validate(settings, settings_.defaults)) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "mission settings are invalid: " + *invalid);
  }
  *response = store_.CreateMission(request->robot_id(), request->name(), settings);
  notifier_.Notify();
  spdlog::info("event=mission_created mission={} robot={} name=\"{}\"", response->mission_id(), response->robot_id(),
               response->name());
  return grpc::Status::OK;
}

grpc::Status FleetService::GetMission(grpc::ServerContext*, const v1::GetMissionRequest* request,
                                      v1::Mission* response) {
  std::optional<v1::Mission> mission = store_.GetMission(request->mission_id());
  if (!mission) return MissionNotFound(request->mission_id());
  *response = std::move(*mission);
  return grpc::Status::OK;
}

grpc::Status FleetService::ListMissions(grpc::ServerContext*, const v1::ListMissionsRequest* request,
                                        v1::ListMissionsResponse* response) {
  for (v1::Mission& mission : store_.ListMissions(request->robot_id())) *response->add_missions() = std::move(mission);
  return grpc::Status::OK;
}

grpc::Status FleetService::AbortMission(grpc::ServerContext*, const v1::GetMissionRequest* request,
                                        v1::Mission* response) {
  if (!store_.GetMission(request->mission_id())) return MissionNotFound(request->mission_id());
  try {
    *response = store_.TransitionMission(request->mission_id(), v1::MISSION_STATE_ABORTED, "aborted by an operator");
  } catch (const TransitionError& error) {
    return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, error.what());
  }
  notifier_.Notify();
  spdlog::info("event=mission_aborted mission={}", request->mission_id());
  return grpc::Status::OK;
}

grpc::Status FleetService::ListScans(grpc::ServerContext*, const v1::GetMissionRequest* request,
                                     v1::ListScansResponse* response) {
  if (!store_.GetMission(request->mission_id())) return MissionNotFound(request->mission_id());
  for (v1::ScanRecord& scan : store_.ListScans(request->mission_id())) *response->add_scans() = std::move(scan);
  return grpc::Status::OK;
}

grpc::Status FleetService::ListPlans(grpc::ServerContext*, const v1::GetMissionRequest* request,
                                     v1::ListPlansResponse* response) {
  if (!store_.GetMission(request->mission_id())) return MissionNotFound(request->mission_id());
  for (v1::Plan& plan : store_.ListPlans(request->mission_id())) *response->add_plans() = std::move(plan);
  return grpc::Status::OK;
}

grpc::Status FleetService::GetPlanes(grpc::ServerContext*, const v1::GetMissionRequest* request,
                                     v1::PlaneModel* response) {
  if (!store_.GetMission(request->mission_id())) return MissionNotFound(request->mission_id());
  std::optional<v1::PlaneModel> stored = store_.LatestPlaneModel(request->mission_id());
  if (stored) *response = std::move(*stored);
  // Before the first scan was modelled: an empty model, in the frame every model is in.
  response->set_mission_id(request->mission_id());
  response->set_frame("mission");
  return grpc::Status::OK;
}

grpc::Status FleetService::GetThermal(grpc::ServerContext*, const v1::GetMissionRequest* request,
                                      v1::ThermalResults* response) {
  if (!store_.GetMission(request->mission_id())) return MissionNotFound(request->mission_id());
  std::optional<v1::ThermalResults> stored = store_.LatestThermalResults(request->mission_id());
  if (stored) *response = std::move(*stored);
  response->set_mission_id(request->mission_id());
  response->set_frame("mission");
  return grpc::Status::OK;
}

grpc::Status FleetService::GetCalibration(grpc::ServerContext*, const v1::GetRobotRequest* request,
                                          v1::CameraCalibration* response) {
  if (!store_.GetRobot(request->robot_id())) {
    return grpc::Status(grpc::StatusCode::NOT_FOUND, "robot '" + request->robot_id() + "' does not exist");
  }
  std::optional<v1::CameraCalibration> stored = store_.LatestCalibration(request->robot_id());
  if (!stored) {
    return grpc::Status(grpc::StatusCode::NOT_FOUND, "robot '" + request->robot_id() +
                                                         "' has no thermal camera calibration (run a calibration "
                                                         "mission: vantage-ctl calibrate)");
  }
  *response = std::move(*stored);
  return grpc::Status::OK;
}

grpc::Status FleetService::WatchMission(grpc::ServerContext* context, const v1::WatchMissionRequest* request,
                                        grpc::ServerWriter<v1::MissionEvent>* writer) {
  if (!store_.GetMission(request->mission_id())) return MissionNotFound(request->mission_id());
  std::int64_t after = request->after_event_id();
  while (!context->IsCancelled()) {
    const std::uint64_t seen = notifier_.Version();
    // The state is read before the events: a terminal state's last event is committed with it, so once the state
    // is terminal and no event is left, the stream is complete.
    const std::optional<v1::Mission> mission = store_.GetMission(request->mission_id());
    const std::vector<v1::MissionEvent> events = store_.ListEvents(request->mission_id(), after);
    for (const v1::MissionEvent& event : events) {
      if (!writer->Write(event)) return grpc::Status::OK;  // the client went away
      after = event.event_id();
    }
    if (events.empty() && (!mission || IsTerminal(mission->state()))) return grpc::Status::OK;
    if (events.empty()) notifier_.WaitForChange(seen, settings_.watch_poll_interval);
  }
  return grpc::Status(grpc::StatusCode::CANCELLED, "watch cancelled by the client");
}

grpc::Status FleetService::ExportCloud(grpc::ServerContext* context, const v1::ExportCloudRequest* request,
                                       grpc::ServerWriter<v1::PackedCloud>* writer) {
  if (!store_.GetMission(request->mission_id())) return MissionNotFound(request->mission_id());
  const bool default_voxel = request->voxel_m() == 0.0;
  if (!default_voxel &&
      !(request->voxel_m() >= settings_.min_export_voxel_m && request->voxel_m() <= settings_.max_export_voxel_m)) {
    return grpc::Status(
        grpc::StatusCode::INVALID_ARGUMENT,
        fmt::format("voxel_m must be from {} to {} m (or 0 for the default, {} m)", settings_.min_export_voxel_m,
                    settings_.max_export_voxel_m, settings_.export_voxel_m));
  }
  const double voxel_m = default_voxel ? settings_.export_voxel_m : request->voxel_m();
  // Streamed chunk by chunk so the combined cloud is never held whole.
  CodecSettings codec;
  codec.max_points_per_chunk = settings_.export_points_per_chunk;
  PointCloud pending;
  std::size_t points_sent = 0;
  std::size_t chunks_sent = 0;
  const auto flush = [&]() {
    if (pending.empty()) return true;
    const bool written = writer->Write(PackCloud(pending, codec));
    points_sent += pending.size();
    ++chunks_sent;
    pending = PointCloud{};
    return written;
  };
  CombinedCloud combined(store_, store_.RegisteredScans(request->mission_id()), voxel_m);
  PointCloud part;
  while (!context->IsCancelled() && combined.Next(part)) {
    for (std::size_t i = 0; i < part.size(); ++i) {
      pending.points.push_back(part.points[i]);
      if (part.has_intensity()) pending.intensities.push_back(part.intensities[i]);
      if (pending.size() >= codec.max_points_per_chunk && !flush()) return grpc::Status::OK;  // the client left
    }
  }
  if (context->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "export cancelled");
  if (!flush()) return grpc::Status::OK;
  spdlog::info("event=cloud_exported mission={} voxel_m={} points={} chunks={}", request->mission_id(), voxel_m,
               points_sent, chunks_sent);
  return grpc::Status::OK;
}

}  // namespace vantage::mission
