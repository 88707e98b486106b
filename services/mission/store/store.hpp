#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission/store/connection_pool.hpp"
#include "vantage/v1/fleet.pb.h"
#include "vantage/v1/mission.pb.h"
#include "vantage/v1/planner.pb.h"
#include "vantage/v1/scan.pb.h"

namespace vantage::mission {

// The store refused a write because the data no longer fits what the database says (wrong state, wrong sequence,
// a header that contradicts the stored one). The API answers it with FAILED_PRECONDITION.
struct StoreConflict : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The data itself is inconsistent (e.g. the chunks' points do not add up to the header's count): INVALID_ARGUMENT.
struct StoreInvalid : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StoredScanStatus {
  v1::ScanHeader header;
  bool complete = false;
  std::uint32_t chunks_stored = 0;
};

struct StoreScanResult {
  std::uint32_t chunks_stored = 0;
  bool complete = false;
  bool newly_complete = false;  // this call's commit completed the scan
};

// A scan with a registration that passed its gate: what the orchestrator needs for priors and map lists.
struct RegisteredScan {
  std::string scan_id;
  std::uint32_t sequence = 0;
  v1::Pose odometry_pose;
  v1::Pose estimated_pose;  // mission frame
  v1::ScannerSettings scanner;
};

// The last scan that has a registration (passed or not), to decide what follows it.
struct LastRegistration {
  v1::ScanHeader header;
  v1::Pose estimated_pose;
  v1::RegistrationQuality quality;
  bool passed = false;
};

struct StoredPlan {
  v1::Plan plan;
  std::string kind;  // "nbv" from the planner, "rescan" after a failed registration
};

// Exclusive right to work on one mission, across replicas: a PostgreSQL session advisory lock held by a connection
// of its own, released when the lease (and so the connection) ends, even if the process dies.
class MissionLease {
 public:
  explicit MissionLease(std::unique_ptr<pqxx::connection> connection) : connection_(std::move(connection)) {}

 private:
  std::unique_ptr<pqxx::connection> connection_;
};

// All SQL of the project. Plain structs and proto messages in and out; each method is one transaction.
class Store {
 public:
  explicit Store(ConnectionPool& pool);

  int Migrate();

  // Robots. Registering is idempotent by name.
  v1::Robot RegisterRobot(const std::string& name);
  std::optional<v1::Robot> GetRobot(const std::string& robot_id);
  std::vector<v1::Robot> ListRobots();
  bool Heartbeat(const std::string& robot_id, const v1::Pose& odometry_pose);

  // Missions.
  v1::Mission CreateMission(const std::string& robot_id, const std::string& name, const v1::MissionSettings& settings);
  std::optional<v1::Mission> GetMission(const std::string& mission_id);
  std::vector<v1::Mission> ListMissions(const std::string& robot_id);  // empty: all
  std::vector<std::string> ActiveMissionIds();
  // The robot's oldest non-terminal mission, or else its most recent one.
  std::optional<v1::Mission> CurrentMissionOfRobot(const std::string& robot_id);
  // Checks the state machine under a row lock, updates, and records a `state.changed` event. A no-op when the
  // mission already is in `to` (and the phase, when given, is unchanged).
  v1::Mission TransitionMission(const std::string& mission_id, v1::MissionState to, const std::string& reason,
                                std::optional<v1::Phase> phase = std::nullopt);

  // Scans.
  std::optional<StoredScanStatus> FindScan(const std::string& scan_id);
  std::uint32_t ExpectedSequence(const std::string& mission_id);
  // Stores validated chunks of one scan in one transaction (re-sent chunks are ignored), and marks the scan
  // complete once every chunk is stored; completion records `scan.stored` and moves the mission to scanning.
  StoreScanResult StoreScan(const v1::ScanHeader& header, const std::map<std::uint32_t, v1::PackedCloud>& chunks);
  std::vector<v1::PackedCloud> LoadChunks(const std::string& scan_id);
  std::vector<v1::ScanRecord> ListScans(const std::string& mission_id);
  // The lowest-sequence complete scan with no registration yet.
  std::optional<v1::ScanHeader> NextUnregisteredScan(const std::string& mission_id);
  std::vector<RegisteredScan> RegisteredScans(const std::string& mission_id);
  std::optional<LastRegistration> LastRegistered(const std::string& mission_id);
  std::uint32_t ConsecutiveFailedRegistrations(const std::string& mission_id);

  // Registrations and plans; both idempotent (a repeat after a restart stores nothing new). Return true if stored.
  bool SaveRegistration(const std::string& mission_id, const std::string& scan_id, const v1::Pose& estimated_pose,
                        const v1::RegistrationQuality& quality);
  // The pose graph's refinement of registered scans (mission frame), in one transaction. From then on those poses
  // are the scans' poses everywhere (priors, maps, listings, export); the sequential one stays in the scan.registered
  // event and the estimated_pose column.
  void SaveRefinedPoses(const std::string& mission_id, const std::vector<std::pair<std::string, v1::Pose>>& poses,
                        double largest_change_m);
  bool SavePlan(const std::string& mission_id, const v1::Plan& plan, const std::string& kind);
  std::optional<StoredPlan> FindPlan(const std::string& mission_id, std::uint32_t after_scan, v1::Phase phase);
  std::optional<StoredPlan> LatestPlan(const std::string& mission_id);
  std::vector<v1::Plan> ListPlans(const std::string& mission_id);

  // The planner's map as of some scans (Planner.GetMapSnapshot), the latest per mission: a restarted planner resumes
  // from it and is sent only the scans after it. Saving replaces the mission's previous snapshot.
  void SaveMapSnapshot(const v1::MapSnapshot& snapshot);
  std::optional<v1::MapSnapshot> LatestMapSnapshot(const std::string& mission_id);

  // Null when another worker (of this or another replica) holds the mission.
  std::unique_ptr<MissionLease> TryLeaseMission(const std::string& mission_id);

  // Events.
  void AppendEvent(const std::string& mission_id, const std::string& type, const std::string& json);
  std::vector<v1::MissionEvent> ListEvents(const std::string& mission_id, std::int64_t after_event_id,
                                           std::size_t limit = 500);

 private:
  ConnectionPool& pool_;
};

// Whether `text` is a UUID in its canonical form; ids that are not are simply unknown.
bool IsUuid(const std::string& text);

}  // namespace vantage::mission
