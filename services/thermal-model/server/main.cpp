// vantage-thermal-model: binds services/thermal-model/lib to vantage.v1.ThermalModel, with a per-mission plane map
// (the parametric expression map) built from the scans callers add. Like the planner it keeps nothing on disk: the
// caller (the mission service) holds the scans and poses, and re-sends the scans SyncPoses names missing after a
// restart or an eviction; the planes are a function of the scans and their poses, so they come out the same.

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "camera_calibration_request.hpp"
#include "mission_thermal.hpp"
#include "model_conversion.hpp"
#include "scan_temperatures.hpp"
#include "settings_flags.hpp"
#include "thermal_conversion.hpp"
#include "thermal_results.hpp"
#include "vantage/auth/grpc_auth.hpp"
#include "vantage/geometry/logging.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/rpc/per_mission_cache.hpp"
#include "vantage/rpc/security_flags.hpp"
#include "vantage/rpc/status.hpp"
#include "vantage/thermal_model/plane_map.hpp"
#include "vantage/v1/thermal_model.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage {
namespace {

struct ServiceLimits {
  std::size_t max_missions = 16;
  std::uint64_t max_points_per_scan = kMaxScanPoints;
  int max_chunks_per_scan = 4096;
  int max_scans_per_sync = 100000;
  std::size_t max_id_bytes = 128;
  std::size_t max_shots_per_scan = 256;
};

// What the thermal part of the service works with besides the plane map's settings.
struct ThermalServiceSettings {
  thermal_model::ThermalCloudSettings cloud;
  thermal_model::ThermalResultSettings results;
  thermal_model::NominalCameraDefaults nominal;
};

struct MissionModel {
  explicit MissionModel(const thermal_model::PlaneMapSettings& settings) : map(settings) {}
  std::mutex mutex;  // one update of a mission at a time; missions update in parallel
  thermal_model::PlaneMap map;
  std::string updated_at;
  // The scans' temperatures beside the planes (MoPATD 58.3.2), and the results last built from them: GetThermal
  // answers them again while neither the temperatures nor the planes changed.
  thermal_model::MissionThermal thermal;
  std::uint64_t results_version = ~0ull;
  std::string results_planes_at;
  v1::GetThermalRequest results_request;
  v1::ThermalResults results;
};

std::string NowRfc3339() {
  const auto now = std::chrono::system_clock::now();
  const auto seconds = std::chrono::time_point_cast<std::chrono::seconds>(now);
  const auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(now - seconds).count();
  return fmt::format("{:%Y-%m-%dT%H:%M:%S}.{:03d}Z", fmt::gmtime(std::chrono::system_clock::to_time_t(seconds)),
                     millis);
}

void CheckId(const std::string& id, const char* what, const ServiceLimits& limits) {
  if (id.empty()) throw std::invalid_argument(std::string(what) + " is required");
  if (id.size() > limits.max_id_bytes) {
    throw std::invalid_argument(fmt::format("{} is longer than {} bytes", what, limits.max_id_bytes));
  }
}

v1::PlaneUpdateStats ToProto(const thermal_model::PlaneUpdateStats& stats) {
  v1::PlaneUpdateStats out;
  out.set_time_s(stats.time_s);
  out.set_planes(static_cast<std::uint32_t>(stats.planes));
  out.set_planes_changed(static_cast<std::uint32_t>(stats.planes_changed));
  out.set_voxels(stats.voxels);
  return out;
}

// Synchronous service: an update is up to a second of CPU work, which would stall the callback API's executor.
class ThermalModelService final : public v1::ThermalModel::Service {
 public:
  // Every call but health needs the `service` role (the mission service's token).
  ThermalModelService(thermal_model::PlaneMapSettings settings, ServiceLimits limits, ThermalServiceSettings thermal,
                      const auth::Authenticator& authenticator)
      : limits_(limits),
        thermal_(std::move(thermal)),
        models_(limits.max_missions, [settings] { return std::make_shared<MissionModel>(settings); }),
        authenticator_(authenticator) {}

