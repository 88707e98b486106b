#include "mission/store/store.hpp"

#include <regex>

#include "mission/state_machine.hpp"
#include "mission/store/migrations.hpp"
#include "mission/store/proto_json.hpp"

namespace vantage::mission {
namespace {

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

// The columns of `scans s` that make a ScanHeader, in the order HeaderFromRow reads them.
const std::string kHeaderColumns =
    "s.scan_id, s.robot_id::text, s.mission_id::text, s.sequence, s.odometry_pose::text, s.scanner::text, "
    "s.chunk_count, s.point_count, coalesce(s.true_pose::text, ''), coalesce(s.imu_motion::text, ''), "
    "coalesce(s.imu_motion_from_scan_id, '')";
constexpr int kHeaderColumnCount = 11;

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
  return header;
}

void InsertEvent(pqxx::work& tx, const std::string& mission_id, const std::string& type, const std::string& json) {
  tx.exec_params(
      "INSERT INTO events (mission_id, type, payload, state) "
      "SELECT $1::uuid, $2, $3::jsonb, state FROM missions WHERE mission_id = $1::uuid",
      mission_id, type, json);
}

struct LockedMission {
  v1::MissionState state;
  v1::Phase phase;
  std::string robot_id;
};

std::optional<LockedMission> LockMission(pqxx::work& tx, const std::string& mission_id) {
  if (!IsUuid(mission_id)) return std::nullopt;
  const pqxx::result rows =
      tx.exec_params("SELECT state, phase, robot_id::text FROM missions WHERE mission_id = $1 FOR UPDATE", mission_id);
  if (rows.empty()) return std::nullopt;
  return LockedMission{static_cast<v1::MissionState>(rows[0][0].as<int>()),
                       static_cast<v1::Phase>(rows[0][1].as<int>()), rows[0][2].as<std::string>()};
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
              "{\"from\":" + JsonQuote(StateName(current.state)) + ",\"to\":" + JsonQuote(StateName(to)) +
                  ",\"phase\":" + JsonQuote(PhaseName(phase.value_or(current.phase))) +
                  ",\"reason\":" + JsonQuote(reason) + "}");
  // In the same transaction, so a watcher that sees the terminal state also sees this last event.
  if (ends) InsertEvent(tx, mission_id, "mission." + StateName(to), "{\"reason\":" + JsonQuote(reason) + "}");
}

std::uint32_t ExpectedSequenceIn(pqxx::work& tx, const std::string& mission_id) {
  return tx.exec_params1("SELECT coalesce(max(sequence), 0) FROM scans WHERE mission_id = $1 AND complete",
                         mission_id)[0]
             .as<std::uint32_t>() +
         1;
}

}  // namespace

bool IsUuid(const std::string& text) {
  static const std::regex pattern("^[0-9a-fA-F]{8}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{12}$");
  return std::regex_match(text, pattern);
}

Store::Store(ConnectionPool& pool) : pool_(pool) {}

int Store::Migrate() {
  return pool_.Run([](pqxx::connection& connection) { return ApplyMigrations(connection); });
}

v1::Robot Store::RegisterRobot(const std::string& name) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const pqxx::row row = tx.exec_params1(
        "INSERT INTO robots (name) VALUES ($1) ON CONFLICT (name) DO UPDATE SET last_seen_at = now() RETURNING " +
            kRobotColumns,
        name);
    tx.commit();
    return RobotFromRow(row);
  });
}

std::optional<v1::Robot> Store::GetRobot(const std::string& robot_id) {
  if (!IsUuid(robot_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::Robot> {
    pqxx::work tx(connection);
    const pqxx::result rows = tx.exec_params("SELECT " + kRobotColumns + " FROM robots WHERE robot_id = $1", robot_id);
    if (rows.empty()) return std::nullopt;
    return RobotFromRow(rows[0]);
  });
}

std::vector<v1::Robot> Store::ListRobots() {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<v1::Robot> robots;
    for (const pqxx::row& row : tx.exec("SELECT " + kRobotColumns + " FROM robots ORDER BY name")) {
      robots.push_back(RobotFromRow(row));
    }
    return robots;
  });
}

