#include "mission/grpc/orchestrator.hpp"

#include <variant>

#include <spdlog/spdlog.h>

#include "mission/grpc/step_failed.hpp"
#include "mission/lib/mission_step.hpp"
#include "mission/lib/rescan_route.hpp"
#include "mission/lib/state_machine.hpp"
#include "mission/lib/task_pose.hpp"
#include "mission/lib/unreached_goals.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::mission {
namespace {

// Calls `rpc` (with retries) until the service answers anything but FAILED_PRECONDITION, at most
// `max_resync_rounds` + 1 times. After each FAILED_PRECONDITION but the last, `resync(missing, round)` gives the
// service what it lacks: `missing` are the scan ids it named in the response it serialized into the status details.
template <typename Response, typename Rpc, typename Resync>
grpc::Status CallResyncing(const std::string& what, std::chrono::milliseconds deadline,
                           const OrchestratorSettings& settings, CallCanceller& calls, Response& response,
                           const Rpc& rpc, const Resync& resync) {
  for (int round = 0;; ++round) {
    response.Clear();
    const grpc::Status status = CallWithRetry(what, deadline, settings.retry, calls,
                                              [&](grpc::ClientContext& context) { return rpc(context, response); });
    if (status.error_code() != grpc::StatusCode::FAILED_PRECONDITION || round >= settings.max_resync_rounds) {
      return status;
    }
    Response details;
    details.ParseFromString(status.error_details());
    resync(std::vector<std::string>(details.missing_scan_ids().begin(), details.missing_scan_ids().end()), round);
  }
}

}  // namespace

Orchestrator::Orchestrator(Store& store, ChangeNotifier& notifier,
                           std::unique_ptr<v1::Registration::StubInterface> registration,
                           std::unique_ptr<v1::Planner::StubInterface> planner,
                           std::unique_ptr<v1::ThermalModel::StubInterface> thermal_model,
                           OrchestratorSettings settings)
    : store_(store),
      notifier_(notifier),
      registration_(std::move(registration)),
      planner_(std::move(planner)),
      thermal_model_(std::move(thermal_model)),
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
    } catch (const store::Conflict& error) {
      spdlog::info("event=step_skipped mission={} reason=\"{}\"", mission_id, error.what());
    }
  }
  return worked;
}

bool Orchestrator::Step(const std::string& mission_id) {
  // Most passes find nothing to do: only take the lease (a connection) when there may be work.
  std::optional<StoredMissionState> stored = store_.ReadMissionState(mission_id);
  if (!stored || std::holds_alternative<step::Wait>(DecideStep(*stored, settings_.mep_phase))) return false;
  const std::unique_ptr<MissionLease> lease = store_.TryLeaseMission(mission_id);
  if (!lease) return false;
  // Re-read under the lease: another worker may have taken a step in between.
  stored = store_.ReadMissionState(mission_id);
  if (!stored) return false;
  return std::visit([&](const auto& next) { return Take(stored->mission, next); },
                    DecideStep(*stored, settings_.mep_phase));
}

bool Orchestrator::Take(const v1::Mission& /*mission*/, const step::Wait& /*wait*/) { return false; }

bool Orchestrator::Take(const v1::Mission& mission, const step::RegisterScan& next) {
  if (mission.settings().kind() == v1::MISSION_KIND_CALIBRATION) {
    CalibrateCamera(mission, next.scan);
    return true;
  }
  Register(mission, next.scan);
  return true;
}

bool Orchestrator::Take(const v1::Mission& mission, const step::PlanNextView& next) {
  Plan(mission, next.last);
  return true;
}

bool Orchestrator::Take(const v1::Mission& mission, const step::Rescan& next) {
  Rescan(mission, next.last);
  return true;
}

bool Orchestrator::Take(const v1::Mission& mission, const step::Transition& next) {
  Apply(mission.mission_id(), next);
  notifier_.Notify();
  return true;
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
    if (request.method() == v1::REGISTRATION_METHOD_NDT && scan.has_imu_motion() &&
        FindRegistered(registered, scan.imu_motion_from_scan_id()) != nullptr) {
      *request.mutable_relative_motion() = scan.imu_motion();
      request.set_motion_from_scan_id(scan.imu_motion_from_scan_id());
    }
  }
  spdlog::info("mission={} scan={} event=registering sequence={} first_scan={} map_scans={} method={} prior={}",
               mission_id, scan.scan_id(), scan.sequence(), request.first_scan(), registered.size(),
               request.method() == v1::REGISTRATION_METHOD_NDT ? "ndt" : "icp",
               request.has_relative_motion() ? "imu" : "odometry");

  v1::RegisterScanResponse response;
  const grpc::Status status = CallResyncing(
      "Registration.RegisterScan", settings_.registration_deadline, settings_, calls_, response,
      [&](grpc::ClientContext& context, v1::RegisterScanResponse& answer) {
        return registration_->RegisterScan(&context, request, &answer);
      },
      [&](const std::vector<std::string>& missing, int /*round*/) {
        const std::size_t resent = ResendToRegistration(mission_id, missing, registered);
        spdlog::info("mission={} scan={} event=registration_resync missing={}", mission_id, scan.scan_id(), resent);
      });
  CheckOk(status, "Registration.RegisterScan of scan " + scan.scan_id());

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

