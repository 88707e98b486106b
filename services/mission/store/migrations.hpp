#pragma once

#include <string>
#include <vector>

#include <pqxx/pqxx>

namespace vantage::mission {

struct Migration {
  int version;
  std::string description;
  std::string sql;
};

// The schema, as an append-only list: a released migration is never edited, a change is a new version.
const std::vector<Migration>& Migrations();

// Applies every migration not yet recorded in `schema_migrations`, each once and in its own transaction, under an
// advisory lock so replicas starting together do not race. Returns the number applied now.
int ApplyMigrations(pqxx::connection& connection);

}  // namespace vantage::mission
