#pragma once

#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <grpcpp/grpcpp.h>

namespace vantage {

// The one mapping from what a handler throws to the status its caller sees: a request the code refuses
// (std::invalid_argument, CodecError, std::domain_error, std::length_error) is INVALID_ARGUMENT, std::out_of_range
// OUT_OF_RANGE, ServiceUnavailable UNAVAILABLE, any other std::exception INTERNAL; the message is the exception's.
grpc::Status StatusOf(const std::exception_ptr& error);

// Runs a handler body and maps what it throws with StatusOf, so a server's handlers only throw and return OK.
template <class Body>
grpc::Status Handle(Body&& body) {
  try {
    return body();
  } catch (...) {
    return StatusOf(std::current_exception());
  }
}

// FAILED_PRECONDITION for a request naming scans the service's mission cache lacks. A non-OK status carries no
// response body, so the ids are in the message and, as the serialized `response` (its missing_scan_ids filled
// here), in the status details, where the caller reads them.
template <class Response>
grpc::Status MissingScansStatus(const std::string& what_lacks, const std::vector<std::string>& missing,
                                Response& response) {
  for (const std::string& id : missing) response.add_missing_scan_ids(id);
  return {grpc::StatusCode::FAILED_PRECONDITION, fmt::format("{} lacks scans: {}", what_lacks, fmt::join(missing, ",")),
          response.SerializeAsString()};
}

}  // namespace vantage