  grpc::Status AddScan(grpc::ServerContext* context, const v1::AddScanRequest* request,
                       v1::AddScanResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Add(*request, *response); });
  }

  grpc::Status SyncPoses(grpc::ServerContext* context, const v1::SyncPosesRequest* request,
                         v1::SyncPosesResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Sync(*request, *response); });
  }

  grpc::Status GetPlanes(grpc::ServerContext* context, const v1::GetPlanesRequest* request,
                         v1::PlaneModel* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Planes(*request, *response); });
  }

  grpc::Status Calibrate(grpc::ServerContext* context, const v1::CalibrateRequest* request,
                         v1::CameraCalibration* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return CalibrateCamera(*request, *response); });
  }

  grpc::Status GetThermal(grpc::ServerContext* context, const v1::GetThermalRequest* request,
                          v1::ThermalResults* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Thermal(*request, *response); });
  }

 private:
  grpc::Status Add(const v1::AddScanRequest& request, v1::AddScanResponse& response) {
    CheckId(request.mission_id(), "mission_id", limits_);
    CheckId(request.scan_id(), "scan_id", limits_);
    if (request.chunks_size() == 0) throw std::invalid_argument("the scan has no chunks");
    if (request.chunks_size() > limits_.max_chunks_per_scan) {
      throw std::invalid_argument(
          fmt::format("the scan has {} chunks, more than {}", request.chunks_size(), limits_.max_chunks_per_scan));
    }
    const Eigen::Isometry3d pose = thermal_model::CheckedPose(request.pose(), "scan " + request.scan_id());
    // Decoded (and checked: CRC, sizes, finite points, the point limit) before the mission is locked.
    const PointCloud scanner_points = UnpackChunks(request.chunks(), limits_.max_points_per_scan);
    if (scanner_points.empty()) throw std::invalid_argument("the scan has no points");
    // The temperatures too, before the lock: a scan without shots or a robot without calibration adds planes only.
    thermal_model::ThermalScan thermal_scan;
    thermal_scan.mission_from_scanner = pose;
    if (request.shots_size() > 0 && thermal_model::HasCalibration(request.calibration())) {
      const thermal_model::CameraCalibration calibration = thermal_model::FromProto(request.calibration());
      thermal_model::ThermalCloudSettings cloud = thermal_.cloud;
      if (request.scan_step_deg() > 0) cloud.scan_step_deg = request.scan_step_deg();
      thermal_scan = thermal_model::ScanTemperatures(
          scanner_points, pose, thermal_model::DecodeShots(request.shots(), limits_.max_shots_per_scan), calibration,
          cloud);
    }
    const std::size_t with_temperature = thermal_scan.scanner_points.size();

    const std::shared_ptr<MissionModel> mission = models_.Get(request.mission_id());
    const std::lock_guard lock(mission->mutex);
    const thermal_model::PlaneUpdateStats stats = mission->map.AddScan(request.scan_id(), pose, scanner_points);
    mission->thermal.Put(request.scan_id(), std::move(thermal_scan));
    mission->updated_at = NowRfc3339();
    response.set_scans_in_map(static_cast<std::uint32_t>(mission->map.ScanIds().size()));
    *response.mutable_stats() = ToProto(stats);
    spdlog::info(
        "event=scan_added mission={} scan={} points={} shots={} with_temperature={} scans_in_map={} planes={} "
        "planes_changed={} voxels={} time_s={:.3f}",
        request.mission_id(), request.scan_id(), scanner_points.size(), request.shots_size(), with_temperature,
        response.scans_in_map(), stats.planes, stats.planes_changed, stats.voxels, stats.time_s);
    return grpc::Status::OK;
  }

  grpc::Status Sync(const v1::SyncPosesRequest& request, v1::SyncPosesResponse& response) {
    CheckId(request.mission_id(), "mission_id", limits_);
    if (request.scans_size() > limits_.max_scans_per_sync) {
      throw std::invalid_argument(
          fmt::format("{} scans, more than {}", request.scans_size(), limits_.max_scans_per_sync));
    }
    std::vector<std::pair<std::string, Eigen::Isometry3d>> poses;
    std::set<std::string> seen;
    for (const v1::ScanPose& scan : request.scans()) {
      CheckId(scan.scan_id(), "scan_id", limits_);
      if (!seen.insert(scan.scan_id()).second) {
        throw std::invalid_argument("scan " + scan.scan_id() + " is listed twice");
      }
      poses.emplace_back(scan.scan_id(), thermal_model::CheckedPose(scan.pose(), "scan " + scan.scan_id()));
    }
    const std::shared_ptr<MissionModel> mission = models_.Get(request.mission_id());
    const std::lock_guard lock(mission->mutex);
    std::vector<std::string> missing;
    const thermal_model::PlaneUpdateStats stats = mission->map.UpdatePoses(poses, &missing);
    mission->thermal.UpdatePoses(poses);
    for (const std::string& id : missing) mission->thermal.Forget(id);
    if (stats.planes_changed > 0) mission->updated_at = NowRfc3339();
    for (const std::string& id : missing) response.add_missing_scan_ids(id);
    response.set_scans_in_map(static_cast<std::uint32_t>(mission->map.ScanIds().size()));
    *response.mutable_stats() = ToProto(stats);
    spdlog::info("event=poses_synced mission={} scans={} missing={} planes={} planes_changed={} time_s={:.3f}",
                 request.mission_id(), request.scans_size(), missing.size(), stats.planes, stats.planes_changed,
                 stats.time_s);
    return grpc::Status::OK;
  }

  grpc::Status Planes(const v1::GetPlanesRequest& request, v1::PlaneModel& response) {
    CheckId(request.mission_id(), "mission_id", limits_);
    response.set_mission_id(request.mission_id());
    response.set_frame("mission");
    const std::shared_ptr<MissionModel> mission = models_.Find(request.mission_id());
    if (!mission) return grpc::Status::OK;
    const std::lock_guard lock(mission->mutex);
    for (const thermal_model::Plane& plane : mission->map.Planes()) {
      *response.add_planes() = thermal_model::ToProto(plane);
    }
    for (const std::string& id : mission->map.ScanIds()) response.add_scan_ids(id);
    response.set_updated_at(mission->updated_at);
    return grpc::Status::OK;
  }

  grpc::Status CalibrateCamera(const v1::CalibrateRequest& request, v1::CameraCalibration& response) {
    if (request.chunks_size() == 0) throw std::invalid_argument("the calibration scan has no chunks");
    if (request.chunks_size() > limits_.max_chunks_per_scan) {
      throw std::invalid_argument(fmt::format("the calibration scan has {} chunks, more than {}", request.chunks_size(),
                                              limits_.max_chunks_per_scan));
    }
    const PointCloud scan = UnpackChunks(request.chunks(), limits_.max_points_per_scan);
    const std::vector<thermal_model::ThermalShot> shots =
        thermal_model::DecodeShots(request.shots(), limits_.max_shots_per_scan);
    const thermal_model::NominalCamera nominal =
        request.has_nominal() ? thermal_model::FromProto(request.nominal()) : thermal_.nominal.Camera();
    std::optional<thermal_model::ThermalShot> flat_target;
    if (request.has_flat_target()) flat_target = DecodeThermalShot(request.flat_target());
    const thermal_model::CalibrationOutcome outcome =
        thermal_model::CalibrateFromScan(scan, shots, nominal, flat_target);
    if (!outcome.calibration) {
      spdlog::warn("event=calibration_refused points={} shots={} targets={} correspondences={} reason=\"{}\"",
                   scan.size(), shots.size(), outcome.scan_targets, outcome.correspondences, outcome.reason);
      return {grpc::StatusCode::INVALID_ARGUMENT, "degenerate calibration layout: " + outcome.reason};
    }
    response = thermal_model::ToProto(*outcome.calibration);
    response.set_calibrated_at(NowRfc3339());
    spdlog::info(
        "event=calibrated points={} shots={} targets={} correspondences={} reprojection_rms_px={:.3f} "
        "reprojection_max_px={:.3f}",
        scan.size(), shots.size(), outcome.scan_targets, outcome.correspondences,
        outcome.calibration->reprojection_rms_px, outcome.calibration->reprojection_max_px);
    return grpc::Status::OK;
  }

  grpc::Status Thermal(const v1::GetThermalRequest& request, v1::ThermalResults& response) {
    CheckId(request.mission_id(), "mission_id", limits_);
    response.set_mission_id(request.mission_id());
    response.set_frame("mission");
    const std::shared_ptr<MissionModel> mission = models_.Find(request.mission_id());
    if (!mission) return grpc::Status::OK;
    const std::lock_guard lock(mission->mutex);
    const bool same_request = mission->results_request.SerializeAsString() == request.SerializeAsString();
    if (!same_request || mission->results_version != mission->thermal.Version() ||
        mission->results_planes_at != mission->updated_at) {
      const auto started = std::chrono::steady_clock::now();
      mission->results =
          thermal_model::BuildThermalResults(mission->map.Planes(), mission->thermal, request, thermal_.results);
      mission->results.set_updated_at(mission->updated_at);
      mission->results_version = mission->thermal.Version();
      mission->results_planes_at = mission->updated_at;
      mission->results_request = request;
      spdlog::info(
          "event=thermal_built mission={} scans={} cloud_points={} anomalies={} orthoimages={} doors={} "
          "sensed_share={:.3f} time_s={:.3f}",
          request.mission_id(), mission->results.scan_ids_size(), mission->results.cloud().temperature_c_size(),
          mission->results.anomalies_size(), mission->results.orthoimages_size(), mission->results.doors_size(),
          mission->results.sensed_structural_share(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    }
    response = mission->results;
    return grpc::Status::OK;
  }

  ServiceLimits limits_;
  ThermalServiceSettings thermal_;
  PerMissionCache<MissionModel> models_;
  const auth::Authenticator& authenticator_;
};

}  // namespace
}  // namespace vantage

