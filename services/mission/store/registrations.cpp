#include <cmath>

#include "mission/store/connection_pool.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

namespace vantage::mission {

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
    const std::optional<pqxx::row> row = sql::FirstRow(
        tx,
        "SELECT " + sql::kHeaderColumns +
            ", coalesce(r.refined_pose, r.estimated_pose)::text, r.quality::text, r.passed FROM scans s "
            "JOIN registrations r ON r.scan_id = s.scan_id WHERE s.mission_id = $1 ORDER BY s.sequence DESC LIMIT 1",
        mission_id);
    if (!row) return std::nullopt;
    const pqxx::row& last = *row;
    return LastRegistration{sql::HeaderFromRow(last),
                            FromJson<v1::Pose>(last[sql::kHeaderColumnCount].as<std::string>()),
                            FromJson<v1::RegistrationQuality>(last[sql::kHeaderColumnCount + 1].as<std::string>()),
                            last[sql::kHeaderColumnCount + 2].as<bool>()};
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
    // To the micrometre, as the payload always had it (far below what registration resolves).
    sql::InsertEvent(tx, mission_id, "poses.refined",
                     {{"scans", updated}, {"largest_change_m", std::round(largest_change_m * 1e6) / 1e6}});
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
    sql::InsertEvent(
        tx, mission_id, quality.passed() ? "scan.registered" : "scan.failed",
        {{"scan_id", scan_id}, {"pose", sql::JsonValue(estimated_pose)}, {"quality", sql::JsonValue(quality)}});
    tx.commit();
    return true;
  });
}

}  // namespace vantage::mission
