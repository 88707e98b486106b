#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pqxx/pqxx>

#include "mission/store/store_errors.hpp"

namespace vantage::mission {

struct ConnectionPoolSettings {
  std::string database_url;
  std::size_t max_idle_connections = 8;
  int reconnect_attempts = 3;  // a broken connection (PostgreSQL restarted) is replaced and the work retried
};

// A small pool of PostgreSQL connections: each call borrows one for its duration, so threads never share a
// connection, and a connection that broke is dropped instead of being returned.
class ConnectionPool {
 public:
  explicit ConnectionPool(ConnectionPoolSettings settings);

  // Runs `work` on a borrowed connection. On pqxx::broken_connection the connection is discarded and `work` runs
  // again on a fresh one (the transaction inside `work` was rolled back by the server, so this is safe). What still
  // fails leaves as the store's own errors (store_errors.hpp), so no caller needs to know pqxx.
  template <typename Work>
  auto Run(Work&& work) -> decltype(work(std::declval<pqxx::connection&>())) {
    try {
      return RunReconnecting(work);
    } catch (const pqxx::broken_connection& error) {
      throw store::Unavailable(error.what());
    } catch (const pqxx::unique_violation& error) {
      throw store::Concurrent(error.what());
    }
  }

  const std::string& database_url() const { return settings_.database_url; }

  // A connection of its own, outside the pool (for a session lock that lives as long as the caller holds it).
  std::unique_ptr<pqxx::connection> Connect() const;

 private:
  template <typename Work>
  auto RunReconnecting(Work& work) -> decltype(work(std::declval<pqxx::connection&>())) {
    for (int attempt = 0;; ++attempt) {
      std::unique_ptr<pqxx::connection> connection = Acquire();
      try {
        if constexpr (std::is_void_v<decltype(work(*connection))>) {
          work(*connection);
          Release(std::move(connection));
          return;
        } else {
          auto result = work(*connection);
          Release(std::move(connection));
          return result;
        }
      } catch (const pqxx::broken_connection&) {
        if (attempt + 1 >= settings_.reconnect_attempts) throw;
      } catch (...) {
        Release(std::move(connection));
        throw;
      }
    }
  }

  std::unique_ptr<pqxx::connection> Acquire();
  void Release(std::unique_ptr<pqxx::connection> connection);

  ConnectionPoolSettings settings_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<pqxx::connection>> idle_;
};

}  // namespace vantage::mission
