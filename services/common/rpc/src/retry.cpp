#include "vantage/rpc/retry.hpp"

#include <thread>

#include <spdlog/spdlog.h>

namespace vantage {

bool IsRetryable(grpc::StatusCode code) {
  return code == grpc::StatusCode::UNAVAILABLE || code == grpc::StatusCode::DEADLINE_EXCEEDED ||
         code == grpc::StatusCode::ABORTED || code == grpc::StatusCode::RESOURCE_EXHAUSTED;
}

void CallCanceller::CancelAll() {
  stopped_.store(true);
  std::lock_guard lock(mutex_);
  for (grpc::ClientContext* context : in_flight_) context->TryCancel();
}

bool CallCanceller::Track(grpc::ClientContext* context) {
  std::lock_guard lock(mutex_);
  if (stopped_.load()) return false;
  in_flight_.insert(context);
  return true;
}

void CallCanceller::Untrack(grpc::ClientContext* context) {
  std::lock_guard lock(mutex_);
  in_flight_.erase(context);
}

grpc::Status CallWithRetry(const std::string& what, std::chrono::milliseconds deadline, const RetrySettings& retry,
                           CallCanceller& canceller, const std::function<grpc::Status(grpc::ClientContext&)>& call) {
  std::chrono::milliseconds backoff = retry.initial_backoff;
  for (int attempt = 1;; ++attempt) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + deadline);
    if (!canceller.Track(&context)) throw ServiceUnavailable(what + " not started: shutting down");
    const grpc::Status status = call(context);
    canceller.Untrack(&context);
    if (canceller.Stopped()) throw ServiceUnavailable(what + " cut short: shutting down");
    if (status.error_code() == grpc::StatusCode::UNAUTHENTICATED ||
        status.error_code() == grpc::StatusCode::PERMISSION_DENIED) {
      spdlog::error("event=call_refused call={} code={} reason=\"{}\"", what, static_cast<int>(status.error_code()),
                    status.error_message());
      throw ServiceUnavailable(what + " was refused (" + status.error_message() +
                               "): is the service token the called service's?");
    }
    if (status.ok() || !IsRetryable(status.error_code())) return status;
    if (attempt >= retry.max_attempts) {
      throw ServiceUnavailable(what + " failed after " + std::to_string(attempt) +
                               " attempts: " + status.error_message());
    }
    spdlog::warn("event=call_retry call={} attempt={} code={} reason=\"{}\" backoff_ms={}", what, attempt,
                 static_cast<int>(status.error_code()), status.error_message(), backoff.count());
    const auto until = std::chrono::steady_clock::now() + backoff;
    while (std::chrono::steady_clock::now() < until && !canceller.Stopped()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    backoff = NextBackoff(backoff, retry.max_backoff);
  }
}

}  // namespace vantage
