#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

namespace vantage::mission {

struct RetrySettings {
  int max_attempts = 8;
  std::chrono::milliseconds initial_backoff{200};
  std::chrono::milliseconds max_backoff{5000};
};

// A called service stayed unreachable through every retry; the work is left as it is and tried again later.
struct ServiceUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// UNAVAILABLE and friends mean "try again": the service is restarting, overloaded, or the call timed out.
bool IsRetryable(grpc::StatusCode code);

// Runs `call` with a fresh context and deadline per attempt; retries retryable failures with exponential backoff.
// Throws ServiceUnavailable when the attempts run out; returns any other status (OK included). `stop` cuts the
// backoff short when the worker shuts down.
grpc::Status CallWithRetry(const std::string& what, std::chrono::milliseconds deadline, const RetrySettings& retry,
                           const std::atomic<bool>& stop,
                           const std::function<grpc::Status(grpc::ClientContext&)>& call);

// The scan ids among `candidates` that a FAILED_PRECONDITION answer names as missing: those in `missing_field` (the
// response the service serialized into the status details) and those named whole in the status message.
std::vector<std::string> MissingScanIds(const grpc::Status& status, const std::vector<std::string>& missing_field,
                                        const std::vector<std::string>& candidates);

}  // namespace vantage::mission
