#pragma once

#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

// The retry policy (RetrySettings, CallWithRetry, ...) is the one every Vantage client shares.
#include "vantage/rpc/retry.hpp"

namespace vantage::mission {

// The scan ids among `candidates` that a FAILED_PRECONDITION answer names as missing: those in `missing_field` (the
// response the service serialized into the status details) and those named whole in the status message.
std::vector<std::string> MissingScanIds(const grpc::Status& status, const std::vector<std::string>& missing_field,
                                        const std::vector<std::string>& candidates);

}  // namespace vantage::mission
