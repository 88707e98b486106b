// vantage-nbv: binds services/nbv/lib to vantage.v1.Planner, with a per-mission occupancy map cache built from the
// scans callers insert. The service keeps nothing on disk: the caller stores what GetMapSnapshot returns (the mission
// service, in PostgreSQL) and after a restart loads it back with LoadMapSnapshot, then re-sends only the scans after
// it, which PlanNextView reports missing.

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "vantage/auth/grpc_auth.hpp"
#include "vantage/geometry/logging.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/geometry/scanner_defaults.hpp"
#include "vantage/nbv/phases.hpp"
#include "vantage/nbv/plan_next_view.hpp"
#include "vantage/nbv/strategy.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/rpc/per_mission_cache.hpp"
#include "vantage/rpc/security_flags.hpp"
#include "vantage/rpc/status.hpp"
#include "vantage/v1/enum_words.hpp"
#include "vantage/v1/planner.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage {
namespace {

struct ServiceLimits {
  std::size_t max_missions = 16;
  std::uint64_t max_points_per_scan = kMaxScanPoints;
  double default_max_range_m = 70.0;
  double default_scanner_height_m = kDefaultScannerHeightM;
  std::uint64_t max_snapshot_bytes = 1ull << 31;  // a snapshot's map, uncompressed
};

struct MissionMap {
  explicit MissionMap(const nbv::OccupancyMapSettings& settings) : map(settings) {}
  std::mutex mutex;  // one insertion or plan of a mission at a time; missions run in parallel
  nbv::OccupancyMap map;
  std::set<std::string> scan_ids;
  std::vector<std::string> scan_order;  // scan_ids in insertion order, as a snapshot lists them
};

v1::MapStats StatsOf(const MissionMap& mission) {
  const nbv::VoxelGrid voxels = mission.map.Snapshot(mission.map.ComputeRegionOfInterest());
  v1::MapStats stats;
  stats.set_resolution_m(mission.map.resolution_m());
  stats.set_occupied_voxels(voxels.CountState(nbv::VoxelState::kOccupied));
  stats.set_free_voxels(voxels.CountState(nbv::VoxelState::kFree));
  stats.set_unknown_voxels(voxels.CountState(nbv::VoxelState::kUnknown));
  stats.set_scans(static_cast<std::uint32_t>(mission.scan_ids.size()));
  return stats;
}

// Overrides the phase's defaults with every non-zero field of the request's settings (NaN and negative values too:
// PhasedSettings::Validate refuses them rather than this ignoring them).
void ApplyGiven(const v1::PlannerSettings& given, nbv::PhaseSettings& phase, nbv::NbvSettings& common) {
  if (given.resolution_m() != 0.0) phase.resolution_m = given.resolution_m();
  if (given.fov_min_deg() != 0.0 || given.fov_max_deg() != 0.0) {
    phase.fov_min_deg = given.fov_min_deg();
    phase.fov_max_deg = given.fov_max_deg();
  }
  if (given.lambda_per_m() != 0.0) common.lambda_per_m = given.lambda_per_m();
  if (given.stop_unknown_voxels() > 0) phase.stop_unknown_voxels = given.stop_unknown_voxels();
  if (given.max_scans() > 0) common.max_scans = given.max_scans();
}

// The request's strategy as the lib names it (UNSPECIFIED: the default); none when unknown to the proto or the lib.
std::optional<nbv::Strategy> StrategyOf(v1::PlannerStrategy strategy) {
  const std::optional<std::string> word = v1::EnumWord(strategy);
  return word ? nbv::ParseStrategy(*word) : std::nullopt;
}

v1::PlannerStrategy ProtoStrategy(nbv::Strategy strategy) {
  return v1::EnumFromWord<v1::PlannerStrategy>(nbv::StrategyName(strategy)).value_or(v1::PLANNER_STRATEGY_UNSPECIFIED);
}

// The phases' defaults (BIMBot: structural 0.4 m, -60..90 deg; MEP 0.1 m, 30..90 deg), overridden by the request:
// `settings` for the requested phase, `mep_settings` for the MEP phase an advance switches to.
nbv::PhasedSettings SettingsOf(const v1::PlanRequest& request, nbv::Strategy strategy, const ServiceLimits& limits) {
  nbv::PhasedSettings settings;
  settings.common.strategy = strategy;
  settings.common.random_seed = request.random_seed();
  if (request.scan_step_deg() != 0.0) settings.common.scan_step_deg = request.scan_step_deg();
  ApplyGiven(request.settings(), request.phase() == v1::PHASE_MEP ? settings.mep : settings.structural,
             settings.common);
  if (request.has_mep_settings()) ApplyGiven(request.mep_settings(), settings.mep, settings.common);
  if (request.stop_surface_fraction() != 0.0) {
    settings.structural.stop_surface_fraction = request.stop_surface_fraction();
    settings.mep.stop_surface_fraction = request.stop_surface_fraction();
  }
  settings.mep_phase = request.advance_phase();
  for (const v1::Pose2D& blocked : request.blocked_targets()) {
    settings.common.blocked_targets.emplace_back(blocked.x(), blocked.y());
  }
  if (request.blocked_radius_m() != 0.0) settings.common.blocked_radius_m = request.blocked_radius_m();
  settings.common.max_range_m = request.max_range_m() != 0.0 ? request.max_range_m() : limits.default_max_range_m;
  settings.common.scanner_height_m = request.scanner_height_m() != 0.0 ? request.scanner_height_m()
                                     : request.robot_pose().z() > 0.0  ? request.robot_pose().z()
                                                                       : limits.default_scanner_height_m;
  return settings;
}

v1::Pose2D ToPose2D(double x, double y, double yaw_rad) {
  v1::Pose2D pose;
  pose.set_x(x);
  pose.set_y(y);
  pose.set_yaw_rad(yaw_rad);
  return pose;
}

void FillPlan(const nbv::NbvPlan& result, v1::Phase phase, const v1::PlanRequest& request, v1::Plan& plan) {
  plan.set_after_scan(request.after_scan());
  plan.set_phase(phase);
  plan.set_stop(result.stop);
  plan.set_stop_reason(result.stop_reason);
  *plan.mutable_next_pose() = ToPose2D(result.next_pose.x, result.next_pose.y, result.next_pose.yaw_rad);
  plan.set_scanner_height_m(result.scanner_height_m);
  // Each waypoint faces along the leg that reaches it; the first keeps the robot's heading.
  double yaw = YawOf(ToIsometry(request.robot_pose()));
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    if (i > 0) {
      const Eigen::Vector2d leg = result.path[i] - result.path[i - 1];
      yaw = std::atan2(leg.y(), leg.x());
    }
    *plan.add_path() = ToPose2D(result.path[i].x(), result.path[i].y(), yaw);
  }
  plan.set_gain(result.gain);
  plan.set_unknown_voxels(result.unknown_voxels);
  for (const nbv::ScoredCandidate& candidate : result.top_candidates) {
    v1::Candidate* out = plan.add_top_candidates();
    out->set_x(candidate.xy.x());
    out->set_y(candidate.xy.y());
    out->set_gain(candidate.gain);
    out->set_score(candidate.score);
  }
  plan.set_planning_time_s(result.planning_time_s);
  plan.set_path_length_m(result.path_length_m);
}

