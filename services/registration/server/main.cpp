// vantage-registration: binds services/registration/lib to vantage.v1.Registration, with a per-mission cache of the
// combined map (rebuilt by callers through PutScan after a restart; the service itself stores nothing durable).

#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "vantage/auth/grpc_auth.hpp"
#include "vantage/geometry/angles.hpp"
#include "vantage/geometry/logging.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/registration/memory.hpp"
#include "vantage/registration/refine_poses.hpp"
#include "vantage/registration/register_scan.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/rpc/per_mission_cache.hpp"
#include "vantage/rpc/security_flags.hpp"
#include "vantage/rpc/status.hpp"
#include "vantage/v1/enum_words.hpp"
#include "vantage/v1/registration.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage {
namespace {

constexpr char kMissionFrame[] = "mission";

struct ServiceLimits {
  std::size_t max_missions = 16;
  std::size_t max_pending_scans = 4;  // per mission: registered, not yet committed by PutScan
  std::uint64_t max_points_per_scan = kMaxScanPoints;
};

// The last RegisterScan of a scan id, kept so PutScan can commit it without the points being sent again.
struct PendingScan {
  PointCloud preprocessed;
  Eigen::Isometry3d pose;
};

// What the service keeps of a mission between calls; rebuilt by the caller's PutScan calls after an eviction.
struct MissionState {
  explicit MissionState(const registration::CombinedMapSettings& settings) : map(settings) {}
  std::mutex mutex;  // one registration or update of a mission at a time; missions run in parallel
  registration::CombinedMap map;
  std::map<std::string, PendingScan> pending;
  std::deque<std::string> pending_order;
  registration::PairEdgeCache pairs;  // pose-graph edges measured so far

  // A scan put again (new points or a new registration) invalidates the pairs it was measured in.
  void ForgetPairs(const std::string& scan_id) {
    std::erase_if(pairs,
                  [&](const auto& entry) { return entry.first.first == scan_id || entry.first.second == scan_id; });
  }

  // Keeps the registration for PutScan, bounding how many stay uncommitted.
  void Remember(const std::string& scan_id, PendingScan scan, std::size_t max_pending) {
    // Forget order entries of scans already committed, then bound what stays.
    std::erase_if(pending_order, [&](const std::string& id) { return !pending.count(id); });
    if (!pending.count(scan_id)) pending_order.push_back(scan_id);
    pending[scan_id] = std::move(scan);
    while (pending_order.size() > max_pending) {
      pending.erase(pending_order.front());
      pending_order.pop_front();
    }
  }

  std::vector<std::string> Missing(const std::vector<std::string>& ids) const {
    std::vector<std::string> missing;
    for (const std::string& id : ids) {
      if (!map.Has(id)) missing.push_back(id);
    }
    return missing;
  }
};

std::shared_ptr<MissionState> NewMissionState() {
  return std::make_shared<MissionState>(registration::CombinedMapSettings{});
}

constexpr char kLacksScans[] = "the combined map";

// Synchronous service: each call is seconds of CPU work, which would stall the callback API's shared executor.
class RegistrationService final : public v1::Registration::Service {
 public:
  // Every call but health needs the `service` role (the mission service's token).
  RegistrationService(registration::RegistrationSettings settings, ServiceLimits limits,
                      const auth::Authenticator& authenticator)
      : settings_(std::move(settings)),
        limits_(limits),
        missions_(limits.max_missions, NewMissionState),
        authenticator_(authenticator) {}

