#include <stdexcept>

#include "mission/store/connection_pool.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"
#include "mission/store/thermal_shots_sql.hpp"

namespace vantage::mission {
namespace sql {

void InsertThermalShots(pqxx::work& tx, const std::string& scan_id, std::uint32_t shot_count,
                        const std::map<std::uint32_t, v1::ThermalShot>& shots) {
  if (!shots.empty() && shots.rbegin()->first >= shot_count) {
    throw store::Invalid("thermal shot " + std::to_string(shots.rbegin()->first) + " of scan " + scan_id +
                         " is past its " + std::to_string(shot_count) + " shots");
  }
  for (const auto& [index, shot] : shots) {
    const std::string bytes = shot.SerializeAsString();
    tx.exec_params(
        "INSERT INTO thermal_shots (scan_id, shot_index, pan_deg, tilt_deg, time_s, width_px, height_px, data) "
        "VALUES ($1, $2, $3, $4, $5, $6, $7, $8) ON CONFLICT (scan_id, shot_index) DO NOTHING",
        scan_id, index, shot.pan_deg(), shot.tilt_deg(), shot.time_s(), shot.width_px(), shot.height_px(),
        pqxx::binarystring(bytes.data(), bytes.size()));
  }
}

std::uint32_t CountThermalShotsIn(pqxx::work& tx, const std::string& scan_id) {
  return tx.exec_params1("SELECT count(*) FROM thermal_shots WHERE scan_id = $1", scan_id)[0].as<std::uint32_t>();
}

}  // namespace sql

bool Store::SaveThermalShot(const std::string& scan_id, std::uint32_t shot_index, const v1::ThermalShot& encoded) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> scan =
        sql::FirstRow(tx, "SELECT thermal_shot_count FROM scans WHERE scan_id = $1 FOR UPDATE", scan_id);
    if (!scan) throw store::Conflict("scan " + scan_id + " does not exist");
    const std::uint32_t before = sql::CountThermalShotsIn(tx, scan_id);
    sql::InsertThermalShots(tx, scan_id, (*scan)[0].as<std::uint32_t>(), {{shot_index, encoded}});
    const bool stored = sql::CountThermalShotsIn(tx, scan_id) > before;
    tx.commit();
    return stored;
  });
}

std::vector<std::pair<std::uint32_t, v1::ThermalShot>> Store::LoadThermalShots(const std::string& scan_id) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<std::pair<std::uint32_t, v1::ThermalShot>> shots;
    for (const pqxx::row& row :
         tx.exec_params("SELECT shot_index, data FROM thermal_shots WHERE scan_id = $1 ORDER BY shot_index", scan_id)) {
      const pqxx::binarystring bytes(row[1]);
      v1::ThermalShot shot;
      if (!shot.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())))
        throw std::runtime_error("stored thermal shot of scan " + scan_id + " does not parse");
      shots.emplace_back(row[0].as<std::uint32_t>(), std::move(shot));
    }
    return shots;
  });
}

std::uint32_t Store::CountThermalShots(const std::string& scan_id) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    return sql::CountThermalShotsIn(tx, scan_id);
  });
}

}  // namespace vantage::mission
