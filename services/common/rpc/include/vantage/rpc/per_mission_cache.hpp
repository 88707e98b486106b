#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include <spdlog/spdlog.h>

namespace vantage {

// What a stateless-on-disk service keeps per mission (a combined map, an occupancy map): the `max_missions` most
// recently used, built on first use by `make`. An evicted mission is rebuilt by its caller re-sending its scans, so
// eviction only costs time. Entries are shared: a handler keeps its mission alive while it works even if another
// request evicts it meanwhile. Each entry guards its own contents; this class only guards the set.
template <class Entry>
class PerMissionCache {
 public:
  PerMissionCache(std::size_t max_missions, std::function<std::shared_ptr<Entry>()> make)
      : max_missions_(max_missions), make_(std::move(make)) {}

  // The mission's entry if the cache holds one, without creating it or counting it as a use.
  std::shared_ptr<Entry> Find(const std::string& mission_id) {
    const std::lock_guard lock(mutex_);
    const auto found = entries_.find(mission_id);
    return found == entries_.end() ? nullptr : found->second;
  }

  // The mission's entry, created (after evicting the least recently used ones beyond the bound) if absent.
  std::shared_ptr<Entry> Get(const std::string& mission_id) {
    const std::lock_guard lock(mutex_);
    const auto found = entries_.find(mission_id);
    if (found != entries_.end()) {
      recency_.remove(mission_id);
      recency_.push_front(mission_id);
      return found->second;
    }
    while (entries_.size() >= max_missions_ && !recency_.empty()) {
      spdlog::info("event=cache_evicted mission={}", recency_.back());
      entries_.erase(recency_.back());
      recency_.pop_back();
    }
    std::shared_ptr<Entry> entry = make_();
    entries_[mission_id] = entry;
    recency_.push_front(mission_id);
    return entry;
  }

 private:
  std::mutex mutex_;
  std::size_t max_missions_;
  std::function<std::shared_ptr<Entry>()> make_;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::list<std::string> recency_;  // most recent first
};

}  // namespace vantage
