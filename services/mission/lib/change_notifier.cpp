#include "mission/lib/change_notifier.hpp"

namespace vantage::mission {

std::uint64_t ChangeNotifier::Version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

void ChangeNotifier::Notify() {
  {
    std::lock_guard lock(mutex_);
    ++version_;
  }
  changed_.notify_all();
}

std::uint64_t ChangeNotifier::WaitForChange(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return version_ != seen; });
  return version_;
}

}  // namespace vantage::mission
