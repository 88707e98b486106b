#include "mission/orchestrator.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "mission/rescan_route.hpp"
#include "mission/state_machine.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/task_pose.hpp"
#include "mission/unreached_goals.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::mission {
namespace {

// A call that failed for a reason retrying cannot fix: the mission fails with the message.
struct StepFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void CheckOk(const grpc::Status& status, const std::string& what) {
  if (!status.ok()) throw StepFailed(what + " failed: " + status.error_message());
}

std::vector<std::string> ScanIds(const std::vector<RegisteredScan>& scans) {
  std::vector<std::string> ids;
  for (const RegisteredScan& scan : scans) ids.push_back(scan.scan_id);
  return ids;
}

const RegisteredScan* FindRegistered(const std::vector<RegisteredScan>& scans, const std::string& id) {
  for (const RegisteredScan& scan : scans) {
    if (scan.scan_id == id) return &scan;
  }
  return nullptr;
}

}  // namespace

Orchestrator::Orchestrator(Store& store, ChangeNotifier& notifier,
                           std::unique_ptr<v1::Registration::StubInterface> registration,
                           std::unique_ptr<v1::Planner::StubInterface> planner, OrchestratorSettings settings)
    : store_(store),
      notifier_(notifier),
      registration_(std::move(registration)),
      planner_(std::move(planner)),
      settings_(std::move(settings)) {}

Orchestrator::~Orchestrator() { Stop(); }

void Orchestrator::Start() {
  calls_.Reset();
  worker_ = std::thread([this] {
    spdlog::info("event=orchestrator_started");
    while (!calls_.Stopped()) {
      const std::uint64_t seen = notifier_.Version();
      bool worked = false;
      try {
        worked = RunOnce();
      } catch (const std::exception& error) {
        spdlog::error("event=orchestrator_pass_failed reason=\"{}\"", error.what());
      }
      if (!worked && !calls_.Stopped()) notifier_.WaitForChange(seen, settings_.idle_poll);
    }
    spdlog::info("event=orchestrator_stopped");
  });
}

void Orchestrator::Stop() {
  calls_.CancelAll();
  notifier_.Notify();
  if (worker_.joinable()) worker_.join();
}

bool Orchestrator::RunOnce() {
  bool worked = false;
  for (const std::string& mission_id : store_.ActiveMissionIds()) {
    if (calls_.Stopped()) break;
    try {
      // Keep stepping a mission while it has work, so one scan goes registration → plan in one pass.
      while (!calls_.Stopped() && Step(mission_id)) worked = true;
    } catch (const ServiceUnavailable& error) {
      spdlog::warn("event=step_postponed mission={} reason=\"{}\"", mission_id, error.what());
    } catch (const StepFailed& error) {
      Fail(mission_id, error.what());
      worked = true;
    } catch (const TransitionError& error) {
      // Someone else moved the mission on (an operator aborted it, say): nothing to do for this step.
      spdlog::info("event=step_skipped mission={} reason=\"{}\"", mission_id, error.what());
    } catch (const StoreConflict& error) {
      spdlog::info("event=step_skipped mission={} reason=\"{}\"", mission_id, error.what());
    }
  }
  return worked;
}

