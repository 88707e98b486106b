#include "support/database/test_database.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <random>
#include <stdexcept>

#include <pqxx/pqxx>

namespace vantage::mission::testing {
namespace {

struct TestCluster {
  std::string temp_dir;  // empty when the environment supplied the database
  std::string server_url;
  std::string database_url;
  std::string database_name;
};

std::mutex cluster_mutex;
TestCluster* cluster = nullptr;  // one per test binary, as the test process owns the throwaway server

std::string RunAndRead(const std::string& command) {
  std::array<char, 512> buffer{};
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) output += buffer.data();
  if (pclose(pipe) != 0) throw std::runtime_error(command + " failed: " + output);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  return output;
}

// Replaces the database name in postgresql://user@host:port/name?options.
std::string WithDatabase(const std::string& url, const std::string& name) {
  const std::size_t query = url.find('?');
  const std::string base = url.substr(0, query);
  const std::string options = query == std::string::npos ? "" : url.substr(query);
  const std::size_t authority = base.find("://");
  const std::size_t slash = base.find('/', authority == std::string::npos ? 0 : authority + 3);
  return (slash == std::string::npos ? base : base.substr(0, slash)) + "/" + name + options;
}

}  // namespace

std::string TestDatabaseUrl() {
  std::lock_guard lock(cluster_mutex);
  if (cluster) return cluster->database_url;
  auto created = std::make_unique<TestCluster>();
  if (const char* url = std::getenv("VANTAGE_TEST_DATABASE_URL"); url && *url) {
    created->server_url = url;
  } else {
    char pattern[] = "/tmp/vantage-mission-pg-XXXXXX";
    if (!mkdtemp(pattern)) throw std::runtime_error("cannot create a temporary directory");
    created->temp_dir = pattern;
    created->server_url = RunAndRead("scripts/pg-start.sh " + created->temp_dir + " 2>&1");
  }
  std::random_device random;
  created->database_name = "vantage_test_" + std::to_string(getpid()) + "_" + std::to_string(random() % 100000);
  {
    pqxx::connection connection(created->server_url);
    pqxx::nontransaction tx(connection);
    tx.exec("CREATE DATABASE " + created->database_name);
  }
  created->database_url = WithDatabase(created->server_url, created->database_name);
  cluster = created.release();
  std::atexit(StopTestDatabase);
  return cluster->database_url;
}

void ResetTestDatabase(const std::string& url) {
  pqxx::connection connection(url);
  pqxx::work tx(connection);
  tx.exec("DROP SCHEMA public CASCADE");
  tx.exec("CREATE SCHEMA public");
  tx.commit();
}

void StopTestDatabase() {
  std::lock_guard lock(cluster_mutex);
  if (!cluster) return;
  try {
    pqxx::connection connection(cluster->server_url);
    pqxx::nontransaction tx(connection);
    tx.exec("DROP DATABASE IF EXISTS " + cluster->database_name + " WITH (FORCE)");
  } catch (const std::exception&) {
    // The server may already be gone; the database dies with it.
  }
  if (!cluster->temp_dir.empty()) {
    const int stopped = std::system(("scripts/pg-stop.sh " + cluster->temp_dir + " >/dev/null 2>&1").c_str());
    (void)stopped;  // nothing more to do if it failed: the cluster dies with the machine
    std::error_code ignored;
    std::filesystem::remove_all(cluster->temp_dir, ignored);
  }
  delete cluster;
  cluster = nullptr;
}

}  // namespace vantage::mission::testing
