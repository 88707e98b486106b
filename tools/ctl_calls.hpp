#pragma once

// What every vantage-ctl command does around a call: a deadline, and a failed call reported on stderr.

#include <chrono>
#include <iostream>
#include <string>

#include <grpcpp/grpcpp.h>

namespace vantage {

inline std::chrono::system_clock::time_point In(double seconds) {
  return std::chrono::system_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
}

// Prints why the call failed and returns the command's exit code (1).
inline int Fail(const std::string& what, const grpc::Status& status) {
  std::cerr << "vantage-ctl: " << what << " failed: " << status.error_message() << " (gRPC code "
            << static_cast<int>(status.error_code()) << ")\n";
  return 1;
}

}  // namespace vantage