void FillDetails(const nbv::PhasedPlan& phased, v1::Phase phase, v1::PlanResponse& response) {
  const nbv::NbvPlan& result = phased.plan;
  response.set_phase(phase);
  response.set_scan_fov_min_deg(result.fov_min_deg);
  response.set_scan_fov_max_deg(result.fov_max_deg);
  response.set_phase_advanced(phased.phase_advanced);
  response.set_mission_complete(phased.mission_complete);
  response.set_strategy(ProtoStrategy(result.strategy));
  response.set_resolution_m(result.resolution_m);
  for (const nbv::ScoredCandidate& candidate : result.top_candidates) {
    v1::CandidateDetail* out = response.add_candidates();
    out->set_x(candidate.xy.x());
    out->set_y(candidate.xy.y());
    out->set_unknown_voxels(candidate.gain);
    out->set_value(candidate.value);
    out->set_surface_gain(candidate.surface_gain);
    out->set_unknown_gain(candidate.unknown_gain);
    out->set_path_length_m(candidate.path_length_m);
    out->set_expected_overlap(candidate.expected_overlap);
    out->set_score(candidate.score);
  }
}

// Synchronous service: a plan is up to seconds of CPU work, which would stall the callback API's shared executor.
class PlannerService final : public v1::Planner::Service {
 public:
  // Every call but health needs the `service` role (the mission service's token).
  PlannerService(nbv::OccupancyMapSettings map_settings, ServiceLimits limits, const auth::Authenticator& authenticator)
      : limits_(limits),
        maps_(limits.max_missions, [map_settings] { return std::make_shared<MissionMap>(map_settings); }),
        authenticator_(authenticator) {}

