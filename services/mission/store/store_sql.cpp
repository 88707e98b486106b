#include "mission/store/store_sql.hpp"

#include "mission/lib/state_machine.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"

namespace vantage::mission::sql {

std::string Timestamp(const std::string& column) {
  return "to_char(" + column + " AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')";
}

const std::string kRobotColumns = "robot_id::text, name, " + Timestamp("last_seen_at") + ", status";

v1::Robot RobotFromRow(const pqxx::row& row) {
  v1::Robot robot;
  robot.set_robot_id(row[0].as<std::string>());
  robot.set_name(row[1].as<std::string>());
  robot.set_last_seen_at(row[2].as<std::string>());
  robot.set_status(row[3].as<std::string>());
  return robot;
}

const std::string kMissionSelect =
    "SELECT m.mission_id::text, m.robot_id::text, m.name, m.state, m.phase, m.settings::text, m.stop_reason, " +
    Timestamp("m.created_at") + ", " + Timestamp("m.updated_at") +
    ", (SELECT count(*) FROM scans s WHERE s.mission_id = m.mission_id AND s.complete)"
    ", (SELECT count(*) FROM registrations r WHERE r.mission_id = m.mission_id AND r.passed) "
    "FROM missions m ";

v1::Mission MissionFromRow(const pqxx::row& row) {
  v1::Mission mission;
  mission.set_mission_id(row[0].as<std::string>());
  mission.set_robot_id(row[1].as<std::string>());
  mission.set_name(row[2].as<std::string>());
  mission.set_state(static_cast<v1::MissionState>(row[3].as<int>()));
  mission.set_phase(static_cast<v1::Phase>(row[4].as<int>()));
  *mission.mutable_settings() = FromJson<v1::MissionSettings>(row[5].as<std::string>());
  mission.set_stop_reason(row[6].as<std::string>());
  mission.set_created_at(row[7].as<std::string>());
  mission.set_updated_at(row[8].as<std::string>());
  mission.set_scans_stored(row[9].as<std::uint32_t>());
  mission.set_scans_registered(row[10].as<std::uint32_t>());
  return mission;
}

const std::string kHeaderColumns =
    "s.scan_id, s.robot_id::text, s.mission_id::text, s.sequence, s.odometry_pose::text, s.scanner::text, "
    "s.chunk_count, s.point_count, coalesce(s.true_pose::text, ''), coalesce(s.imu_motion::text, ''), "
    "coalesce(s.imu_motion_from_scan_id, ''), s.thermal_shot_count";

v1::ScanHeader HeaderFromRow(const pqxx::row& row) {
  v1::ScanHeader header;
  header.set_scan_id(row[0].as<std::string>());
  header.set_robot_id(row[1].as<std::string>());
  header.set_mission_id(row[2].as<std::string>());
  header.set_sequence(row[3].as<std::uint32_t>());
  *header.mutable_odometry_pose() = FromJson<v1::Pose>(row[4].as<std::string>());
  *header.mutable_scanner() = FromJson<v1::ScannerSettings>(row[5].as<std::string>());
  header.set_chunk_count(row[6].as<std::uint32_t>());
  header.set_point_count(row[7].as<std::uint64_t>());
  const std::string true_pose = row[8].as<std::string>();
  if (!true_pose.empty()) *header.mutable_true_pose() = FromJson<v1::Pose>(true_pose);
  const std::string imu_motion = row[9].as<std::string>();
  if (!imu_motion.empty()) *header.mutable_imu_motion() = FromJson<v1::Pose>(imu_motion);
  header.set_imu_motion_from_scan_id(row[10].as<std::string>());
  header.set_thermal_shot_count(row[11].as<std::uint32_t>());
  return header;
}

nlohmann::json JsonValue(const google::protobuf::Message& message) { return nlohmann::json::parse(ToJson(message)); }

void InsertEvent(pqxx::work& tx, const std::string& mission_id, const std::string& type,
                 const nlohmann::json& payload) {
  // Invalid UTF-8 in a reason (it may quote a robot's input) is replaced rather than refused: the event still counts.
  tx.exec_params(
      "INSERT INTO events (mission_id, type, payload, state) "
      "SELECT $1::uuid, $2, $3::jsonb, state FROM missions WHERE mission_id = $1::uuid",
      mission_id, type, payload.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::optional<LockedMission> LockMission(pqxx::work& tx, const std::string& mission_id) {
  if (!IsUuid(mission_id)) return std::nullopt;
  const std::optional<pqxx::row> row =
      FirstRow(tx, "SELECT state, phase, robot_id::text FROM missions WHERE mission_id = $1 FOR UPDATE", mission_id);
  if (!row) return std::nullopt;
  return LockedMission{static_cast<v1::MissionState>((*row)[0].as<int>()), static_cast<v1::Phase>((*row)[1].as<int>()),
                       (*row)[2].as<std::string>()};
}

void TransitionLocked(pqxx::work& tx, const std::string& mission_id, const LockedMission& current, v1::MissionState to,
                      const std::string& reason, std::optional<v1::Phase> phase) {
  const bool phase_changes = phase && *phase != current.phase;
  if (current.state == to && !phase_changes) return;
  CheckTransition(current.state, to);
  const bool ends = IsTerminal(to);
  tx.exec_params(
      "UPDATE missions SET state = $2, phase = $3, updated_at = now(), "
      "stop_reason = CASE WHEN $4 THEN $5 ELSE stop_reason END WHERE mission_id = $1",
      mission_id, static_cast<int>(to), static_cast<int>(phase.value_or(current.phase)), ends, reason);
  InsertEvent(tx, mission_id, "state.changed",
              {{"from", StateName(current.state)},
               {"to", StateName(to)},
               {"phase", PhaseName(phase.value_or(current.phase))},
               {"reason", reason}});
  // In the same transaction, so a watcher that sees the terminal state also sees this last event.
  if (ends) InsertEvent(tx, mission_id, "mission." + StateName(to), {{"reason", reason}});
}

std::uint32_t ExpectedSequenceIn(pqxx::work& tx, const std::string& mission_id) {
  return tx.exec_params1("SELECT coalesce(max(sequence), 0) FROM scans WHERE mission_id = $1 AND complete",
                         mission_id)[0]
             .as<std::uint32_t>() +
         1;
}

}  // namespace vantage::mission::sql
