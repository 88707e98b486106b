#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/lib/mission_records.hpp"
#include "mission/store/store_errors.hpp"
#include "vantage/v1/admin.pb.h"
#include "vantage/v1/fleet.pb.h"
#include "vantage/v1/mission.pb.h"
#include "vantage/v1/planner.pb.h"
#include "vantage/v1/scan.pb.h"
#include "vantage/v1/thermal_model.pb.h"

namespace vantage::mission {

struct StoredScanStatus {
  v1::ScanHeader header;
  bool complete = false;
  std::uint32_t chunks_stored = 0;
  std::uint32_t thermal_shots_stored = 0;
};

struct StoreScanResult {
  std::uint32_t chunks_stored = 0;
  std::uint32_t thermal_shots_stored = 0;
  bool complete = false;
  bool newly_complete = false;  // this call's commit completed the scan
};

// Exclusive right to work on one mission, across replicas: a PostgreSQL session advisory lock held by a connection
// of its own, released when the lease (and so the connection) ends, even if the process dies.
class MissionLease {
 public:
  virtual ~MissionLease() = default;
};

class ConnectionPool;

// A token to store: the hex of its SHA-256 digest (the token itself is never stored), its role ("robot", "operator",
// "admin"), the robot a robot token is for (by name; registered if new), and its lifetime (0: no expiry).
constexpr std::uint64_t kMaxTokenLifetimeS = 10ull * 366 * 24 * 3600;
struct NewToken {
  std::string digest_hex;
  std::string role;
  std::string robot_name;
  std::string label;
  std::uint64_t expires_in_s = 0;
};

// All SQL of the project. Plain structs and proto messages in and out; each method is one transaction. Errors leave
// as the types in store_errors.hpp (and TransitionError), never as the database library's. The methods are defined
// one aggregate a file: robots.cpp, missions.cpp, scans.cpp, thermal_shots.cpp, registrations.cpp, plans.cpp,
// planes.cpp, events.cpp, tokens.cpp.
class Store : public ChunkSource {
 public:
  explicit Store(ConnectionPool& pool);

  int Migrate();

  // Robots. Registering is idempotent by name.
  v1::Robot RegisterRobot(const std::string& name);
  std::optional<v1::Robot> GetRobot(const std::string& robot_id);
  std::vector<v1::Robot> ListRobots();
  bool Heartbeat(const std::string& robot_id, const v1::Pose& odometry_pose);

  // Tokens (tokens.cpp). Creating one checks role and robot (store::Invalid); a digest already stored is
  // store::Concurrent. Revoking is idempotent (nullopt: no such token); expiry and revocation are the database's
  // clock.
  v1::Token CreateToken(const NewToken& token);
  // The token with this digest, unless it is unknown, expired or revoked.
  std::optional<v1::Token> FindLiveToken(const std::string& digest_hex);
  bool HasLiveTokens();
  std::vector<v1::Token> ListTokens();
  std::optional<v1::Token> RevokeToken(const std::string& token_id);

  // Missions.
  v1::Mission CreateMission(const std::string& robot_id, const std::string& name, const v1::MissionSettings& settings);
  std::optional<v1::Mission> GetMission(const std::string& mission_id);
  std::vector<v1::Mission> ListMissions(const std::string& robot_id);  // empty: all
  std::vector<std::string> ActiveMissionIds();
  // The robot's oldest non-terminal mission, or else its most recent one.
  std::optional<v1::Mission> CurrentMissionOfRobot(const std::string& robot_id);
  // The mission and what its next step depends on (see DecideStep); nullopt when there is no such mission.
  std::optional<StoredMissionState> ReadMissionState(const std::string& mission_id);
  // Checks the state machine under a row lock, updates, and records a `state.changed` event. A no-op when the
  // mission already is in `to` (and the phase, when given, is unchanged).
  v1::Mission TransitionMission(const std::string& mission_id, v1::MissionState to, const std::string& reason,
                                std::optional<v1::Phase> phase = std::nullopt);

  // Scans.
  std::optional<StoredScanStatus> FindScan(const std::string& scan_id);
  std::uint32_t ExpectedSequence(const std::string& mission_id);
  // Stores validated chunks and thermal shots of one scan in one transaction (re-sent ones are ignored), and marks
  // the scan complete once every chunk and every shot (header.thermal_shot_count) is stored; completion records
  // `scan.stored` and moves the mission to scanning. A shot index at or past the header's count is store::Invalid.
  StoreScanResult StoreScan(const v1::ScanHeader& header, const std::map<std::uint32_t, v1::PackedCloud>& chunks,
                            const std::map<std::uint32_t, v1::ThermalShot>& thermal_shots = {});
  std::vector<v1::PackedCloud> LoadChunks(const std::string& scan_id) override;
  // Thermal shots (thermal_shots.cpp). Saves one validated shot of a scan already stored (complete or not), in
  // its own transaction; idempotent: returns false when that index was stored already. Saving does not complete a
  // scan (StoreScan does); store::Conflict for an unknown scan, store::Invalid for an index past its shot count.
  bool SaveThermalShot(const std::string& scan_id, std::uint32_t shot_index, const v1::ThermalShot& encoded);
  // The stored shots of a scan, ordered by index (the encoded messages; vantage/wire/thermal_shot_codec.hpp decodes
  // them); empty for an unknown scan or one without shots.
  std::vector<std::pair<std::uint32_t, v1::ThermalShot>> LoadThermalShots(const std::string& scan_id);
  std::uint32_t CountThermalShots(const std::string& scan_id);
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

  // The thermal-model service's planes (ThermalModel.GetPlanes) as of some scans, the latest per mission: what
  // GET /v1/missions/{id}/planes and Fleet.GetPlanes answer. Saving replaces the previous model and records a
  // `planes.updated` event.
  void SavePlaneModel(const v1::PlaneModel& model);
  std::optional<v1::PlaneModel> LatestPlaneModel(const std::string& mission_id);

  // Thermal (calibrations.cpp). A robot's camera calibration (ThermalModel.Calibrate of its calibration mission):
  // saving replaces the robot's previous one and records `calibration.stored` on the mission; every later scan of
  // the robot is modelled with it.
  void SaveCalibration(const std::string& robot_id, const std::string& mission_id,
                       const v1::CameraCalibration& calibration);
  std::optional<v1::CameraCalibration> LatestCalibration(const std::string& robot_id);
  // The mission's thermal results (ThermalModel.GetThermal), the latest: what GET /v1/missions/{id}/thermal,
  // /anomalies, /orthoimages and /doors and Fleet.GetThermal answer. Saving replaces them and records
  // `thermal.updated`.
  void SaveThermalResults(const v1::ThermalResults& results);
  std::optional<v1::ThermalResults> LatestThermalResults(const std::string& mission_id);

  // Null when another worker (of this or another replica) holds the mission.
  std::unique_ptr<MissionLease> TryLeaseMission(const std::string& mission_id);

  // Events.
  void AppendEvent(const std::string& mission_id, const std::string& type, const nlohmann::json& payload);
  std::vector<v1::MissionEvent> ListEvents(const std::string& mission_id, std::int64_t after_event_id,
                                           std::size_t limit = 500);

 private:
  ConnectionPool& pool_;
};

// Whether `text` is a UUID in its canonical form; ids that are not are simply unknown.
bool IsUuid(const std::string& text);

}  // namespace vantage::mission