  grpc::Status InsertScan(grpc::ServerContext* context, const v1::InsertScanRequest* request,
                          v1::InsertScanResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Insert(request, response); });
  }

  grpc::Status PlanNextView(grpc::ServerContext* context, const v1::PlanRequest* request,
                            v1::PlanResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Plan(request, response); });
  }

  grpc::Status GetMapSnapshot(grpc::ServerContext* context, const v1::GetMapSnapshotRequest* request,
                              v1::MapSnapshot* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Snapshot(request, response); });
  }

  grpc::Status LoadMapSnapshot(grpc::ServerContext* context, const v1::LoadMapSnapshotRequest* request,
                               v1::LoadMapSnapshotResponse* response) override {
    const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
    if (!authorization) return auth::StatusOf(authorization);
    return Handle([&] { return Load(request, response); });
  }

 private:
  grpc::Status Insert(const v1::InsertScanRequest* request, v1::InsertScanResponse* response) {
    if (request->mission_id().empty() || request->scan_id().empty()) {
      return {grpc::StatusCode::INVALID_ARGUMENT, "mission_id and scan_id are required"};
    }
    if (request->chunks_size() == 0) return {grpc::StatusCode::INVALID_ARGUMENT, "the scan has no chunks"};
    const std::shared_ptr<MissionMap> mission = maps_.Get(request->mission_id());
    {
      const std::lock_guard lock(mission->mutex);
      if (mission->scan_ids.count(request->scan_id())) {
        response->set_scans_in_map(static_cast<std::uint32_t>(mission->scan_ids.size()));
        spdlog::info("event=scan_already_in_map mission={} scan={}", request->mission_id(), request->scan_id());
        return grpc::Status::OK;
      }
    }
    const PointCloud scanner_points = UnpackChunks(request->chunks(), limits_.max_points_per_scan);
    const Eigen::Isometry3d pose = ToIsometry(request->pose());
    if (!pose.matrix().allFinite()) return {grpc::StatusCode::INVALID_ARGUMENT, "the scanner pose is not finite"};
    const PointCloud mission_points = Transformed(scanner_points, pose);
    const double max_range_m = request->max_range_m() > 0.0 ? request->max_range_m() : limits_.default_max_range_m;

    const std::lock_guard lock(mission->mutex);
    if (mission->scan_ids.insert(request->scan_id()).second) {
      mission->map.InsertScan(mission_points, pose.translation(), max_range_m);
      mission->scan_order.push_back(request->scan_id());
    }
    response->set_scans_in_map(static_cast<std::uint32_t>(mission->scan_ids.size()));
    spdlog::info("event=scan_inserted mission={} scan={} points={} resolution_m={} scans_in_map={}",
                 request->mission_id(), request->scan_id(), scanner_points.size(), mission->map.resolution_m(),
                 mission->scan_ids.size());
    return grpc::Status::OK;
  }

  grpc::Status Plan(const v1::PlanRequest* request, v1::PlanResponse* response) {
    if (request->mission_id().empty()) return {grpc::StatusCode::INVALID_ARGUMENT, "mission_id is required"};
    const std::optional<nbv::Strategy> strategy = StrategyOf(request->strategy());
    if (!strategy) {
      return {grpc::StatusCode::INVALID_ARGUMENT,
              fmt::format("unknown strategy {} (known: {})", static_cast<int>(request->strategy()),
                          nbv::KnownStrategyNames())};
    }
    const nbv::PhasedSettings phased_settings = SettingsOf(*request, *strategy, limits_);
    if (const std::optional<std::string> invalid = phased_settings.Validate()) {
      return {grpc::StatusCode::INVALID_ARGUMENT, "planner settings: " + *invalid};
    }
    const std::shared_ptr<MissionMap> mission = maps_.Get(request->mission_id());
    const std::lock_guard lock(mission->mutex);
    std::vector<std::string> missing;
    for (const std::string& id : request->map_scan_ids()) {
      if (!mission->scan_ids.count(id)) missing.push_back(id);
    }
    if (!missing.empty()) return MissingScansStatus("the occupancy map", missing, *response);
    if (mission->scan_ids.empty()) return {grpc::StatusCode::FAILED_PRECONDITION, "the occupancy map holds no scans"};

    // The phase decides the resolution; switching phases rebuilds the octree from the stored scans.
    const Eigen::Isometry3d robot = ToIsometry(request->robot_pose());
    const nbv::Phase requested = request->phase() == v1::PHASE_MEP ? nbv::Phase::kMep : nbv::Phase::kStructural;
    const nbv::PhasedPlan phased = nbv::PlanPhased(
        mission->map, {robot.translation().x(), robot.translation().y(), YawOf(robot)}, requested, phased_settings);
    const nbv::NbvPlan& result = phased.plan;
    const v1::Phase phase = phased.phase == nbv::Phase::kMep ? v1::PHASE_MEP : v1::PHASE_STRUCTURAL;
    FillPlan(result, phase, *request, *response->mutable_plan());
    FillDetails(phased, phase, *response);
    const nbv::NbvSettings settings = nbv::SettingsFor(phased_settings, phased.phase);
    spdlog::info(
        "event=planned mission={} after_scan={} strategy={} phase={} resolution_m={} stop={} reason=\"{}\" "
        "next_x={:.2f} "
        "next_y={:.2f} gain={} unknown_voxels={} candidates={} reachable_cells={} path_length_m={:.2f} "
        "planning_time_s={:.3f}",
        request->mission_id(), request->after_scan(), nbv::StrategyName(result.strategy),
        v1::Phase_Name(response->plan().phase()), settings.resolution_m, result.stop, result.stop_reason,
        result.next_pose.x, result.next_pose.y, result.gain, result.unknown_voxels, result.candidates_evaluated,
        result.reachable_cells, result.path_length_m, result.planning_time_s);
    return grpc::Status::OK;
  }

  grpc::Status Snapshot(const v1::GetMapSnapshotRequest* request, v1::MapSnapshot* response) {
    if (request->mission_id().empty()) return {grpc::StatusCode::INVALID_ARGUMENT, "mission_id is required"};
    const std::shared_ptr<MissionMap> mission = maps_.Find(request->mission_id());
    if (!mission) return {grpc::StatusCode::NOT_FOUND, "no map for mission " + request->mission_id()};
    const std::lock_guard lock(mission->mutex);
    if (mission->scan_ids.empty()) return {grpc::StatusCode::NOT_FOUND, "the map holds no scans"};
    response->set_mission_id(request->mission_id());
    for (const std::string& id : mission->scan_order) response->add_scan_ids(id);
    response->set_data(mission->map.Serialize());
    *response->mutable_stats() = StatsOf(*mission);
    spdlog::info("event=map_snapshot mission={} scans={} bytes={} resolution_m={}", request->mission_id(),
                 mission->scan_order.size(), response->data().size(), mission->map.resolution_m());
    return grpc::Status::OK;
  }

  grpc::Status Load(const v1::LoadMapSnapshotRequest* request, v1::LoadMapSnapshotResponse* response) {
    const v1::MapSnapshot& snapshot = request->snapshot();
    if (snapshot.mission_id().empty()) return {grpc::StatusCode::INVALID_ARGUMENT, "mission_id is required"};
    const std::set<std::string> ids(snapshot.scan_ids().begin(), snapshot.scan_ids().end());
    if (ids.size() != static_cast<std::size_t>(snapshot.scan_ids_size())) {
      return {grpc::StatusCode::INVALID_ARGUMENT, "the snapshot lists a scan twice"};
    }
    const std::shared_ptr<MissionMap> mission = maps_.Get(snapshot.mission_id());
    const std::lock_guard lock(mission->mutex);
    // A map that has every scan of the snapshot is as new or newer: keep it.
    const bool newer = std::includes(mission->scan_ids.begin(), mission->scan_ids.end(), ids.begin(), ids.end());
    if (!newer) {
      std::optional<nbv::OccupancyMap> loaded;
      try {
        loaded.emplace(nbv::OccupancyMap::Deserialize(snapshot.data(), limits_.max_snapshot_bytes));
      } catch (const std::exception& error) {
        // Whatever the reader throws, a snapshot it cannot read is the caller's to fix.
        throw std::invalid_argument(std::string("the snapshot cannot be read: ") + error.what());
      }
      if (loaded->scan_count() != ids.size()) {
        return {grpc::StatusCode::INVALID_ARGUMENT,
                fmt::format("the snapshot lists {} scans but its map holds {}", ids.size(), loaded->scan_count())};
      }
      mission->map = std::move(*loaded);
      mission->scan_ids = ids;
      mission->scan_order.assign(snapshot.scan_ids().begin(), snapshot.scan_ids().end());
    }
    response->set_loaded(!newer);
    response->set_scans_in_map(static_cast<std::uint32_t>(mission->scan_ids.size()));
    *response->mutable_stats() = StatsOf(*mission);
    spdlog::info("event=map_snapshot_loaded mission={} loaded={} scans_in_map={} resolution_m={}",
                 snapshot.mission_id(), !newer, mission->scan_ids.size(), mission->map.resolution_m());
    return grpc::Status::OK;
  }

  ServiceLimits limits_;
  PerMissionCache<MissionMap> maps_;
  const auth::Authenticator& authenticator_;
};

}  // namespace
}  // namespace vantage

