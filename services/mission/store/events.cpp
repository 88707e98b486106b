#include "mission/store/connection_pool.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

namespace vantage::mission {

void Store::AppendEvent(const std::string& mission_id, const std::string& type, const nlohmann::json& payload) {
  pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    sql::InsertEvent(tx, mission_id, type, payload);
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
         tx.exec_params("SELECT event_id, mission_id::text, type, payload::text, " + sql::Timestamp("created_at") +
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
