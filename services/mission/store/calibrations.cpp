#include "mission/store/connection_pool.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

// The thermal part of the store (migration 8): each robot's camera calibration and each mission's thermal results.
namespace vantage::mission {

void Store::SaveCalibration(const std::string& robot_id, const std::string& mission_id,
                            const v1::CameraCalibration& calibration) {
  if (!IsUuid(robot_id)) throw store::Invalid("unknown robot " + robot_id);
  v1::CameraCalibration stored = calibration;
  stored.set_robot_id(robot_id);
  pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const std::optional<std::string> mission =
        IsUuid(mission_id) ? std::optional<std::string>(mission_id) : std::nullopt;
    tx.exec_params(
        "INSERT INTO robot_calibrations (robot_id, mission_id, reprojection_rms_px, reprojection_max_px, "
        "calibration) VALUES ($1, $2, $3, $4, $5::jsonb) ON CONFLICT (robot_id) DO UPDATE SET "
        "mission_id = EXCLUDED.mission_id, reprojection_rms_px = EXCLUDED.reprojection_rms_px, "
        "reprojection_max_px = EXCLUDED.reprojection_max_px, calibration = EXCLUDED.calibration, saved_at = now()",
        robot_id, mission, stored.reprojection_rms_px(), stored.reprojection_max_px(), ToJson(stored));
    if (mission) {
      sql::InsertEvent(tx, *mission, "calibration.stored",
                       {{"robot_id", robot_id},
                        {"reprojection_rms_px", stored.reprojection_rms_px()},
                        {"reprojection_max_px", stored.reprojection_max_px()},
                        {"correspondences", stored.correspondences()}});
    }
    tx.commit();
  });
}

std::optional<v1::CameraCalibration> Store::LatestCalibration(const std::string& robot_id) {
  if (!IsUuid(robot_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::CameraCalibration> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx, "SELECT calibration::text FROM robot_calibrations WHERE robot_id = $1", robot_id);
    if (!row) return std::nullopt;
    return FromJson<v1::CameraCalibration>((*row)[0].as<std::string>());
  });
}

void Store::SaveThermalResults(const v1::ThermalResults& results) {
  const std::string bytes = results.SerializeAsString();
  pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    tx.exec_params(
        "INSERT INTO thermal_results (mission_id, scans, anomalies, sensed_share, results) VALUES ($1, $2, $3, $4, "
        "$5) ON CONFLICT (mission_id) DO UPDATE SET scans = EXCLUDED.scans, anomalies = EXCLUDED.anomalies, "
        "sensed_share = EXCLUDED.sensed_share, results = EXCLUDED.results, saved_at = now()",
        results.mission_id(), results.scan_ids_size(), results.anomalies_size(), results.sensed_structural_share(),
        pqxx::binarystring(bytes.data(), bytes.size()));
    sql::InsertEvent(tx, results.mission_id(), "thermal.updated",
                     {{"scans", results.scan_ids_size()},
                      {"anomalies", results.anomalies_size()},
                      {"orthoimages", results.orthoimages_size()},
                      {"doors", results.doors_size()},
                      {"cloud_points", results.cloud().temperature_c_size()},
                      {"sensed_structural_share", results.sensed_structural_share()}});
    tx.commit();
  });
}

std::optional<v1::ThermalResults> Store::LatestThermalResults(const std::string& mission_id) {
  if (!IsUuid(mission_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::ThermalResults> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx, "SELECT results FROM thermal_results WHERE mission_id = $1", mission_id);
    if (!row) return std::nullopt;
    const pqxx::binarystring data((*row)[0]);
    v1::ThermalResults results;
    if (!results.ParseFromString(data.str())) throw std::runtime_error("stored thermal results do not parse");
    return results;
  });
}

}  // namespace vantage::mission