bool Store::Heartbeat(const std::string& robot_id, const v1::Pose& odometry_pose) {
  if (!IsUuid(robot_id)) return false;
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const pqxx::result updated = tx.exec_params(
        "UPDATE robots SET last_seen_at = now(), status = 'online', odometry = $2::jsonb WHERE robot_id = $1", robot_id,
        ToJson(odometry_pose));
    tx.commit();
    return updated.affected_rows() == 1;
  });
}

v1::Mission Store::CreateMission(const std::string& robot_id, const std::string& name,
                                 const v1::MissionSettings& settings) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const std::string mission_id =
        tx.exec_params1(
              "INSERT INTO missions (robot_id, name, state, phase, settings) VALUES ($1, $2, $3, $4, $5::jsonb) "
              "RETURNING mission_id::text",
              robot_id, name, static_cast<int>(v1::MISSION_STATE_CREATED), static_cast<int>(v1::PHASE_STRUCTURAL),
              ToJson(settings))[0]
            .as<std::string>();
    InsertEvent(tx, mission_id, "mission.created",
                "{\"robot_id\":" + JsonQuote(robot_id) + ",\"name\":" + JsonQuote(name) +
                    ",\"settings\":" + ToJson(settings) + "}");
    const v1::Mission mission = MissionFromRow(tx.exec_params1(kMissionSelect + "WHERE m.mission_id = $1", mission_id));
    tx.commit();
    return mission;
  });
}

std::optional<v1::Mission> Store::GetMission(const std::string& mission_id) {
  if (!IsUuid(mission_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::Mission> {
    pqxx::work tx(connection);
    const pqxx::result rows = tx.exec_params(kMissionSelect + "WHERE m.mission_id = $1", mission_id);
    if (rows.empty()) return std::nullopt;
    return MissionFromRow(rows[0]);
  });
}

std::vector<v1::Mission> Store::ListMissions(const std::string& robot_id) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<v1::Mission> missions;
    if (!robot_id.empty() && !IsUuid(robot_id)) return missions;
    const pqxx::result rows =
        robot_id.empty() ? tx.exec(kMissionSelect + "ORDER BY m.created_at")
                         : tx.exec_params(kMissionSelect + "WHERE m.robot_id = $1 ORDER BY m.created_at", robot_id);
    for (const pqxx::row& row : rows) missions.push_back(MissionFromRow(row));
    return missions;
  });
}

std::vector<std::string> Store::ActiveMissionIds() {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<std::string> ids;
    for (const pqxx::row& row :
         tx.exec_params("SELECT mission_id::text FROM missions WHERE state NOT IN ($1, $2, $3) ORDER BY created_at",
                        static_cast<int>(v1::MISSION_STATE_COMPLETED), static_cast<int>(v1::MISSION_STATE_ABORTED),
                        static_cast<int>(v1::MISSION_STATE_FAILED))) {
      ids.push_back(row[0].as<std::string>());
    }
    return ids;
  });
}

