#pragma once

#include <string>

namespace vantage::mission::testing {

// A PostgreSQL database for one test binary: the one VANTAGE_TEST_DATABASE_URL names, or else a throwaway cluster
// started with scripts/pg-start.sh in a temporary directory (stopped and removed by StopTestDatabase). Inside it, a
// fresh database with a unique name so concurrent test binaries do not see each other's rows.
std::string TestDatabaseUrl();
// Drops every table, so the next test starts from an empty schema.
void ResetTestDatabase(const std::string& url);
void StopTestDatabase();

}  // namespace vantage::mission::testing
