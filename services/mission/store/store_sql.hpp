#pragma once

#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>
#include <pqxx/pqxx>

#include "vantage/v1/fleet.pb.h"
#include "vantage/v1/mission.pb.h"
#include "vantage/v1/scan.pb.h"

// The pieces of SQL and the row readers the store's aggregate files share; internal to the store.
namespace vantage::mission::sql {

// A timestamptz column as ISO 8601 UTC with milliseconds, the form every API returns.
std::string Timestamp(const std::string& column);

extern const std::string kRobotColumns;
v1::Robot RobotFromRow(const pqxx::row& row);

// Selects the columns MissionFromRow reads; a WHERE/ORDER BY clause follows.
extern const std::string kMissionSelect;
v1::Mission MissionFromRow(const pqxx::row& row);

// The columns of `scans s` that make a ScanHeader, in the order HeaderFromRow reads them.
extern const std::string kHeaderColumns;
constexpr int kHeaderColumnCount = 12;
v1::ScanHeader HeaderFromRow(const pqxx::row& row);

// The first row of a query, if there is one.
template <typename... Params>
std::optional<pqxx::row> FirstRow(pqxx::work& tx, const std::string& query, Params&&... params) {
  const pqxx::result rows = tx.exec_params(query, std::forward<Params>(params)...);
  if (rows.empty()) return std::nullopt;
  return rows[0];
}

// A message as a JSON value (protobuf's JSON mapping, proto field names), to nest in an event payload.
nlohmann::json JsonValue(const google::protobuf::Message& message);

// Records an event in the caller's transaction, stamped with the mission's state at that moment.
void InsertEvent(pqxx::work& tx, const std::string& mission_id, const std::string& type, const nlohmann::json& payload);

struct LockedMission {
  v1::MissionState state;
  v1::Phase phase;
  std::string robot_id;
};

// Locks the mission's row for the rest of the transaction; nullopt when there is no such mission.
std::optional<LockedMission> LockMission(pqxx::work& tx, const std::string& mission_id);
// Checks the state machine, updates the locked mission and records `state.changed` (and `mission.<state>` when it
// ends); a no-op when it already is in `to` with the same phase.
void TransitionLocked(pqxx::work& tx, const std::string& mission_id, const LockedMission& current, v1::MissionState to,
                      const std::string& reason, std::optional<v1::Phase> phase);
std::uint32_t ExpectedSequenceIn(pqxx::work& tx, const std::string& mission_id);

}  // namespace vantage::mission::sql