std::optional<v1::Mission> Store::CurrentMissionOfRobot(const std::string& robot_id) {
  if (!IsUuid(robot_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::Mission> {
    pqxx::work tx(connection);
    // Active missions first (oldest first), then ended ones (newest first).
    const pqxx::result rows =
        tx.exec_params(kMissionSelect +
                           "WHERE m.robot_id = $1 ORDER BY (m.state IN ($2, $3, $4)), "
                           "CASE WHEN m.state IN ($2, $3, $4) THEN -extract(epoch FROM m.created_at) "
                           "ELSE extract(epoch FROM m.created_at) END LIMIT 1",
                       robot_id, static_cast<int>(v1::MISSION_STATE_COMPLETED),
                       static_cast<int>(v1::MISSION_STATE_ABORTED), static_cast<int>(v1::MISSION_STATE_FAILED));
    if (rows.empty()) return std::nullopt;
    return MissionFromRow(rows[0]);
  });
}

v1::Mission Store::TransitionMission(const std::string& mission_id, v1::MissionState to, const std::string& reason,
                                     std::optional<v1::Phase> phase) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const std::optional<LockedMission> current = LockMission(tx, mission_id);
    if (!current) throw StoreConflict("mission " + mission_id + " does not exist");
    TransitionLocked(tx, mission_id, *current, to, reason, phase);
    const v1::Mission mission = MissionFromRow(tx.exec_params1(kMissionSelect + "WHERE m.mission_id = $1", mission_id));
    tx.commit();
    return mission;
  });
}

std::optional<StoredScanStatus> Store::FindScan(const std::string& scan_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<StoredScanStatus> {
    pqxx::work tx(connection);
    const pqxx::result rows = tx.exec_params(
        "SELECT " + kHeaderColumns +
            ", s.complete, (SELECT count(*) FROM scan_chunks c WHERE c.scan_id = s.scan_id) FROM scans s "
            "WHERE s.scan_id = $1",
        scan_id);
    if (rows.empty()) return std::nullopt;
    return StoredScanStatus{HeaderFromRow(rows[0]), rows[0][kHeaderColumnCount].as<bool>(),
                            rows[0][kHeaderColumnCount + 1].as<std::uint32_t>()};
  });
}

std::uint32_t Store::ExpectedSequence(const std::string& mission_id) {
  if (!IsUuid(mission_id)) return 1;
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    return ExpectedSequenceIn(tx, mission_id);
  });
}

