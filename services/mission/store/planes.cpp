#include "mission/store/connection_pool.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

// The thermal-model service's plane model, the latest per mission (plane_models, migration 6).
namespace vantage::mission {

void Store::SavePlaneModel(const v1::PlaneModel& model) {
  pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    tx.exec_params(
        "INSERT INTO plane_models (mission_id, planes, scans, model) VALUES ($1, $2, $3, $4::jsonb) "
        "ON CONFLICT (mission_id) DO UPDATE SET planes = EXCLUDED.planes, scans = EXCLUDED.scans, "
        "model = EXCLUDED.model, saved_at = now()",
        model.mission_id(), model.planes_size(), model.scan_ids_size(), ToJson(model));
    sql::InsertEvent(
        tx, model.mission_id(), "planes.updated",
        {{"planes", model.planes_size()}, {"scans", model.scan_ids_size()}, {"updated_at", model.updated_at()}});
    tx.commit();
  });
}

std::optional<v1::PlaneModel> Store::LatestPlaneModel(const std::string& mission_id) {
  if (!IsUuid(mission_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::PlaneModel> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx, "SELECT model::text FROM plane_models WHERE mission_id = $1", mission_id);
    if (!row) return std::nullopt;
    return FromJson<v1::PlaneModel>((*row)[0].as<std::string>());
  });
}

}  // namespace vantage::mission
