#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "mission/store/connection_pool.hpp"
#include "mission/store/store.hpp"
#include "support/database/test_database.hpp"

namespace vantage::mission::testing {

// A test of the mission service over a real store: each test starts from an empty database, migrated unless the test
// is about migrating.
class StoreFixture : public ::testing::Test {
 protected:
  explicit StoreFixture(bool migrate = true) : migrate_(migrate) {}

  void SetUp() override {
    url_ = TestDatabaseUrl();
    ResetTestDatabase(url_);
    pool_ = std::make_unique<ConnectionPool>(ConnectionPoolSettings{.database_url = url_});
    store_ = std::make_unique<Store>(*pool_);
    if (migrate_) store_->Migrate();
  }

  std::string url_;
  std::unique_ptr<ConnectionPool> pool_;
  std::unique_ptr<Store> store_;

 private:
  bool migrate_;
};

}  // namespace vantage::mission::testing
