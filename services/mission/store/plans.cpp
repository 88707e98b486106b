#include "mission/store/connection_pool.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

namespace vantage::mission {
namespace {

std::optional<StoredPlan> PlanFromRow(const std::optional<pqxx::row>& row) {
  if (!row) return std::nullopt;
  return StoredPlan{FromJson<v1::Plan>((*row)[0].as<std::string>()), (*row)[1].as<std::string>()};
}

}  // namespace

bool Store::SavePlan(const std::string& mission_id, const v1::Plan& plan, const std::string& kind) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const pqxx::result inserted = tx.exec_params(
        "INSERT INTO plans (mission_id, after_scan, phase, kind, stop, plan) VALUES ($1, $2, $3, $4, $5, $6::jsonb) "
        "ON CONFLICT (mission_id, after_scan, phase) DO NOTHING",
        mission_id, plan.after_scan(), static_cast<int>(plan.phase()), kind, plan.stop(), ToJson(plan));
    if (inserted.affected_rows() == 0) return false;
    sql::InsertEvent(tx, mission_id, "plan.created", {{"kind", kind}, {"plan", sql::JsonValue(plan)}});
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
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx, "SELECT stats::text, data FROM map_snapshots WHERE mission_id = $1", mission_id);
    if (!row) return std::nullopt;
    v1::MapSnapshot snapshot;
    snapshot.set_mission_id(mission_id);
    *snapshot.mutable_stats() = FromJson<v1::MapStats>((*row)[0].as<std::string>());
    const pqxx::binarystring data((*row)[1]);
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
    return PlanFromRow(
        sql::FirstRow(tx, "SELECT plan::text, kind FROM plans WHERE mission_id = $1 AND after_scan = $2 AND phase = $3",
                      mission_id, after_scan, static_cast<int>(phase)));
  });
}

std::optional<StoredPlan> Store::LatestPlan(const std::string& mission_id) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<StoredPlan> {
    pqxx::work tx(connection);
    return PlanFromRow(sql::FirstRow(
        tx, "SELECT plan::text, kind FROM plans WHERE mission_id = $1 ORDER BY plan_id DESC LIMIT 1", mission_id));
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

}  // namespace vantage::mission
