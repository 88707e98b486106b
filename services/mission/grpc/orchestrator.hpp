#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "mission/lib/change_notifier.hpp"
#include "mission/lib/mission_settings.hpp"
#include "mission/lib/mission_step.hpp"
#include "mission/store/store.hpp"
#include "vantage/rpc/retry.hpp"
#include "vantage/v1/planner.grpc.pb.h"
#include "vantage/v1/registration.grpc.pb.h"
#include "vantage/v1/thermal_model.grpc.pb.h"

namespace vantage::mission {

struct OrchestratorSettings {
  std::chrono::milliseconds registration_deadline{120000};
  std::chrono::milliseconds planner_deadline{120000};
  std::chrono::milliseconds map_update_deadline{60000};      // PutScan, InsertScan
  std::chrono::milliseconds thermal_model_deadline{120000};  // each call to the thermal-model service
  // The thermal cloud stored with a mission's thermal results is downsampled to this (the REST /thermal PLY).
  double thermal_cloud_voxel_m = 0.05;
  RetrySettings retry;
  std::chrono::milliseconds idle_poll{500};  // how often an idle worker looks at the database (other replicas)
  int max_resync_rounds = 3;                 // FAILED_PRECONDITION → re-send missing scans → retry, this often
  bool mep_phase = false;                    // after the structural stop, run the MEP phase (BIMBot 3.2.5)
  std::uint32_t max_consecutive_failed_scans = 3;
  double rescan_nudge_m = 0.3;  // how far a rescan moves away from a pose that failed registration
  // After each registered scan, the registration service's pose graph over all overlapping scan pairs refines every
  // scan's pose; the refined poses are stored and used from then on. The planner's occupancy map keeps the poses its
  // scans were inserted with: refinement moves scans by millimetres, far below its voxels.
  bool refine_poses = true;
  // A goal counts as reached when the next registered scan was taken this near it (a leg's drift is up to 0.4 m);
  // goals not reached are excluded from later plans.
  double goal_reached_within_m = 0.75;
  // Every this many registered scans the planner's map is stored (Planner.GetMapSnapshot, ≈ 1.4 MB per scan), so a
  // restarted planner resumes from it and is re-sent only the scans after it; 0: never.
  std::uint32_t map_snapshot_every_scans = 4;
  MissionDefaults defaults;
};

// Drives each mission's loop from what the database says, one step at a time: register the oldest stored scan,
// plan after the last registered one (first bringing the thermal-model service's planes up to date and storing them),
// or send the robot to rescan. Every step is idempotent and committed before
// the next, so a restart (of this process or of a called service) resumes where the mission was.
// The stubs' channels carry the service token (MakeChannel with ChannelSettings::bearer_token): the services refuse
// any call without it, and no call site here attaches it.
class Orchestrator {
 public:
  Orchestrator(Store& store, ChangeNotifier& notifier, std::unique_ptr<v1::Registration::StubInterface> registration,
               std::unique_ptr<v1::Planner::StubInterface> planner,
               std::unique_ptr<v1::ThermalModel::StubInterface> thermal_model, OrchestratorSettings settings = {});
  ~Orchestrator();

  void Start();
  void Stop();
  // One pass over every active mission; true if any step was taken.
  bool RunOnce();
  // One step of one mission; true if a step was taken.
  bool Step(const std::string& mission_id);

 private:
  // Takes the step DecideStep chose; true if a step was taken.
  bool Take(const v1::Mission& mission, const step::Wait& next);
  bool Take(const v1::Mission& mission, const step::RegisterScan& next);
  bool Take(const v1::Mission& mission, const step::PlanNextView& next);
  bool Take(const v1::Mission& mission, const step::Rescan& next);
  bool Take(const v1::Mission& mission, const step::Transition& next);

  void Register(const v1::Mission& mission, const v1::ScanHeader& scan);
  void Plan(const v1::Mission& mission, const LastRegistration& last);
  void Apply(const std::string& mission_id, const step::Transition& transition);
  void Rescan(const v1::Mission& mission, const LastRegistration& last);
  void RefinePoses(const std::string& mission_id, const std::vector<RegisteredScan>& registered);
  void Fail(const std::string& mission_id, const std::string& reason);

  // Calls that keep the services' caches in line with the database (the cache/resync protocol; service_maps.cpp).
  void PutIntoRegistrationMap(const std::string& mission_id, const std::string& scan_id, const v1::Pose& pose,
                              bool with_points);
  void InsertIntoPlannerMap(const v1::Mission& mission, const std::string& scan_id, const v1::Pose& pose,
                            double max_range_m);
  // Re-sends to the registration service the scans it said it is missing (all when it named none); how many.
  std::size_t ResendToRegistration(const std::string& mission_id, const std::vector<std::string>& missing,
                                   const std::vector<RegisteredScan>& registered);
  void SaveMapSnapshot(const std::string& mission_id);
  // Brings the thermal-model service's map to the registered scans' current poses, sends it the scans it lacks, and
  // stores the planes it then answers (thermal_model_sync.cpp).
  // Each scan goes with its stored thermal shots and the robot's stored calibration (without either, planes only);
  // the thermal results the service then answers are stored too.
  void SyncThermalModel(const v1::Mission& mission, const std::vector<RegisteredScan>& registered);
  void AddToThermalModel(const v1::Mission& mission, const RegisteredScan& scan,
                         const std::optional<v1::CameraCalibration>& calibration);
  void SaveThermalResults(const std::string& mission_id);
  // A calibration mission's one step (calibration_step.cpp): the scan and its shots to ThermalModel.Calibrate, the
  // calibration stored for the robot, the mission completed with the reprojection error (failed with the reason).
  void CalibrateCamera(const v1::Mission& mission, const v1::ScanHeader& scan);
  // Loads the mission's stored map snapshot into the planner when every scan in it is registered; false otherwise.
  bool ResumePlannerFromSnapshot(const std::string& mission_id, const std::vector<RegisteredScan>& registered);

  Store& store_;
  ChangeNotifier& notifier_;
  std::unique_ptr<v1::Registration::StubInterface> registration_;
  std::unique_ptr<v1::Planner::StubInterface> planner_;
  std::unique_ptr<v1::ThermalModel::StubInterface> thermal_model_;
  OrchestratorSettings settings_;
  CallCanceller calls_;
  std::thread worker_;
};

}  // namespace vantage::mission