void Orchestrator::RefinePoses(const std::string& mission_id, const std::vector<RegisteredScan>& registered) {
  v1::RefineMissionRequest request;
  request.set_mission_id(mission_id);
  for (const RegisteredScan& scan : registered) request.add_map_scan_ids(scan.scan_id);  // the reference first
  v1::RefineMissionResponse response;
  const grpc::Status status = CallResyncing(
      "Registration.RefineMission", settings_.registration_deadline, settings_, calls_, response,
      [&](grpc::ClientContext& context, v1::RefineMissionResponse& answer) {
        return registration_->RefineMission(&context, request, &answer);
      },
      [&](const std::vector<std::string>& missing, int /*round*/) {
        ResendToRegistration(mission_id, missing, registered);
      });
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

void Orchestrator::Plan(const v1::Mission& mission, const LastRegistration& last) {
  const std::string& mission_id = mission.mission_id();
  const std::string& scan_id = last.header.scan_id();
  store_.TransitionMission(mission_id, v1::MISSION_STATE_PLANNING,
                           "planning after scan " + std::to_string(last.header.sequence()));
  notifier_.Notify();
  const std::vector<RegisteredScan> registered = store_.RegisteredScans(mission_id);
  // The planes first: the step is retried until its plan is saved, so a thermal-model outage postpones it (and the
  // robot waits) as a planner outage does, and the planes stored when the mission completes hold every scan.
  SyncThermalModel(mission, registered);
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
    const grpc::Status status = CallResyncing(
        "Planner.PlanNextView", settings_.planner_deadline, settings_, calls_, response,
        [&](grpc::ClientContext& context, v1::PlanResponse& answer) {
          return planner_->PlanNextView(&context, request, &answer);
        },
        [&](const std::vector<std::string>& missing, int round) {
          const std::vector<RegisteredScan> resend = ScansToResend(missing, registered);
          spdlog::info("mission={} scan={} event=planner_resync missing={}", mission_id, scan_id, resend.size());
          // A planner that lost the map (restarted) takes the stored snapshot; it then names only the scans after it.
          if (round == 0 && ResumePlannerFromSnapshot(mission_id, registered)) return;
          for (const RegisteredScan& map_scan : resend) {
            InsertIntoPlannerMap(mission, map_scan.scan_id, map_scan.estimated_pose, max_range_m);
          }
        });
    CheckOk(status, "Planner.PlanNextView after scan " + scan_id);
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
  Apply(mission_id, TransitionAfterPlan(mission, plan, settings_.mep_phase));
  notifier_.Notify();
}

void Orchestrator::Apply(const std::string& mission_id, const step::Transition& transition) {
  store_.TransitionMission(mission_id, transition.to, transition.reason, transition.phase);
  if (transition.to == v1::MISSION_STATE_COMPLETED) {
    spdlog::info("mission={} event=completed reason=\"{}\"", mission_id, transition.reason);
  }
}

void Orchestrator::Rescan(const v1::Mission& mission, const LastRegistration& last) {
  const std::string& mission_id = mission.mission_id();
  const std::uint32_t failures = store_.ConsecutiveFailedRegistrations(mission_id);
  if (failures > settings_.max_consecutive_failed_scans) {
    throw StepFailed(std::to_string(failures) +
                     " consecutive scans failed registration; last: " + last.quality.reason());
  }
  const std::vector<RegisteredScan> registered = store_.RegisteredScans(mission_id);
  const std::optional<StoredPlan> away =
      registered.empty() ? std::nullopt : store_.FindPlan(mission_id, registered.back().sequence, mission.phase());
  const RescanPlan rescan = PlanRescan(mission, last, registered, away, failures, settings_.rescan_nudge_m);
  store_.SavePlan(mission_id, rescan.plan, "rescan");
  store_.TransitionMission(mission_id, v1::MISSION_STATE_MOVING,
                           "scan " + std::to_string(last.header.sequence()) + " failed registration (" +
                               last.quality.reason() + "); rescanning " +
                               (rescan.retreats ? "back along the path, nearer the map" : "from a nudged pose"));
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
