#include <set>

#include <spdlog/spdlog.h>

#include "mission/grpc/orchestrator.hpp"
#include "mission/lib/mission_settings.hpp"

// The orchestrator's calls to the thermal-model service (the same cache/resync protocol as the planner's): its map
// follows the registered scans' current poses, a restarted service is re-sent what it lacks, and the planes it
// answers are stored, so the REST API and the fleet API read them from PostgreSQL and never wait on the service.
namespace vantage::mission {

void Orchestrator::SyncThermalModel(const v1::Mission& mission, const std::vector<RegisteredScan>& registered) {
  if (registered.empty()) return;
  const std::string& mission_id = mission.mission_id();
  v1::SyncPosesRequest request;
  request.set_mission_id(mission_id);
  for (const RegisteredScan& scan : registered) {
    v1::ScanPose* entry = request.add_scans();
    entry->set_scan_id(scan.scan_id);
    *entry->mutable_pose() = scan.estimated_pose;  // the pose graph's refined pose once there is one
  }
  v1::SyncPosesResponse synced;
  // Unreachable through every retry: CallWithRetry throws ServiceUnavailable and the step is postponed.
  const grpc::Status status = CallWithRetry(
      "ThermalModel.SyncPoses", settings_.thermal_model_deadline, settings_.retry, calls_,
      [&](grpc::ClientContext& context) { return thermal_model_->SyncPoses(&context, request, &synced); });
  if (!status.ok()) {
    // The planes are a product of the mission, not a step of its loop: a refusal is logged and the mission goes on.
    spdlog::warn("mission={} event=planes_not_synced reason=\"{}\"", mission_id, status.error_message());
    return;
  }
  // In registration order, whatever order the service named them in.
  const std::set<std::string> missing(synced.missing_scan_ids().begin(), synced.missing_scan_ids().end());
  // Without a calibration of the robot's camera there are no temperatures: planes only, as before issue 11.
  const std::optional<v1::CameraCalibration> calibration = store_.LatestCalibration(mission.robot_id());
  std::size_t sent = 0;
  for (const RegisteredScan& scan : registered) {
    if (missing.count(scan.scan_id) == 0) continue;
    AddToThermalModel(mission, scan, calibration);
    ++sent;
  }
  if (sent > 1) spdlog::info("mission={} event=thermal_model_resync scans={}", mission_id, sent);

  v1::GetPlanesRequest planes_request;
  planes_request.set_mission_id(mission_id);
  v1::PlaneModel model;
  const grpc::Status planes_status = CallWithRetry(
      "ThermalModel.GetPlanes", settings_.thermal_model_deadline, settings_.retry, calls_,
      [&](grpc::ClientContext& context) { return thermal_model_->GetPlanes(&context, planes_request, &model); });
  if (!planes_status.ok()) {
    spdlog::warn("mission={} event=planes_not_read reason=\"{}\"", mission_id, planes_status.error_message());
    return;
  }
  model.set_mission_id(mission_id);
  model.set_frame("mission");
  store_.SavePlaneModel(model);
  spdlog::info("mission={} event=planes_stored planes={} scans={} moved_planes={} time_s={:.3f}", mission_id,
               model.planes_size(), model.scan_ids_size(), synced.stats().planes_changed(), synced.stats().time_s());
  if (calibration) SaveThermalResults(mission_id);
}

void Orchestrator::SaveThermalResults(const std::string& mission_id) {
  v1::GetThermalRequest request;
  request.set_mission_id(mission_id);
  request.set_cloud_voxel_m(settings_.thermal_cloud_voxel_m);
  v1::ThermalResults results;
  const grpc::Status status = CallWithRetry(
      "ThermalModel.GetThermal", settings_.thermal_model_deadline, settings_.retry, calls_,
      [&](grpc::ClientContext& context) { return thermal_model_->GetThermal(&context, request, &results); });
  if (!status.ok()) {
    spdlog::warn("mission={} event=thermal_not_read reason=\"{}\"", mission_id, status.error_message());
    return;
  }
  results.set_mission_id(mission_id);
  results.set_frame("mission");
  store_.SaveThermalResults(results);
  spdlog::info(
      "mission={} event=thermal_stored scans={} cloud_points={} anomalies={} orthoimages={} doors={} "
      "sensed_structural_share={:.3f}",
      mission_id, results.scan_ids_size(), results.cloud().temperature_c_size(), results.anomalies_size(),
      results.orthoimages_size(), results.doors_size(), results.sensed_structural_share());
}

void Orchestrator::AddToThermalModel(const v1::Mission& mission, const RegisteredScan& scan,
                                     const std::optional<v1::CameraCalibration>& calibration) {
  const std::string& mission_id = mission.mission_id();
  v1::AddScanRequest request;
  request.set_mission_id(mission_id);
  request.set_scan_id(scan.scan_id);
  *request.mutable_pose() = scan.estimated_pose;
  for (v1::PackedCloud& chunk : store_.LoadChunks(scan.scan_id)) *request.add_chunks() = std::move(chunk);
  // Temperatures need both the shots and the robot's calibration; without either the scan still gives planes.
  if (calibration) {
    for (auto& [index, shot] : store_.LoadThermalShots(scan.scan_id)) {
      if (!shot.flat_target()) *request.add_shots() = std::move(shot);  // a flat target does not view the scene
    }
    if (request.shots_size() > 0) *request.mutable_calibration() = *calibration;
  }
  request.set_scan_step_deg(WithDefaults(mission.settings(), settings_.defaults).horizontal_step_deg());
  v1::AddScanResponse response;
  const grpc::Status status = CallWithRetry(
      "ThermalModel.AddScan", settings_.thermal_model_deadline, settings_.retry, calls_,
      [&](grpc::ClientContext& context) { return thermal_model_->AddScan(&context, request, &response); });
  if (!status.ok()) {
    spdlog::warn("mission={} scan={} event=scan_not_modelled reason=\"{}\"", mission_id, scan.scan_id,
                 status.error_message());
    return;
  }
  spdlog::info("mission={} scan={} event=scan_modelled shots={} calibrated={} planes={} planes_changed={} time_s={:.3f}",
               mission_id, scan.scan_id, request.shots_size(), request.has_calibration(), response.stats().planes(), response.stats().planes_changed(), response.stats().time_s());
}

}  // namespace vantage::mission