StoreScanResult Store::StoreScan(const v1::ScanHeader& header, const std::map<std::uint32_t, v1::PackedCloud>& chunks) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const std::string& mission_id = header.mission_id();
    const std::string& scan_id = header.scan_id();
    const std::optional<LockedMission> mission = LockMission(tx, mission_id);
    if (!mission) throw StoreConflict("mission " + mission_id + " does not exist");

    const pqxx::result existing = tx.exec_params(
        "SELECT mission_id::text, sequence, chunk_count, point_count, complete FROM scans WHERE scan_id = $1 "
        "FOR UPDATE",
        scan_id);
    std::uint32_t sequence = header.sequence();
    std::uint32_t chunk_count = header.chunk_count();
    std::uint64_t point_count = header.point_count();
    if (!existing.empty()) {
      const pqxx::row row = existing[0];
      if (row[0].as<std::string>() != mission_id) {
        throw StoreConflict("scan " + scan_id + " is already stored for mission " + row[0].as<std::string>());
      }
      sequence = row[1].as<std::uint32_t>();
      chunk_count = row[2].as<std::uint32_t>();
      point_count = row[3].as<std::uint64_t>();
      if (row[4].as<bool>()) return StoreScanResult{chunk_count, true, false};
      if (header.chunk_count() != chunk_count) {
        throw StoreConflict("scan " + scan_id + " was started with " + std::to_string(chunk_count) +
                            " chunks, this upload says " + std::to_string(header.chunk_count()));
      }
    }
    if (!AcceptsUploads(mission->state)) {
      throw StoreConflict("mission " + mission_id + " is " + StateName(mission->state) + ", not expecting a scan");
    }
    const std::uint32_t expected = ExpectedSequenceIn(tx, mission_id);
    if (sequence != expected) {
      throw StoreConflict("scan " + scan_id + " has sequence " + std::to_string(sequence) + ", mission " + mission_id +
                          " expects " + std::to_string(expected));
    }
    if (existing.empty()) {
      tx.exec_params(
          "INSERT INTO scans (scan_id, mission_id, robot_id, sequence, odometry_pose, true_pose, scanner, "
          "chunk_count, point_count, imu_motion, imu_motion_from_scan_id) "
          "VALUES ($1, $2, $3, $4, $5::jsonb, $6::jsonb, $7::jsonb, $8, $9, $10::jsonb, $11)",
          scan_id, mission_id, header.robot_id(), sequence, ToJson(header.odometry_pose()),
          header.has_true_pose() ? std::optional<std::string>(ToJson(header.true_pose())) : std::nullopt,
          ToJson(header.scanner()), chunk_count, point_count,
          header.has_imu_motion() ? std::optional<std::string>(ToJson(header.imu_motion())) : std::nullopt,
          header.imu_motion_from_scan_id().empty() ? std::nullopt
                                                   : std::optional<std::string>(header.imu_motion_from_scan_id()));
    }
    for (const auto& [index, chunk] : chunks) {
      const std::string bytes = chunk.SerializeAsString();
      tx.exec_params(
          "INSERT INTO scan_chunks (scan_id, chunk_index, point_count, data) VALUES ($1, $2, $3, $4) "
          "ON CONFLICT (scan_id, chunk_index) DO NOTHING",
          scan_id, index, chunk.point_count(), pqxx::binarystring(bytes.data(), bytes.size()));
    }
    const pqxx::row stored =
        tx.exec_params1("SELECT count(*), coalesce(sum(point_count), 0) FROM scan_chunks WHERE scan_id = $1", scan_id);
    StoreScanResult result{stored[0].as<std::uint32_t>(), false, false};
    if (result.chunks_stored == chunk_count) {
      const auto points = stored[1].as<std::uint64_t>();
      if (point_count != 0 && points != point_count) {
        throw StoreInvalid("scan " + scan_id + " header says " + std::to_string(point_count) +
                           " points, its chunks hold " + std::to_string(points));
      }
      tx.exec_params("UPDATE scans SET complete = true, stored_at = now(), point_count = $2 WHERE scan_id = $1",
                     scan_id, points);
      TransitionLocked(tx, mission_id, *mission, v1::MISSION_STATE_SCANNING, "scan " + scan_id + " uploaded",
                       std::nullopt);
      InsertEvent(tx, mission_id, "scan.stored",
                  "{\"scan_id\":" + JsonQuote(scan_id) + ",\"sequence\":" + std::to_string(sequence) +
                      ",\"point_count\":" + std::to_string(points) + ",\"chunk_count\":" + std::to_string(chunk_count) +
                      "}");
      result.complete = true;
      result.newly_complete = true;
    }
    tx.commit();
    return result;
  });
}

std::vector<v1::PackedCloud> Store::LoadChunks(const std::string& scan_id) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<v1::PackedCloud> chunks;
    for (const pqxx::row& row :
         tx.exec_params("SELECT data FROM scan_chunks WHERE scan_id = $1 ORDER BY chunk_index", scan_id)) {
      const pqxx::binarystring bytes(row[0]);
      v1::PackedCloud chunk;
      if (!chunk.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
        throw std::runtime_error("stored chunk of scan " + scan_id + " does not parse");
      }
      chunks.push_back(std::move(chunk));
    }
    return chunks;
  });
}

std::vector<v1::ScanRecord> Store::ListScans(const std::string& mission_id) {
  std::vector<v1::ScanRecord> records;
  if (!IsUuid(mission_id)) return records;
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    for (const pqxx::row& row : tx.exec_params(
             "SELECT " + kHeaderColumns +
                 ", s.complete, coalesce(r.passed, false), coalesce(coalesce(r.refined_pose, r.estimated_pose)::text, "
                 "''), "
                 "coalesce(r.quality::text, '') FROM scans s LEFT JOIN registrations r ON r.scan_id = s.scan_id "
                 "WHERE s.mission_id = $1 ORDER BY s.sequence, s.scan_id",
             mission_id)) {
      v1::ScanRecord record;
      *record.mutable_header() = HeaderFromRow(row);
      record.set_complete(row[kHeaderColumnCount].as<bool>());
      record.set_registered(row[kHeaderColumnCount + 1].as<bool>());
      const std::string pose = row[kHeaderColumnCount + 2].as<std::string>();
      if (!pose.empty()) *record.mutable_estimated_pose() = FromJson<v1::Pose>(pose);
      const std::string quality = row[kHeaderColumnCount + 3].as<std::string>();
      if (!quality.empty()) *record.mutable_quality() = FromJson<v1::RegistrationQuality>(quality);
      records.push_back(std::move(record));
    }
    return records;
  });
}