bool Orchestrator::Step(const std::string& mission_id) {
  std::optional<v1::Mission> mission = store_.GetMission(mission_id);
  if (!mission || IsTerminal(mission->state()) || mission->state() == v1::MISSION_STATE_PAUSED) return false;
  // Created and moving missions wait for the robot; only take the lease (a connection) when there may be work.
  const bool may_have_work =
      mission->state() == v1::MISSION_STATE_REGISTERING || mission->state() == v1::MISSION_STATE_PLANNING ||
      (mission->state() == v1::MISSION_STATE_SCANNING && store_.NextUnregisteredScan(mission_id));
  if (!may_have_work) return false;
  const std::unique_ptr<MissionLease> lease = store_.TryLeaseMission(mission_id);
  if (!lease) return false;
  // Re-read under the lease: another worker may have taken a step in between.
  mission = store_.GetMission(mission_id);
  if (!mission || IsTerminal(mission->state()) || mission->state() == v1::MISSION_STATE_PAUSED) return false;

  if (const std::optional<v1::ScanHeader> scan = store_.NextUnregisteredScan(mission_id)) {
    Register(*mission, *scan);
    return true;
  }
  const std::optional<LastRegistration> last = store_.LastRegistered(mission_id);
  if (!last) return false;  // waiting for the first scan
  const std::optional<StoredPlan> plan = store_.FindPlan(mission_id, last->header.sequence(), mission->phase());
  const bool deciding =
      mission->state() == v1::MISSION_STATE_REGISTERING || mission->state() == v1::MISSION_STATE_PLANNING;
  if (!plan) {
    // A plan exists for every registered scan once it has been followed; none yet means this step is due.
    if (!deciding) return false;
    if (last->passed) {
      Plan(*mission, *last);
    } else {
      Rescan(*mission, *last);
    }
    return true;
  }
  if (deciding) {
    // The plan was stored but the process stopped before the mission followed it.
    if (plan->kind == "rescan") {
      store_.TransitionMission(mission_id, v1::MISSION_STATE_MOVING, "rescan after a failed registration");
    } else {
      ApplyPlan(*mission, plan->plan);
    }
    notifier_.Notify();
    return true;
  }
  return false;
}

void Orchestrator::Register(const v1::Mission& mission, const v1::ScanHeader& scan) {
  const std::string& mission_id = mission.mission_id();
  store_.TransitionMission(mission_id, v1::MISSION_STATE_REGISTERING,
                           "registering scan " + std::to_string(scan.sequence()));
  notifier_.Notify();
  const std::vector<RegisteredScan> registered = store_.RegisteredScans(mission_id);
  v1::RegisterScanRequest request;
  request.set_mission_id(mission_id);
  request.set_scan_id(scan.scan_id());
  request.set_first_scan(registered.empty());
  request.set_scanner_height_m(scan.scanner().scanner_height_m() > 0 ? scan.scanner().scanner_height_m()
                                                                     : mission.settings().scanner_height_m());
  for (v1::PackedCloud& chunk : store_.LoadChunks(scan.scan_id())) *request.add_chunks() = std::move(chunk);
  request.set_method(mission.settings().registration_method());
  if (!registered.empty()) {
    *request.mutable_prior() = ToProto(PriorFromOdometry(registered.back(), scan.odometry_pose()), "mission");
    for (const RegisteredScan& map_scan : registered) request.add_map_scan_ids(map_scan.scan_id);
    // NDT starts from the robot's IMU motion when it measured one from a scan in the map (not from a rescanned one).
    if (request.method() == "ndt" && scan.has_imu_motion() &&
        FindRegistered(registered, scan.imu_motion_from_scan_id()) != nullptr) {
      *request.mutable_relative_motion() = scan.imu_motion();
      request.set_motion_from_scan_id(scan.imu_motion_from_scan_id());
    }
  }
  spdlog::info("mission={} scan={} event=registering sequence={} first_scan={} map_scans={} method={} prior={}",
               mission_id, scan.scan_id(), scan.sequence(), request.first_scan(), registered.size(),
               request.method().empty() ? "icp" : request.method(), request.has_relative_motion() ? "imu" : "odometry");

  v1::RegisterScanResponse response;
  for (int round = 0;; ++round) {
    response.Clear();
    const grpc::Status status = CallWithRetry(
        "Registration.RegisterScan", settings_.registration_deadline, settings_.retry, calls_,
        [&](grpc::ClientContext& context) { return registration_->RegisterScan(&context, request, &response); });
    if (status.error_code() == grpc::StatusCode::FAILED_PRECONDITION && round < settings_.max_resync_rounds) {
      // The ids travel in the message and, as a serialized response, in the status details.
      v1::RegisterScanResponse details;
      details.ParseFromString(status.error_details());
      const std::vector<std::string> missing = MissingScanIds(
          status, {details.missing_scan_ids().begin(), details.missing_scan_ids().end()}, ScanIds(registered));
      spdlog::info("mission={} scan={} event=registration_resync missing={}", mission_id, scan.scan_id(),
                   missing.empty() ? registered.size() : missing.size());
      for (const std::string& id : missing.empty() ? ScanIds(registered) : missing) {
        PutIntoRegistrationMap(mission_id, id, FindRegistered(registered, id)->estimated_pose, true);
      }
      continue;
    }
    CheckOk(status, "Registration.RegisterScan of scan " + scan.scan_id());
    break;
  }

  v1::Pose pose = response.pose();
  pose.set_frame("mission");
  store_.SaveRegistration(mission_id, scan.scan_id(), pose, response.quality());
  const v1::RegistrationQuality& quality = response.quality();
  spdlog::info(
      "mission={} scan={} event=registered passed={} fitness={:.4f} rmse_m={:.5f} overlap={:.3f} time_s={:.3f} "
      "reason=\"{}\"",
      mission_id, scan.scan_id(), quality.passed(), quality.fitness(), quality.inlier_rmse_m(), quality.overlap(),
      quality.time_s(), quality.reason());
  if (quality.passed()) {
    // Commit the registered points into the registration map (the cache holds them from RegisterScan).
    PutIntoRegistrationMap(mission_id, scan.scan_id(), pose, false);
    if (settings_.refine_poses && !registered.empty()) {
      std::vector<RegisteredScan> with_this = registered;
      with_this.push_back(RegisteredScan{scan.scan_id(), scan.sequence(), scan.odometry_pose(), pose, scan.scanner()});
      RefinePoses(mission_id, with_this);
    }
    store_.TransitionMission(mission_id, v1::MISSION_STATE_PLANNING,
                             "scan " + std::to_string(scan.sequence()) + " registered");
  }
  notifier_.Notify();
}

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

