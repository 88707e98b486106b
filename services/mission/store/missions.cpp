#include "mission/lib/state_machine.hpp"
#include "mission/store/connection_pool.hpp"
#include "mission/store/proto_json.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

namespace vantage::mission {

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
    sql::InsertEvent(tx, mission_id, "mission.created",
                     {{"robot_id", robot_id}, {"name", name}, {"settings", sql::JsonValue(settings)}});
    const v1::Mission mission =
        sql::MissionFromRow(tx.exec_params1(sql::kMissionSelect + "WHERE m.mission_id = $1", mission_id));
    tx.commit();
    return mission;
  });
}

std::optional<v1::Mission> Store::GetMission(const std::string& mission_id) {
  if (!IsUuid(mission_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::Mission> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row = sql::FirstRow(tx, sql::kMissionSelect + "WHERE m.mission_id = $1", mission_id);
    if (!row) return std::nullopt;
    return sql::MissionFromRow(*row);
  });
}

std::vector<v1::Mission> Store::ListMissions(const std::string& robot_id) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<v1::Mission> missions;
    if (!robot_id.empty() && !IsUuid(robot_id)) return missions;
    const pqxx::result rows =
        robot_id.empty()
            ? tx.exec(sql::kMissionSelect + "ORDER BY m.created_at")
            : tx.exec_params(sql::kMissionSelect + "WHERE m.robot_id = $1 ORDER BY m.created_at", robot_id);
    for (const pqxx::row& row : rows) missions.push_back(sql::MissionFromRow(row));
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
    const std::optional<pqxx::row> row =
        sql::FirstRow(tx,
                      sql::kMissionSelect +
                          "WHERE m.robot_id = $1 ORDER BY (m.state IN ($2, $3, $4)), "
                          "CASE WHEN m.state IN ($2, $3, $4) THEN -extract(epoch FROM m.created_at) "
                          "ELSE extract(epoch FROM m.created_at) END LIMIT 1",
                      robot_id, static_cast<int>(v1::MISSION_STATE_COMPLETED),
                      static_cast<int>(v1::MISSION_STATE_ABORTED), static_cast<int>(v1::MISSION_STATE_FAILED));
    if (!row) return std::nullopt;
    return sql::MissionFromRow(*row);
  });
}

std::optional<StoredMissionState> Store::ReadMissionState(const std::string& mission_id) {
  std::optional<v1::Mission> mission = GetMission(mission_id);
  if (!mission) return std::nullopt;
  StoredMissionState stored{std::move(*mission), NextUnregisteredScan(mission_id), LastRegistered(mission_id),
                            std::nullopt};
  if (stored.last_registration) {
    stored.plan_after_last = FindPlan(mission_id, stored.last_registration->header.sequence(), stored.mission.phase());
  }
  return stored;
}

v1::Mission Store::TransitionMission(const std::string& mission_id, v1::MissionState to, const std::string& reason,
                                     std::optional<v1::Phase> phase) {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    const std::optional<sql::LockedMission> current = sql::LockMission(tx, mission_id);
    if (!current) throw store::Conflict("mission " + mission_id + " does not exist");
    sql::TransitionLocked(tx, mission_id, *current, to, reason, phase);
    const v1::Mission mission =
        sql::MissionFromRow(tx.exec_params1(sql::kMissionSelect + "WHERE m.mission_id = $1", mission_id));
    tx.commit();
    return mission;
  });
}

namespace {

// The advisory lock belongs to the session: it lasts exactly as long as this connection.
class SessionLockLease : public MissionLease {
 public:
  explicit SessionLockLease(std::unique_ptr<pqxx::connection> connection) : connection_(std::move(connection)) {}

 private:
  std::unique_ptr<pqxx::connection> connection_;
};

}  // namespace

std::unique_ptr<MissionLease> Store::TryLeaseMission(const std::string& mission_id) {
  try {
    std::unique_ptr<pqxx::connection> connection = pool_.Connect();
    bool locked = false;
    {
      pqxx::nontransaction tx(*connection);
      locked = tx.exec_params1("SELECT pg_try_advisory_lock(hashtext('mission:' || $1))", mission_id)[0].as<bool>();
    }
    if (!locked) return nullptr;
    return std::make_unique<SessionLockLease>(std::move(connection));
  } catch (const pqxx::broken_connection& error) {
    throw store::Unavailable(error.what());
  }
}

}  // namespace vantage::mission
