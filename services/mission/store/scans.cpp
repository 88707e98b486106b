#include "mission/lib/state_machine.hpp"
#include "mission/store/connection_pool.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"
#include "mission/store/thermal_shots_sql.hpp"

namespace vantage::mission {

std::optional<StoredScanStatus> Store::FindScan(const std::string& scan_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<StoredScanStatus> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx,
                      "SELECT " + sql::kHeaderColumns +
                          ", s.complete, (SELECT count(*) FROM scan_chunks c WHERE c.scan_id = s.scan_id) FROM scans s "
                          "WHERE s.scan_id = $1",
                      scan_id);
    if (!row) return std::nullopt;
    return StoredScanStatus{sql::HeaderFromRow(*row), (*row)[sql::kHeaderColumnCount].as<bool>(),
                            (*row)[sql::kHeaderColumnCount + 1].as<std::uint32_t>(),
                            sql::CountThermalShotsIn(tx, scan_id)};
  });
}

std::uint32_t Store::ExpectedSequence(const std::string& mission_id) {
  if (!IsUuid(mission_id)) return 1;
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    return sql::ExpectedSequenceIn(tx, mission_id);
  });
}

StoreScanResult Store::StoreScan(const v1::ScanHeader& header, const std::map<std::uint32_t, v1::PackedCloud>& chunks,
                                 const std::map<std::uint32_t, v1::ThermalShot>& thermal_shots) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const std::string& mission_id = header.mission_id();
    const std::string& scan_id = header.scan_id();
    const std::optional<sql::LockedMission> mission = sql::LockMission(tx, mission_id);
    if (!mission) throw store::Conflict("mission " + mission_id + " does not exist");

    const pqxx::result existing = tx.exec_params(
        "SELECT mission_id::text, sequence, chunk_count, point_count, complete, thermal_shot_count FROM scans "
        "WHERE scan_id = $1 "
        "FOR UPDATE",
        scan_id);
    std::uint32_t sequence = header.sequence();
    std::uint32_t chunk_count = header.chunk_count();
    std::uint64_t point_count = header.point_count();
    std::uint32_t shot_count = header.thermal_shot_count();
    if (!existing.empty()) {
      const pqxx::row row = existing[0];
      if (row[0].as<std::string>() != mission_id) {
        throw store::Conflict("scan " + scan_id + " is already stored for mission " + row[0].as<std::string>());
      }
      sequence = row[1].as<std::uint32_t>();
      chunk_count = row[2].as<std::uint32_t>();
      point_count = row[3].as<std::uint64_t>();
      shot_count = row[5].as<std::uint32_t>();
      if (row[4].as<bool>()) return StoreScanResult{chunk_count, shot_count, true, false};
      if (header.chunk_count() != chunk_count) {
        throw store::Conflict("scan " + scan_id + " was started with " + std::to_string(chunk_count) +
                              " chunks, this upload says " + std::to_string(header.chunk_count()));
      }
      if (header.thermal_shot_count() != shot_count) {
        throw store::Conflict("scan " + scan_id + " was started with " + std::to_string(shot_count) +
                              " thermal shots, this upload says " + std::to_string(header.thermal_shot_count()));
      }
    }
    if (!AcceptsUploads(mission->state)) {
      throw store::Conflict("mission " + mission_id + " is " + StateName(mission->state) + ", not expecting a scan");
    }
    const std::uint32_t expected = sql::ExpectedSequenceIn(tx, mission_id);
    if (sequence != expected) {
      throw store::Conflict("scan " + scan_id + " has sequence " + std::to_string(sequence) + ", mission " +
                            mission_id + " expects " + std::to_string(expected));
    }
    if (existing.empty()) {
      tx.exec_params(
          "INSERT INTO scans (scan_id, mission_id, robot_id, sequence, odometry_pose, true_pose, scanner, "
          "chunk_count, point_count, imu_motion, imu_motion_from_scan_id, thermal_shot_count) "
          "VALUES ($1, $2, $3, $4, $5::jsonb, $6::jsonb, $7::jsonb, $8, $9, $10::jsonb, $11, $12)",
          scan_id, mission_id, header.robot_id(), sequence, ToJson(header.odometry_pose()),
          header.has_true_pose() ? std::optional<std::string>(ToJson(header.true_pose())) : std::nullopt,
          ToJson(header.scanner()), chunk_count, point_count,
          header.has_imu_motion() ? std::optional<std::string>(ToJson(header.imu_motion())) : std::nullopt,
          header.imu_motion_from_scan_id().empty() ? std::nullopt
                                                   : std::optional<std::string>(header.imu_motion_from_scan_id()),
          shot_count);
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
    sql::InsertThermalShots(tx, scan_id, shot_count, thermal_shots);
    StoreScanResult result{stored[0].as<std::uint32_t>(), sql::CountThermalShotsIn(tx, scan_id), false, false};
    if (result.chunks_stored == chunk_count && result.thermal_shots_stored == shot_count) {
      const auto points = stored[1].as<std::uint64_t>();
      if (point_count != 0 && points != point_count) {
        throw store::Invalid("scan " + scan_id + " header says " + std::to_string(point_count) +
                             " points, its chunks hold " + std::to_string(points));
      }
      tx.exec_params("UPDATE scans SET complete = true, stored_at = now(), point_count = $2 WHERE scan_id = $1",
                     scan_id, points);
      sql::TransitionLocked(tx, mission_id, *mission, v1::MISSION_STATE_SCANNING, "scan " + scan_id + " uploaded",
                            std::nullopt);
      nlohmann::json payload = {
          {"scan_id", scan_id}, {"sequence", sequence}, {"point_count", points}, {"chunk_count", chunk_count}};
      if (shot_count > 0) payload["thermal_shot_count"] = shot_count;  // a scan without a camera reads as before
      sql::InsertEvent(tx, mission_id, "scan.stored", payload);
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
             "SELECT " + sql::kHeaderColumns +
                 ", s.complete, coalesce(r.passed, false), coalesce(coalesce(r.refined_pose, r.estimated_pose)::text, "
                 "''), "
                 "coalesce(r.quality::text, '') FROM scans s LEFT JOIN registrations r ON r.scan_id = s.scan_id "
                 "WHERE s.mission_id = $1 ORDER BY s.sequence, s.scan_id",
             mission_id)) {
      v1::ScanRecord record;
      *record.mutable_header() = sql::HeaderFromRow(row);
      record.set_complete(row[sql::kHeaderColumnCount].as<bool>());
      record.set_registered(row[sql::kHeaderColumnCount + 1].as<bool>());
      const std::string pose = row[sql::kHeaderColumnCount + 2].as<std::string>();
      if (!pose.empty()) *record.mutable_estimated_pose() = FromJson<v1::Pose>(pose);
      const std::string quality = row[sql::kHeaderColumnCount + 3].as<std::string>();
      if (!quality.empty()) *record.mutable_quality() = FromJson<v1::RegistrationQuality>(quality);
      records.push_back(std::move(record));
    }
    return records;
  });
}

std::optional<v1::ScanHeader> Store::NextUnregisteredScan(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::ScanHeader> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx,
                      "SELECT " + sql::kHeaderColumns +
                          " FROM scans s WHERE s.mission_id = $1 AND s.complete AND NOT EXISTS "
                          "(SELECT 1 FROM registrations r WHERE r.scan_id = s.scan_id) ORDER BY s.sequence LIMIT 1",
                      mission_id);
    if (!row) return std::nullopt;
    return sql::HeaderFromRow(*row);
  });
}

}  // namespace vantage::mission
