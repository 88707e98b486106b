#include "mission/store/connection_pool.hpp"

namespace vantage::mission {

ConnectionPool::ConnectionPool(ConnectionPoolSettings settings) : settings_(std::move(settings)) {}

std::unique_ptr<pqxx::connection> ConnectionPool::Acquire() {
  {
    std::lock_guard lock(mutex_);
    while (!idle_.empty()) {
      std::unique_ptr<pqxx::connection> connection = std::move(idle_.back());
      idle_.pop_back();
      if (connection->is_open()) return connection;
    }
  }
  return Connect();
}

std::unique_ptr<pqxx::connection> ConnectionPool::Connect() const {
  return std::make_unique<pqxx::connection>(settings_.database_url);
}

void ConnectionPool::Release(std::unique_ptr<pqxx::connection> connection) {
  if (!connection || !connection->is_open()) return;
  std::lock_guard lock(mutex_);
  if (idle_.size() < settings_.max_idle_connections) idle_.push_back(std::move(connection));
}

}  // namespace vantage::mission