int main(int argc, char** argv) {
  using vantage::FlagSpec;
  std::vector<FlagSpec> specs = {
      FlagSpec{"listen", "127.0.0.1:50063", "address to listen on", "VANTAGE_THERMAL_MODEL_LISTEN"},
      FlagSpec{"log-level", "info", "trace, debug, info, warn, error", "VANTAGE_LOG_LEVEL"},
      FlagSpec{"max-missions", "16", "mission models kept in memory (least recently used evicted)",
               "VANTAGE_THERMAL_MODEL_MAX_MISSIONS"},
      FlagSpec{"max-points", "16777216", "largest scan accepted, in points", "VANTAGE_THERMAL_MODEL_MAX_POINTS"},
      FlagSpec{"camera-width-px", "640", "nominal thermal camera: image width (target pairing in Calibrate)", ""},
      FlagSpec{"camera-height-px", "512", "nominal thermal camera: image height", ""},
      FlagSpec{"camera-hfov-deg", "45", "nominal thermal camera: horizontal field of view", ""},
      FlagSpec{"camera-vfov-deg", "37", "nominal thermal camera: vertical field of view", ""},
      FlagSpec{"scan-step-deg", "0.25", "the scans' angular step when AddScan does not say (z-buffer splats)", ""},
      FlagSpec{"thermal-cloud-voxel-m", "0.05", "the thermal cloud's downsampling in GetThermal", ""},
  };
  for (FlagSpec& spec : vantage::thermal_model::PlaneMapFlagSpecs()) specs.push_back(std::move(spec));
  for (FlagSpec& spec : vantage::ServiceTokenFlagSpecs(true)) specs.push_back(std::move(spec));
  for (FlagSpec& spec : vantage::ServerTransportFlagSpecs()) specs.push_back(std::move(spec));
  const vantage::Flags flags(argc, argv,
                             "vantage-thermal-model: the building model, a mission's structural planes as labelled "
                             "polygons (the wall-climbing paper's parametric expression map)",
                             std::move(specs));
  vantage::SetupLogging("thermal-model", flags.Get("log-level"));
  const vantage::thermal_model::PlaneMapSettings settings = vantage::thermal_model::PlaneMapSettingsFrom(flags);
  if (const std::optional<std::string> invalid = settings.Validate()) {
    spdlog::critical("event=config_error reason=\"{}\"", *invalid);
    return 2;
  }
  vantage::ServiceLimits limits;
  limits.max_missions = static_cast<std::size_t>(std::max(1L, flags.GetInt("max-missions")));
  limits.max_points_per_scan = static_cast<std::uint64_t>(std::max(1L, flags.GetInt("max-points")));
  vantage::ThermalServiceSettings thermal;
  thermal.nominal.width_px = static_cast<int>(flags.GetInt("camera-width-px"));
  thermal.nominal.height_px = static_cast<int>(flags.GetInt("camera-height-px"));
  thermal.nominal.horizontal_fov_deg = flags.GetDouble("camera-hfov-deg");
  thermal.nominal.vertical_fov_deg = flags.GetDouble("camera-vfov-deg");
  thermal.cloud.scan_step_deg = flags.GetDouble("scan-step-deg");
  thermal.results.cloud_voxel_m = flags.GetDouble("thermal-cloud-voxel-m");
  const vantage::auth::StaticTokens service_tokens = vantage::RequireServiceTokens(flags);
  vantage::ThermalModelService service(settings, limits, thermal, service_tokens);
  vantage::GrpcServerSettings server_settings;
  server_settings.listen_address = flags.Get("listen");
  vantage::ApplyServerTransportFlags(flags, server_settings);
  return vantage::ServeUntilStopped(server_settings, {&service});
}
