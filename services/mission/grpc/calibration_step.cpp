#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "mission/grpc/orchestrator.hpp"
#include "mission/grpc/step_failed.hpp"

// A calibration mission (MISSION_KIND_CALIBRATION): its one scan, of MoPATD's cold reflective targets, calibrates the
// robot's thermal camera. The step is idempotent like every other: repeated after a restart it calibrates again from
// the same stored scan and stores the same calibration.
namespace vantage::mission {

void Orchestrator::CalibrateCamera(const v1::Mission& mission, const v1::ScanHeader& scan) {
  const std::string& mission_id = mission.mission_id();
  store_.TransitionMission(mission_id, v1::MISSION_STATE_REGISTERING,
                           "calibrating the thermal camera from scan " + std::to_string(scan.sequence()));
  notifier_.Notify();
  v1::CalibrateRequest request;
  for (v1::PackedCloud& chunk : store_.LoadChunks(scan.scan_id())) *request.add_chunks() = std::move(chunk);
  for (auto& [index, shot] : store_.LoadThermalShots(scan.scan_id())) {
    // The flat target's shot gives the vignetting model; the others, of the targets, give M.
    if (!shot.flat_target()) {
      *request.add_shots() = std::move(shot);
    } else if (request.has_flat_target()) {
      throw StepFailed("the calibration scan " + std::to_string(scan.sequence()) +
                       " has more than one flat-target shot");
    } else {
      *request.mutable_flat_target() = std::move(shot);
    }
  }
  if (!request.has_flat_target()) {
    spdlog::warn("mission={} scan={} event=no_flat_target reason=\"the calibration will have no vignetting model\"",
                 mission_id, scan.scan_id());
  }
  if (request.shots_size() == 0) {
    throw StepFailed("the calibration scan " + std::to_string(scan.sequence()) +
                     " has no thermal shots (does the robot have a thermal camera?)");
  }
  v1::CameraCalibration calibration;
  const grpc::Status status = CallWithRetry(
      "ThermalModel.Calibrate", settings_.thermal_model_deadline, settings_.retry, calls_,
      [&](grpc::ClientContext& context) { return thermal_model_->Calibrate(&context, request, &calibration); });
  if (status.error_code() == grpc::StatusCode::INVALID_ARGUMENT) {
    // A degenerate target layout: the operator moves the targets and runs another calibration mission.
    throw StepFailed("calibration refused: " + status.error_message());
  }
  CheckOk(status, "ThermalModel.Calibrate of scan " + scan.scan_id());
  calibration.set_scan_id(scan.scan_id());
  store_.SaveCalibration(mission.robot_id(), mission_id, calibration);
  const std::string reason =
      fmt::format("calibrated: reprojection error {:.3f} px RMS, {:.3f} px max over {} targets",
                  calibration.reprojection_rms_px(), calibration.reprojection_max_px(), calibration.correspondences());
  spdlog::info("mission={} robot={} scan={} event=calibrated reprojection_rms_px={:.3f} reprojection_max_px={:.3f} "
               "correspondences={}",
               mission_id, mission.robot_id(), scan.scan_id(), calibration.reprojection_rms_px(),
               calibration.reprojection_max_px(), calibration.correspondences());
  store_.TransitionMission(mission_id, v1::MISSION_STATE_PLANNING, "calibration computed");
  store_.TransitionMission(mission_id, v1::MISSION_STATE_COMPLETED, reason);
  notifier_.Notify();
}

}  // namespace vantage::mission