std::optional<v1::ScanHeader> Store::NextUnregisteredScan(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::ScanHeader> {
    pqxx::work tx(connection);
    const pqxx::result rows =
        tx.exec_params("SELECT " + kHeaderColumns +
                           " FROM scans s WHERE s.mission_id = $1 AND s.complete AND NOT EXISTS "
                           "(SELECT 1 FROM registrations r WHERE r.scan_id = s.scan_id) ORDER BY s.sequence LIMIT 1",
                       mission_id);
    if (rows.empty()) return std::nullopt;
    return HeaderFromRow(rows[0]);
  });
}

std::vector<RegisteredScan> Store::RegisteredScans(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<RegisteredScan> scans;
    for (const pqxx::row& row : tx.exec_params(
             "SELECT s.scan_id, s.sequence, s.odometry_pose::text, coalesce(r.refined_pose, r.estimated_pose)::text, "
             "s.scanner::text "
             "FROM scans s JOIN registrations r ON r.scan_id = s.scan_id WHERE s.mission_id = $1 AND r.passed "
             "ORDER BY s.sequence",
             mission_id)) {
      scans.push_back(RegisteredScan{
          row[0].as<std::string>(), row[1].as<std::uint32_t>(), FromJson<v1::Pose>(row[2].as<std::string>()),
          FromJson<v1::Pose>(row[3].as<std::string>()), FromJson<v1::ScannerSettings>(row[4].as<std::string>())});
    }
    return scans;
  });
}

std::optional<LastRegistration> Store::LastRegistered(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<LastRegistration> {
    pqxx::work tx(connection);
    const pqxx::result rows = tx.exec_params(
        "SELECT " + kHeaderColumns +
            ", coalesce(r.refined_pose, r.estimated_pose)::text, r.quality::text, r.passed FROM scans s "
            "JOIN registrations r ON r.scan_id = s.scan_id WHERE s.mission_id = $1 ORDER BY s.sequence DESC LIMIT 1",
        mission_id);
    if (rows.empty()) return std::nullopt;
    const pqxx::row row = rows[0];
    return LastRegistration{HeaderFromRow(row), FromJson<v1::Pose>(row[kHeaderColumnCount].as<std::string>()),
                            FromJson<v1::RegistrationQuality>(row[kHeaderColumnCount + 1].as<std::string>()),
                            row[kHeaderColumnCount + 2].as<bool>()};
  });
}

std::uint32_t Store::ConsecutiveFailedRegistrations(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    return tx
        .exec_params1(
            "SELECT count(*) FROM registrations r JOIN scans s ON s.scan_id = r.scan_id "
            "WHERE r.mission_id = $1 AND NOT r.passed AND s.sequence > coalesce((SELECT max(s2.sequence) "
            "FROM registrations r2 JOIN scans s2 ON s2.scan_id = r2.scan_id WHERE r2.mission_id = $1 AND r2.passed), "
            "0)",
            mission_id)[0]
        .as<std::uint32_t>();
  });
}

