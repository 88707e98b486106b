#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace vantage::mission {

// In-process wake-up for long polls and event streams: whoever changes a mission calls Notify(); waiters wake at
// once instead of at their next database poll. Other replicas' changes are still seen by polling.
class ChangeNotifier {
 public:
  std::uint64_t Version() const;
  void Notify();
  // Waits until the version differs from `seen` or `timeout` passes; returns the current version.
  std::uint64_t WaitForChange(std::uint64_t seen, std::chrono::milliseconds timeout) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::uint64_t version_ = 0;
};

}  // namespace vantage::mission
