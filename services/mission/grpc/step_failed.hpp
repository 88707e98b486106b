#pragma once

#include <stdexcept>
#include <string>

#include <grpcpp/grpcpp.h>

namespace vantage::mission {

// A call that failed for a reason retrying cannot fix: the mission fails with the message.
struct StepFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline void CheckOk(const grpc::Status& status, const std::string& what) {
  if (!status.ok()) throw StepFailed(what + " failed: " + status.error_message());
}

}  // namespace vantage::mission