void Store::SaveRefinedPoses(const std::string& mission_id, const std::vector<std::pair<std::string, v1::Pose>>& poses,
                             double largest_change_m) {
  pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::size_t updated = 0;
    for (const auto& [scan_id, pose] : poses) {
      updated += tx.exec_params(
                       "UPDATE registrations SET refined_pose = $3::jsonb, refined_at = now() "
                       "WHERE scan_id = $1 AND mission_id = $2 AND passed",
                       scan_id, mission_id, ToJson(pose))
                     .affected_rows();
    }
    InsertEvent(
        tx, mission_id, "poses.refined",
        "{\"scans\":" + std::to_string(updated) + ",\"largest_change_m\":" + std::to_string(largest_change_m) + "}");
    tx.commit();
  });
}

bool Store::SaveRegistration(const std::string& mission_id, const std::string& scan_id, const v1::Pose& estimated_pose,
                             const v1::RegistrationQuality& quality) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const pqxx::result inserted = tx.exec_params(
        "INSERT INTO registrations (scan_id, mission_id, estimated_pose, quality, passed) "
        "VALUES ($1, $2, $3::jsonb, $4::jsonb, $5) ON CONFLICT (scan_id) DO NOTHING",
        scan_id, mission_id, ToJson(estimated_pose), ToJson(quality), quality.passed());
    if (inserted.affected_rows() == 0) return false;
    InsertEvent(tx, mission_id, quality.passed() ? "scan.registered" : "scan.failed",
                "{\"scan_id\":" + JsonQuote(scan_id) + ",\"pose\":" + ToJson(estimated_pose) +
                    ",\"quality\":" + ToJson(quality) + "}");
    tx.commit();
    return true;
  });
}

bool Store::SavePlan(const std::string& mission_id, const v1::Plan& plan, const std::string& kind) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const pqxx::result inserted = tx.exec_params(
        "INSERT INTO plans (mission_id, after_scan, phase, kind, stop, plan) VALUES ($1, $2, $3, $4, $5, $6::jsonb) "
        "ON CONFLICT (mission_id, after_scan, phase) DO NOTHING",
        mission_id, plan.after_scan(), static_cast<int>(plan.phase()), kind, plan.stop(), ToJson(plan));
    if (inserted.affected_rows() == 0) return false;
    InsertEvent(tx, mission_id, "plan.created", "{\"kind\":" + JsonQuote(kind) + ",\"plan\":" + ToJson(plan) + "}");
    tx.commit();
    return true;
  });
}

void Store::SaveMapSnapshot(const v1::MapSnapshot& snapshot) {
  pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    // An array literal of quoted ids: libpqxx 6 passes no arrays as parameters.
    std::string ids = "{";
    for (const std::string& id : snapshot.scan_ids()) {
      if (ids.size() > 1) ids += ',';
      ids += '"';
      for (char c : id) {
        if (c == '"' || c == '\\') ids += '\\';
        ids += c;
      }
      ids += '"';
    }
    ids += '}';
    tx.exec_params(
        "INSERT INTO map_snapshots (mission_id, scan_ids, resolution_m, stats, data) "
        "VALUES ($1, $2::text[], $3, $4::jsonb, $5) ON CONFLICT (mission_id) DO UPDATE SET scan_ids = "
        "EXCLUDED.scan_ids, resolution_m = EXCLUDED.resolution_m, stats = EXCLUDED.stats, data = EXCLUDED.data, "
        "created_at = now()",
        snapshot.mission_id(), ids, snapshot.stats().resolution_m(), ToJson(snapshot.stats()),
        pqxx::binarystring(snapshot.data().data(), snapshot.data().size()));
    tx.commit();
  });
}

