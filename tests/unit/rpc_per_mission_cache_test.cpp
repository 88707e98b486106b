#include "vantage/rpc/per_mission_cache.hpp"

#include <memory>
#include <string>

#include <gtest/gtest.h>

namespace vantage {
namespace {

struct Counter {
  int uses = 0;
};

PerMissionCache<Counter> CacheOf(std::size_t max_missions, int& created) {
  return PerMissionCache<Counter>(max_missions, [&created] {
    ++created;
    return std::make_shared<Counter>();
  });
}

TEST(PerMissionCache, GetCreatesOnceAndFindNeverCreates) {
  int created = 0;
  PerMissionCache<Counter> cache = CacheOf(4, created);
  EXPECT_EQ(cache.Find("m1"), nullptr);
  EXPECT_EQ(created, 0);
  const std::shared_ptr<Counter> first = cache.Get("m1");
  first->uses = 7;
  EXPECT_EQ(cache.Get("m1")->uses, 7);
  EXPECT_EQ(cache.Find("m1"), first);
  EXPECT_EQ(created, 1);
}

TEST(PerMissionCache, EvictsTheLeastRecentlyUsed) {
  int created = 0;
  PerMissionCache<Counter> cache = CacheOf(2, created);
  cache.Get("m1");
  cache.Get("m2");
  cache.Get("m1");  // m2 is now the least recently used
  const std::shared_ptr<Counter> kept_by_a_handler = cache.Get("m2");
  cache.Get("m1");
  cache.Get("m3");  // evicts m2
  EXPECT_NE(cache.Find("m1"), nullptr);
  EXPECT_EQ(cache.Find("m2"), nullptr);
  EXPECT_NE(cache.Find("m3"), nullptr);
  // A handler still working on an evicted mission keeps its entry alive.
  kept_by_a_handler->uses = 1;
  EXPECT_EQ(kept_by_a_handler.use_count(), 1);
  EXPECT_EQ(created, 3);
}

TEST(PerMissionCache, FindDoesNotCountAsAUse) {
  int created = 0;
  PerMissionCache<Counter> cache = CacheOf(2, created);
  cache.Get("m1");
  cache.Get("m2");
  cache.Find("m1");
  cache.Get("m3");  // m1 was least recently *got*: evicted
  EXPECT_EQ(cache.Find("m1"), nullptr);
  EXPECT_NE(cache.Find("m2"), nullptr);
}

}  // namespace
}  // namespace vantage