  grpc::Status PutScan(grpc::ServerContext* context, const v1::PutScanRequest* request,
                       v1::PutScanResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Put(request, response); });
  }

  grpc::Status RegisterScan(grpc::ServerContext* context, const v1::RegisterScanRequest* request,
                            v1::RegisterScanResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Register(request, response); });
  }

  grpc::Status RefineMission(grpc::ServerContext* context, const v1::RefineMissionRequest* request,
                             v1::RefineMissionResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Refine(request, response); });
  }

 private:
  grpc::Status Put(const v1::PutScanRequest* request, v1::PutScanResponse* response) {
    if (request->mission_id().empty() || request->scan_id().empty()) {
      return {grpc::StatusCode::INVALID_ARGUMENT, "mission_id and scan_id are required"};
    }
    PointCloud preprocessed;
    const bool sent_points = request->chunks_size() > 0;
    if (sent_points) {
      preprocessed =
          registration::Preprocess(UnpackChunks(request->chunks(), limits_.max_points_per_scan), settings_.preprocess);
    }
    Eigen::Isometry3d pose = ToIsometry(request->pose());
    const std::shared_ptr<MissionState> cache = missions_.Get(request->mission_id());
    const std::lock_guard lock(cache->mutex);
    if (!sent_points) {
      const auto found = cache->pending.find(request->scan_id());
      if (found == cache->pending.end()) {
        return {grpc::StatusCode::FAILED_PRECONDITION,
                fmt::format("scan {} has no pending registration in the cache; send its points", request->scan_id())};
      }
      preprocessed = std::move(found->second.preprocessed);
      // Committing without a pose means "at the pose registration returned".
      if (!request->has_pose()) pose = found->second.pose;
      cache->pending.erase(found);
    }
    cache->map.Put(request->scan_id(), preprocessed, pose);
    cache->ForgetPairs(request->scan_id());
    response->set_scans_in_map(static_cast<std::uint32_t>(cache->map.size()));
    spdlog::info("event=scan_put mission={} scan={} points={} resent={} scans_in_map={}", request->mission_id(),
                 request->scan_id(), preprocessed.size(), sent_points, cache->map.size());
    return grpc::Status::OK;
  }

  grpc::Status Register(const v1::RegisterScanRequest* request, v1::RegisterScanResponse* response) {
    if (request->mission_id().empty() || request->scan_id().empty()) {
      return {grpc::StatusCode::INVALID_ARGUMENT, "mission_id and scan_id are required"};
    }
    if (request->chunks_size() == 0) return {grpc::StatusCode::INVALID_ARGUMENT, "the scan has no chunks"};
    const PointCloud points = UnpackChunks(request->chunks(), limits_.max_points_per_scan);
    const std::shared_ptr<MissionState> cache = missions_.Get(request->mission_id());
    const std::lock_guard lock(cache->mutex);
    const std::vector<std::string> map_scan_ids(request->map_scan_ids().begin(), request->map_scan_ids().end());
    if (!request->first_scan()) {
      const std::vector<std::string> missing = cache->Missing(map_scan_ids);
      if (!missing.empty()) return MissingScansStatus(kLacksScans, missing, *response);
    }
    registration::RegistrationSettings settings = settings_;
    switch (request->method()) {
      case v1::REGISTRATION_METHOD_UNSPECIFIED:
      case v1::REGISTRATION_METHOD_ICP:
        settings.method = registration::RegistrationMethod::kIcp;
        break;
      case v1::REGISTRATION_METHOD_NDT:
        settings.method = registration::RegistrationMethod::kNdt;
        break;
      default:
        return {grpc::StatusCode::INVALID_ARGUMENT,
                fmt::format("unknown method {} (known: {})", static_cast<int>(request->method()),
                            v1::EnumWords<v1::RegistrationMethod>())};
    }
    Eigen::Isometry3d prior = ToIsometry(request->prior());
    if (request->has_relative_motion() && !request->first_scan()) {
      if (!cache->map.Has(request->motion_from_scan_id())) {
        return {grpc::StatusCode::INVALID_ARGUMENT,
                fmt::format("relative_motion is from scan '{}', which the combined map lacks",
                            request->motion_from_scan_id())};
      }
      prior = cache->map.Get(request->motion_from_scan_id()).pose * ToIsometry(request->relative_motion());
    }
    // 0: the mast height is not known and the first scan's floor is found from the data; else it is given.
    const double height_m = request->scanner_height_m();
    if (!std::isfinite(height_m) || height_m < 0.0 || height_m > 10.0) {
      return {grpc::StatusCode::INVALID_ARGUMENT,
              fmt::format("scanner_height_m {} is outside 0…10 m (0: found from the data)", height_m)};
    }
    const registration::ScanToRegister scan{points, request->first_scan(), prior, height_m};
    registration::RegistrationResult result = registration::RegisterScan(scan, cache->map, map_scan_ids, settings);
    if (result.preprocessed.empty()) {
      return {grpc::StatusCode::INVALID_ARGUMENT, "no scan points left after range and outlier filtering"};
    }

    *response->mutable_pose() = ToProto(result.pose, kMissionFrame);
    const registration::RegistrationQuality& q = result.quality;
    v1::RegistrationQuality* quality = response->mutable_quality();
    quality->set_fitness(q.fitness);
    quality->set_inlier_rmse_m(q.inlier_rmse_m);
    quality->set_overlap(q.overlap);
    quality->set_iterations(static_cast<std::uint32_t>(q.iterations));
    quality->set_time_s(q.time_s);
    quality->set_passed(q.passed);
    quality->set_reason(q.reason);
    quality->set_min_hessian_eigenvalue(q.min_hessian_eigenvalue);
    spdlog::info(
        "event=registered mission={} scan={} first={} method={} passed={} fitness={:.3f} inlier_rmse_m={:.4f} "
        "overlap={:.3f} "
        "iterations={} time_s={:.3f} min_hessian_eigenvalue={:.3g} points={} map_scans={} x={:.3f} y={:.3f} z={:.3f} "
        "yaw_deg={:.2f} reason=\"{}\"",
        request->mission_id(), request->scan_id(), request->first_scan(),
        settings.method == registration::RegistrationMethod::kNdt ? "ndt" : "icp", q.passed, q.fitness, q.inlier_rmse_m,
        q.overlap, q.iterations, q.time_s, q.min_hessian_eigenvalue, points.size(), cache->map.size(),
        result.pose.translation().x(), result.pose.translation().y(), result.pose.translation().z(),
        Degrees(YawOf(result.pose)), q.reason);

    cache->Remember(request->scan_id(), PendingScan{std::move(result.preprocessed), result.pose},
                    limits_.max_pending_scans);
    return grpc::Status::OK;
  }

  grpc::Status Refine(const v1::RefineMissionRequest* request, v1::RefineMissionResponse* response) {
    if (request->mission_id().empty()) return {grpc::StatusCode::INVALID_ARGUMENT, "mission_id is required"};
    const auto start = std::chrono::steady_clock::now();
    const std::shared_ptr<MissionState> cache = missions_.Get(request->mission_id());
    const std::lock_guard lock(cache->mutex);
    const std::vector<std::string> ids(request->map_scan_ids().begin(), request->map_scan_ids().end());
    const std::vector<std::string> missing = cache->Missing(ids);
    if (!missing.empty()) return MissingScansStatus(kLacksScans, missing, *response);
    const registration::RefinedPoses refined = registration::RefinePoses(cache->map, cache->pairs, refinement_, ids);
    double largest_change_m = 0.0;
    for (std::size_t i = 0; i < refined.scan_ids.size(); ++i) {
      const std::string& id = refined.scan_ids[i];
      largest_change_m = std::max(largest_change_m, TranslationDistance(cache->map.Get(id).pose, refined.poses[i]));
      cache->map.SetPose(id, refined.poses[i]);
      v1::ScanPose* pose = response->add_poses();
      pose->set_scan_id(id);
      *pose->mutable_pose() = ToProto(refined.poses[i], kMissionFrame);
    }
    cache->map.Reindex();
    response->set_edges(static_cast<std::uint32_t>(refined.edges));
    response->set_new_pairs(static_cast<std::uint32_t>(refined.new_edges));
    response->set_iterations(static_cast<std::uint32_t>(refined.iterations));
    response->set_largest_change_m(largest_change_m);
    response->set_time_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    spdlog::info(
        "event=mission_refined mission={} scans={} edges={} new_pairs={} iterations={} largest_change_m={:.4f} "
        "time_s={:.3f}",
        request->mission_id(), refined.scan_ids.size(), refined.edges, refined.new_edges, refined.iterations,
        largest_change_m, response->time_s());
    return grpc::Status::OK;
  }

  registration::RegistrationSettings settings_;
  registration::RefinementSettings refinement_;
  ServiceLimits limits_;
  PerMissionCache<MissionState> missions_;
  const auth::Authenticator& authenticator_;
};

}  // namespace
}  // namespace vantage