std::optional<v1::MapSnapshot> Store::LatestMapSnapshot(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::MapSnapshot> {
    pqxx::work tx(connection);
    const pqxx::result rows =
        tx.exec_params("SELECT stats::text, data FROM map_snapshots WHERE mission_id = $1", mission_id);
    if (rows.empty()) return std::nullopt;
    v1::MapSnapshot snapshot;
    snapshot.set_mission_id(mission_id);
    *snapshot.mutable_stats() = FromJson<v1::MapStats>(rows[0][0].as<std::string>());
    const pqxx::binarystring data(rows[0][1]);
    snapshot.set_data(data.str());
    const pqxx::result ids = tx.exec_params(
        "SELECT id FROM map_snapshots, unnest(scan_ids) WITH ORDINALITY AS ids(id, n) WHERE mission_id = $1 ORDER BY n",
        mission_id);
    for (const pqxx::row& row : ids) snapshot.add_scan_ids(row[0].as<std::string>());
    return snapshot;
  });
}

std::optional<StoredPlan> Store::FindPlan(const std::string& mission_id, std::uint32_t after_scan, v1::Phase phase) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<StoredPlan> {
    pqxx::work tx(connection);
    const pqxx::result rows =
        tx.exec_params("SELECT plan::text, kind FROM plans WHERE mission_id = $1 AND after_scan = $2 AND phase = $3",
                       mission_id, after_scan, static_cast<int>(phase));
    if (rows.empty()) return std::nullopt;
    return StoredPlan{FromJson<v1::Plan>(rows[0][0].as<std::string>()), rows[0][1].as<std::string>()};
  });
}

std::optional<StoredPlan> Store::LatestPlan(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<StoredPlan> {
    pqxx::work tx(connection);
    const pqxx::result rows = tx.exec_params(
        "SELECT plan::text, kind FROM plans WHERE mission_id = $1 ORDER BY plan_id DESC LIMIT 1", mission_id);
    if (rows.empty()) return std::nullopt;
    return StoredPlan{FromJson<v1::Plan>(rows[0][0].as<std::string>()), rows[0][1].as<std::string>()};
  });
}

std::vector<v1::Plan> Store::ListPlans(const std::string& mission_id) {
  std::vector<v1::Plan> plans;
  if (!IsUuid(mission_id)) return plans;
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    for (const pqxx::row& row :
         tx.exec_params("SELECT plan::text FROM plans WHERE mission_id = $1 ORDER BY plan_id", mission_id)) {
      plans.push_back(FromJson<v1::Plan>(row[0].as<std::string>()));
    }
    return plans;
  });
}

std::unique_ptr<MissionLease> Store::TryLeaseMission(const std::string& mission_id) {
  auto connection = std::make_unique<pqxx::connection>(pool_.database_url());
  bool locked = false;
  {
    pqxx::nontransaction tx(*connection);
    locked = tx.exec_params1("SELECT pg_try_advisory_lock(hashtext('mission:' || $1))", mission_id)[0].as<bool>();
  }
  if (!locked) return nullptr;
  return std::make_unique<MissionLease>(std::move(connection));
}

void Store::AppendEvent(const std::string& mission_id, const std::string& type, const std::string& json) {
  pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    InsertEvent(tx, mission_id, type, json);
    tx.commit();
  });
}

std::vector<v1::MissionEvent> Store::ListEvents(const std::string& mission_id, std::int64_t after_event_id,
                                                std::size_t limit) {
  std::vector<v1::MissionEvent> events;
  if (!IsUuid(mission_id)) return events;
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    for (const pqxx::row& row :
         tx.exec_params("SELECT event_id, mission_id::text, type, payload::text, " + Timestamp("created_at") +
                            ", state FROM events WHERE mission_id = $1 AND event_id > $2 ORDER BY event_id LIMIT $3",
                        mission_id, after_event_id, limit)) {
      v1::MissionEvent event;
      event.set_event_id(row[0].as<std::int64_t>());
      event.set_mission_id(row[1].as<std::string>());
      event.set_type(row[2].as<std::string>());
      event.set_json(row[3].as<std::string>());
      event.set_created_at(row[4].as<std::string>());
      event.set_state(static_cast<v1::MissionState>(row[5].as<int>()));
      events.push_back(std::move(event));
    }
    return events;
  });
}

}  // namespace vantage::mission
