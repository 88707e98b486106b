#include <spdlog/spdlog.h>

#include "mission/grpc/orchestrator.hpp"
#include "mission/grpc/step_failed.hpp"
#include "mission/lib/mission_step.hpp"

// The orchestrator's calls that keep the services' caches in line with the database (the cache/resync protocol):
// scans into the registration map and the planner's map, the planner's map snapshots.
namespace vantage::mission {

void Orchestrator::PutIntoRegistrationMap(const std::string& mission_id, const std::string& scan_id,
                                          const v1::Pose& pose, bool with_points) {
  v1::PutScanRequest request;
  request.set_mission_id(mission_id);
  request.set_scan_id(scan_id);
  *request.mutable_pose() = pose;
  if (with_points) {
    for (v1::PackedCloud& chunk : store_.LoadChunks(scan_id)) *request.add_chunks() = std::move(chunk);
  }
  v1::PutScanResponse response;
  grpc::Status status =
      CallWithRetry("Registration.PutScan", settings_.map_update_deadline, settings_.retry, calls_,
                    [&](grpc::ClientContext& context) { return registration_->PutScan(&context, request, &response); });
  if (!with_points && status.error_code() == grpc::StatusCode::FAILED_PRECONDITION) {
    // The service restarted since RegisterScan and lost the points: send them.
    return PutIntoRegistrationMap(mission_id, scan_id, pose, true);
  }
  CheckOk(status, "Registration.PutScan of scan " + scan_id);
}

void Orchestrator::InsertIntoPlannerMap(const v1::Mission& mission, const std::string& scan_id, const v1::Pose& pose,
                                        double max_range_m) {
  v1::InsertScanRequest request;
  request.set_mission_id(mission.mission_id());
  request.set_scan_id(scan_id);
  *request.mutable_pose() = pose;
  request.set_max_range_m(max_range_m);
  for (v1::PackedCloud& chunk : store_.LoadChunks(scan_id)) *request.add_chunks() = std::move(chunk);
  v1::InsertScanResponse response;
  CheckOk(
      CallWithRetry("Planner.InsertScan", settings_.map_update_deadline, settings_.retry, calls_,
                    [&](grpc::ClientContext& context) { return planner_->InsertScan(&context, request, &response); }),
      "Planner.InsertScan of scan " + scan_id);
}

void Orchestrator::SaveMapSnapshot(const std::string& mission_id) {
  v1::GetMapSnapshotRequest request;
  request.set_mission_id(mission_id);
  v1::MapSnapshot snapshot;
  const grpc::Status status = CallWithRetry(
      "Planner.GetMapSnapshot", settings_.map_update_deadline, settings_.retry, calls_,
      [&](grpc::ClientContext& context) { return planner_->GetMapSnapshot(&context, request, &snapshot); });
  // A snapshot only saves work after a planner restart: failing to take one must not stop the mission.
  if (!status.ok()) {
    spdlog::warn("mission={} event=map_snapshot_failed reason=\"{}\"", mission_id, status.error_message());
    return;
  }
  try {
    store_.SaveMapSnapshot(snapshot);
    spdlog::info("mission={} event=map_snapshot_saved scans={} bytes={}", mission_id, snapshot.scan_ids_size(),
                 snapshot.data().size());
  } catch (const std::exception& error) {
    spdlog::warn("mission={} event=map_snapshot_failed reason=\"{}\"", mission_id, error.what());
  }
}

bool Orchestrator::ResumePlannerFromSnapshot(const std::string& mission_id,
                                             const std::vector<RegisteredScan>& registered) {
  std::optional<v1::MapSnapshot> snapshot = store_.LatestMapSnapshot(mission_id);
  if (!snapshot) return false;
  for (const std::string& id : snapshot->scan_ids()) {
    if (FindRegistered(registered, id) == nullptr) return false;
  }
  v1::LoadMapSnapshotRequest request;
  *request.mutable_snapshot() = std::move(*snapshot);
  v1::LoadMapSnapshotResponse response;
  const grpc::Status status = CallWithRetry(
      "Planner.LoadMapSnapshot", settings_.map_update_deadline, settings_.retry, calls_,
      [&](grpc::ClientContext& context) { return planner_->LoadMapSnapshot(&context, request, &response); });
  if (!status.ok()) {
    spdlog::warn("mission={} event=map_snapshot_refused reason=\"{}\"", mission_id, status.error_message());
    return false;
  }
  spdlog::info("mission={} event=planner_resumed_from_snapshot scans={} loaded={}", mission_id,
               request.snapshot().scan_ids_size(), response.loaded());
  store_.AppendEvent(mission_id, "planner.resumed", {{"from_snapshot_scans", request.snapshot().scan_ids_size()}});
  return true;
}

std::size_t Orchestrator::ResendToRegistration(const std::string& mission_id, const std::vector<std::string>& missing,
                                               const std::vector<RegisteredScan>& registered) {
  const std::vector<RegisteredScan> resend = ScansToResend(missing, registered);
  for (const RegisteredScan& scan : resend) PutIntoRegistrationMap(mission_id, scan.scan_id, scan.estimated_pose, true);
  return resend.size();
}

}  // namespace vantage::mission
