#include "mission/http/json_error.hpp"

#include <absl/status/status.h>
#include <nlohmann/json.hpp>

namespace vantage::mission::http {

HttpResponse ErrorResponse(int http_status, const std::string& code, const std::string& message) {
  HttpResponse response;
  response.status = http_status;
  const nlohmann::json body = {{"error", {{"code", code}, {"message", message}}}};
  response.body = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (http_status == 401) response.headers.emplace_back("WWW-Authenticate", "Bearer realm=\"vantage\"");
  return response;
}

HttpResponse ErrorResponse(const grpc::Status& status) {
  return ErrorResponse(HttpStatusOf(status.error_code()), StatusCodeName(status.error_code()), status.error_message());
}

int HttpStatusOf(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return 200;
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::OUT_OF_RANGE:
      return 400;
    case grpc::StatusCode::UNAUTHENTICATED:
      return 401;
    case grpc::StatusCode::PERMISSION_DENIED:
      return 403;
    case grpc::StatusCode::NOT_FOUND:
      return 404;
    case grpc::StatusCode::ALREADY_EXISTS:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::ABORTED:
      return 409;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return 429;
    case grpc::StatusCode::CANCELLED:
      return 499;
    case grpc::StatusCode::UNIMPLEMENTED:
      return 501;
    case grpc::StatusCode::UNAVAILABLE:
      return 503;
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return 504;
    default:
      return 500;
  }
}

std::string StatusCodeName(grpc::StatusCode code) {
  // gRPC's codes are absl's, number for number; absl names the codes it knows and gives "" for any other value.
  const std::string name = absl::StatusCodeToString(static_cast<absl::StatusCode>(code));
  return name.empty() ? "UNKNOWN" : name;
}

}  // namespace vantage::mission::http
