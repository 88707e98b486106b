#include <regex>

#include "mission/store/connection_pool.hpp"
#include "mission/store/migrations.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

namespace vantage::mission {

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
            sql::kRobotColumns,
        name);
    tx.commit();
    return sql::RobotFromRow(row);
  });
}

std::optional<v1::Robot> Store::GetRobot(const std::string& robot_id) {
  if (!IsUuid(robot_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::Robot> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx, "SELECT " + sql::kRobotColumns + " FROM robots WHERE robot_id = $1", robot_id);
    if (!row) return std::nullopt;
    return sql::RobotFromRow(*row);
  });
}

std::vector<v1::Robot> Store::ListRobots() {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<v1::Robot> robots;
    for (const pqxx::row& row : tx.exec("SELECT " + sql::kRobotColumns + " FROM robots ORDER BY name")) {
      robots.push_back(sql::RobotFromRow(row));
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

}  // namespace vantage::mission
