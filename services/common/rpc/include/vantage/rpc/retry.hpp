#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>

#include <grpcpp/grpcpp.h>

namespace vantage {

// Exponential backoff: each wait twice the last, up to `ceiling`. One rule for every caller that retries (the
// mission service's calls to registration and planning, the robot's calls to the cloud), in any unit.
template <class Duration>
Duration NextBackoff(Duration current, Duration ceiling) {
  return std::min(current * 2, ceiling);
}

struct RetrySettings {
  int max_attempts = 8;
  std::chrono::milliseconds initial_backoff{200};
  std::chrono::milliseconds max_backoff{5000};
};

// A called service stayed unreachable through every retry; the work is left as it is and tried again later.
struct ServiceUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Lets a worker that shuts down cut its outgoing calls short: calls in flight are cancelled, backoffs end, and no
// new call starts.
class CallCanceller {
 public:
  bool Stopped() const { return stopped_.load(); }
  void CancelAll();
  void Reset() { stopped_.store(false); }
  // False (and nothing tracked) when already stopped.
  bool Track(grpc::ClientContext* context);
  void Untrack(grpc::ClientContext* context);

 private:
  std::atomic<bool> stopped_{false};
  std::mutex mutex_;
  std::set<grpc::ClientContext*> in_flight_;
};

// UNAVAILABLE and friends mean "try again": the service is restarting, overloaded, or the call timed out.
bool IsRetryable(grpc::StatusCode code);

// Runs `call` with a fresh context and deadline per attempt; retries retryable failures with exponential backoff.
// Throws ServiceUnavailable when the attempts run out or `canceller` stops the worker, and at once (logged,
// event=call_refused) when the service refuses the caller's credentials (UNAUTHENTICATED, PERMISSION_DENIED): a
// misconfigured token is the deployment's to fix, so the work waits rather than fails. Returns any other status
// (OK included).
grpc::Status CallWithRetry(const std::string& what, std::chrono::milliseconds deadline, const RetrySettings& retry,
                           CallCanceller& canceller, const std::function<grpc::Status(grpc::ClientContext&)>& call);

}  // namespace vantage