int main(int argc, char** argv) {
  using vantage::FlagSpec;
  std::vector<FlagSpec> specs = {
      FlagSpec{"listen", "127.0.0.1:50061", "address to listen on", "VANTAGE_REGISTRATION_LISTEN"},
      FlagSpec{"log-level", "info", "trace, debug, info, warn, error", "VANTAGE_LOG_LEVEL"},
      FlagSpec{"max-missions", "16", "mission caches kept in memory (least recently used evicted)",
               "VANTAGE_REGISTRATION_MAX_MISSIONS"},
      FlagSpec{"max-pending-scans", "4", "registered but uncommitted scans kept per mission", ""},
      FlagSpec{"max-points", "16777216", "largest scan accepted, in points", "VANTAGE_REGISTRATION_MAX_POINTS"},
      FlagSpec{"crop-radius-m", "20", "combined map crop around the robot", ""},
  };
  for (FlagSpec& spec : vantage::ServiceTokenFlagSpecs(true)) specs.push_back(std::move(spec));
  for (FlagSpec& spec : vantage::ServerTransportFlagSpecs()) specs.push_back(std::move(spec));
  const vantage::Flags flags(
      argc, argv, "vantage-registration: scan registration (pose normalization, coarse-to-fine ICP, quality gate)",
      std::move(specs));
  vantage::SetupLogging("registration", flags.Get("log-level"));
  vantage::registration::KeepFreedMemoryForReuse();

  vantage::registration::RegistrationSettings settings;
  settings.crop_radius_m = flags.GetDouble("crop-radius-m");
  if (const std::optional<std::string> invalid = settings.Validate()) {
    spdlog::error("event=invalid_settings reason=\"{}\"", *invalid);
    return 2;
  }
  vantage::ServiceLimits limits;
  limits.max_missions = static_cast<std::size_t>(std::max(1L, flags.GetInt("max-missions")));
  limits.max_pending_scans = static_cast<std::size_t>(std::max(1L, flags.GetInt("max-pending-scans")));
  limits.max_points_per_scan = static_cast<std::uint64_t>(std::max(1L, flags.GetInt("max-points")));

  const vantage::auth::StaticTokens service_tokens = vantage::RequireServiceTokens(flags);
  vantage::RegistrationService service(settings, limits, service_tokens);
  vantage::GrpcServerSettings server_settings;
  server_settings.listen_address = flags.Get("listen");
  vantage::ApplyServerTransportFlags(flags, server_settings);
  return vantage::ServeUntilStopped(server_settings, {&service});
}