void Orchestrator::RefinePoses(const std::string& mission_id, const std::vector<RegisteredScan>& registered) {
  v1::RefineMissionRequest request;
  request.set_mission_id(mission_id);
  for (const RegisteredScan& scan : registered) request.add_map_scan_ids(scan.scan_id);  // the reference first
  v1::RefineMissionResponse response;
  grpc::Status status;
  for (int round = 0; round <= settings_.max_resync_rounds; ++round) {
    response.Clear();
    status = CallWithRetry(
        "Registration.RefineMission", settings_.registration_deadline, settings_.retry, calls_,
        [&](grpc::ClientContext& context) { return registration_->RefineMission(&context, request, &response); });
    if (status.error_code() != grpc::StatusCode::FAILED_PRECONDITION) break;
    v1::RefineMissionResponse details;
    details.ParseFromString(status.error_details());
    const std::vector<std::string> missing = MissingScanIds(
        status, {details.missing_scan_ids().begin(), details.missing_scan_ids().end()}, ScanIds(registered));
    for (const std::string& id : missing.empty() ? ScanIds(registered) : missing) {
      PutIntoRegistrationMap(mission_id, id, FindRegistered(registered, id)->estimated_pose, true);
    }
  }
  if (!status.ok()) {
    // Refinement improves poses that are already good; without it the sequential ones stand.
    spdlog::warn("mission={} event=refinement_skipped reason=\"{}\"", mission_id, status.error_message());
    return;
  }
  std::vector<std::pair<std::string, v1::Pose>> poses;
  for (const v1::ScanPose& refined : response.poses()) {
    v1::Pose pose = refined.pose();
    pose.set_frame("mission");
    poses.emplace_back(refined.scan_id(), pose);
  }
  store_.SaveRefinedPoses(mission_id, poses, response.largest_change_m());
  spdlog::info(
      "mission={} event=poses_refined scans={} edges={} new_pairs={} iterations={} largest_change_m={:.5f} "
      "time_s={:.3f}",
      mission_id, poses.size(), response.edges(), response.new_pairs(), response.iterations(),
      response.largest_change_m(), response.time_s());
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

void Orchestrator::Plan(const v1::Mission& mission, const LastRegistration& last) {
  const std::string& mission_id = mission.mission_id();
  const std::string& scan_id = last.header.scan_id();
  store_.TransitionMission(mission_id, v1::MISSION_STATE_PLANNING,
                           "planning after scan " + std::to_string(last.header.sequence()));
  notifier_.Notify();
  const std::vector<RegisteredScan> registered = store_.RegisteredScans(mission_id);
  const double max_range_m =
      last.header.scanner().max_range_m() > 0 ? last.header.scanner().max_range_m() : settings_.defaults.max_range_m;
  v1::Plan plan;
  if (registered.size() >= mission.settings().planner().max_scans()) {
    plan.set_after_scan(last.header.sequence());
    plan.set_phase(mission.phase());
    plan.set_stop(true);
    plan.set_stop_reason("the mission's cap of " + std::to_string(mission.settings().planner().max_scans()) +
                         " registered scans is reached");
  } else {
    // The phase's map may not hold this scan yet; inserting twice is harmless (the planner keys scans by id).
    InsertIntoPlannerMap(mission, scan_id, last.estimated_pose, max_range_m);
    v1::PlanRequest request;
    request.set_mission_id(mission_id);
    for (const RegisteredScan& scan : registered) request.add_map_scan_ids(scan.scan_id);
    *request.mutable_robot_pose() = last.estimated_pose;
    request.set_phase(mission.phase());
    *request.mutable_settings() = PlannerSettingsFor(mission.settings(), mission.phase(), settings_.defaults);
    request.set_scanner_height_m(mission.settings().scanner_height_m());
    request.set_max_range_m(max_range_m);
    request.set_after_scan(last.header.sequence());
    request.set_strategy(mission.settings().planner_strategy());
    request.set_scan_step_deg(WithDefaults(mission.settings(), settings_.defaults).horizontal_step_deg());
    const std::vector<v1::Pose2D> unreached =
        UnreachedGoals(store_.ListPlans(mission_id), registered, settings_.goal_reached_within_m);
    for (const v1::Pose2D& goal : unreached) *request.add_blocked_targets() = goal;
    if (!unreached.empty()) {
      spdlog::info("mission={} scan={} event=unreached_goals count={}", mission_id, scan_id, unreached.size());
    }
    v1::PlanResponse response;
    for (int round = 0;; ++round) {
      response.Clear();
      const grpc::Status status = CallWithRetry(
          "Planner.PlanNextView", settings_.planner_deadline, settings_.retry, calls_,
          [&](grpc::ClientContext& context) { return planner_->PlanNextView(&context, request, &response); });
      if (status.error_code() == grpc::StatusCode::FAILED_PRECONDITION && round < settings_.max_resync_rounds) {
        v1::PlanResponse details;
        details.ParseFromString(status.error_details());
        const std::vector<std::string> missing = MissingScanIds(
            status, {details.missing_scan_ids().begin(), details.missing_scan_ids().end()}, ScanIds(registered));
        spdlog::info("mission={} scan={} event=planner_resync missing={}", mission_id, scan_id,
                     missing.empty() ? registered.size() : missing.size());
        // A planner that lost the map (restarted) takes the stored snapshot; it then names only the scans after it.
        if (round == 0 && ResumePlannerFromSnapshot(mission_id, registered)) continue;
        for (const std::string& id : missing.empty() ? ScanIds(registered) : missing) {
          InsertIntoPlannerMap(mission, id, FindRegistered(registered, id)->estimated_pose, max_range_m);
        }
        continue;
      }
      CheckOk(status, "Planner.PlanNextView after scan " + scan_id);
      break;
    }
    plan = response.plan();
    plan.set_after_scan(last.header.sequence());
    plan.set_phase(mission.phase());
  }
  store_.SavePlan(mission_id, plan, "nbv");
  if (settings_.map_snapshot_every_scans > 0 && !plan.stop() &&
      registered.size() % settings_.map_snapshot_every_scans == 0) {
    SaveMapSnapshot(mission_id);
  }
  spdlog::info(
      "mission={} scan={} event=planned stop={} next=({:.2f},{:.2f}) gain={:.1f} unknown_voxels={} "
      "time_s={:.3f} reason=\"{}\"",
      mission_id, scan_id, plan.stop(), plan.next_pose().x(), plan.next_pose().y(), plan.gain(), plan.unknown_voxels(),
      plan.planning_time_s(), plan.stop_reason());
  ApplyPlan(mission, plan);
  notifier_.Notify();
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
  store_.AppendEvent(mission_id, "planner.resumed",
                     "{\"from_snapshot_scans\": " + std::to_string(request.snapshot().scan_ids_size()) + "}");
  return true;
}

void Orchestrator::ApplyPlan(const v1::Mission& mission, const v1::Plan& plan) {
  const std::string& mission_id = mission.mission_id();
  if (!plan.stop()) {
    store_.TransitionMission(mission_id, v1::MISSION_STATE_MOVING, "moving to the next view");
    return;
  }
  const bool mep_phase = mission.settings().has_mep_phase() ? mission.settings().mep_phase() : settings_.mep_phase;
  if (mep_phase && mission.phase() == v1::PHASE_STRUCTURAL) {
    // The structural map is complete; the next plan is made in the MEP phase from the same scans.
    store_.TransitionMission(mission_id, v1::MISSION_STATE_PLANNING, "structural phase done: " + plan.stop_reason(),
                             v1::PHASE_MEP);
    return;
  }
  store_.TransitionMission(mission_id, v1::MISSION_STATE_COMPLETED,
                           plan.stop_reason().empty() ? "coverage reached" : plan.stop_reason());
  spdlog::info("mission={} event=completed reason=\"{}\"", mission_id, plan.stop_reason());
}

void Orchestrator::Rescan(const v1::Mission& mission, const LastRegistration& last) {
  const std::string& mission_id = mission.mission_id();
  const std::uint32_t failures = store_.ConsecutiveFailedRegistrations(mission_id);
  if (failures > settings_.max_consecutive_failed_scans) {
    throw StepFailed(std::to_string(failures) +
                     " consecutive scans failed registration; last: " + last.quality.reason());
  }
  v1::Plan plan;
  plan.set_after_scan(last.header.sequence());
  plan.set_phase(mission.phase());
  plan.set_scanner_height_m(mission.settings().scanner_height_m());
  const std::vector<RegisteredScan> registered = store_.RegisteredScans(mission_id);
  std::vector<v1::Pose2D> route;
  if (!registered.empty()) {
    const std::optional<StoredPlan> away = store_.FindPlan(mission_id, registered.back().sequence, mission.phase());
    if (away && away->kind == "nbv") {
      route = RetreatAlongPath({away->plan.path().begin(), away->plan.path().end()}, failures);
    }
  }
  if (!route.empty()) {
    for (const v1::Pose2D& waypoint : route) *plan.add_path() = waypoint;
    *plan.mutable_next_pose() = route.back();
    double length_m = 0.0;
    for (std::size_t i = 1; i < route.size(); ++i) {
      length_m += std::hypot(route[i].x() - route[i - 1].x(), route[i].y() - route[i - 1].y());
    }
    plan.set_path_length_m(length_m);
  } else if (!registered.empty()) {
    // Step sideways from where odometry says the failed scan was (its pose estimate is not to be trusted),
    // alternating directions so repeated failures do not walk off in one direction.
    const Eigen::Isometry3d prior = PriorFromOdometry(registered.back(), last.header.odometry_pose());
    const double yaw = YawOf(prior);
    const double side = (failures % 2 == 1 ? 1.0 : -1.0) * M_PI / 2.0;
    v1::Pose2D nudged;
    nudged.set_x(prior.translation().x() + settings_.rescan_nudge_m * std::cos(yaw + side));
    nudged.set_y(prior.translation().y() + settings_.rescan_nudge_m * std::sin(yaw + side));
    nudged.set_yaw_rad(yaw);
    *plan.mutable_next_pose() = nudged;
    *plan.add_path() = nudged;
    plan.set_path_length_m(settings_.rescan_nudge_m);
  }
  store_.SavePlan(mission_id, plan, "rescan");
  store_.TransitionMission(mission_id, v1::MISSION_STATE_MOVING,
                           "scan " + std::to_string(last.header.sequence()) + " failed registration (" +
                               last.quality.reason() + "); rescanning " +
                               (route.empty() ? "from a nudged pose" : "back along the path, nearer the map"));
  spdlog::warn("mission={} scan={} event=rescan reason=\"{}\"", mission_id, last.header.scan_id(),
               last.quality.reason());
  notifier_.Notify();
}

void Orchestrator::Fail(const std::string& mission_id, const std::string& reason) {
  spdlog::error("mission={} event=failed reason=\"{}\"", mission_id, reason);
  try {
    store_.TransitionMission(mission_id, v1::MISSION_STATE_FAILED, reason);
  } catch (const std::exception& error) {
    spdlog::warn("mission={} event=fail_not_recorded reason=\"{}\"", mission_id, error.what());
  }
  notifier_.Notify();
}

}  // namespace vantage::mission
