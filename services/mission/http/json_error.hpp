#pragma once

#include <string>

#include <grpcpp/support/status.h>

#include "mission/http/http_message.hpp"

namespace vantage::mission::http {

// Every REST error is {"error": {"code": "NOT_FOUND", "message": "..."}}: the code is the gRPC status name, so the
// REST and gRPC APIs say the same thing about the same failure.
HttpResponse ErrorResponse(int http_status, const std::string& code, const std::string& message);
// A Fleet call's failure as REST: NOT_FOUND 404, INVALID_ARGUMENT 400, FAILED_PRECONDITION 409, ...
HttpResponse ErrorResponse(const grpc::Status& status);
int HttpStatusOf(grpc::StatusCode code);
std::string StatusCodeName(grpc::StatusCode code);

}  // namespace vantage::mission::http