int main(int argc, char** argv) {
  using vantage::FlagSpec;
  std::vector<FlagSpec> specs = {
      FlagSpec{"listen", "127.0.0.1:50062", "address to listen on", "VANTAGE_NBV_LISTEN"},
      FlagSpec{"log-level", "info", "trace, debug, info, warn, error", "VANTAGE_LOG_LEVEL"},
      FlagSpec{"max-missions", "16", "mission maps kept in memory (least recently used evicted)",
               "VANTAGE_NBV_MAX_MISSIONS"},
      FlagSpec{"max-points", "16777216", "largest scan accepted, in points", "VANTAGE_NBV_MAX_POINTS"},
  };
  for (FlagSpec& spec : vantage::ServiceTokenFlagSpecs(true)) specs.push_back(std::move(spec));
  for (FlagSpec& spec : vantage::ServerTransportFlagSpecs()) specs.push_back(std::move(spec));
  const vantage::Flags flags(argc, argv,
                             "vantage-nbv: next-best-view planning over a mission's occupancy map (BIMBot Algorithm 2)",
                             std::move(specs));
  vantage::SetupLogging("nbv", flags.Get("log-level"));

  vantage::ServiceLimits limits;
  limits.max_missions = static_cast<std::size_t>(std::max(1L, flags.GetInt("max-missions")));
  limits.max_points_per_scan = static_cast<std::uint64_t>(std::max(1L, flags.GetInt("max-points")));
  const vantage::auth::StaticTokens service_tokens = vantage::RequireServiceTokens(flags);
  vantage::PlannerService service(vantage::nbv::OccupancyMapSettings{}, limits, service_tokens);
  vantage::GrpcServerSettings server_settings;
  server_settings.listen_address = flags.Get("listen");
  vantage::ApplyServerTransportFlags(flags, server_settings);
  return vantage::ServeUntilStopped(server_settings, {&service});
}
