#include "mission/http/http_gateway.hpp"

#include <spdlog/spdlog.h>

#include "mission/http/json_error.hpp"
#include "mission/store/store_errors.hpp"
#include "vantage/auth/authorize.hpp"

namespace vantage::mission::http {

HttpGateway::HttpGateway(const Router& api, const Router& admin_api, const auth::Authenticator& authenticator,
                         const StaticFiles& static_files)
    : api_(api), admin_api_(admin_api), authenticator_(authenticator), static_files_(static_files) {}

HttpResponse HttpGateway::Handle(const HttpRequest& request) const {
  if (request.path == "/healthz") {
    HttpResponse response;
    response.body = "{\"status\":\"SERVING\"}";
    return response;
  }
  if (request.path == "/v1" || request.path.rfind("/v1/", 0) == 0) {
    HttpResponse response = HandleApi(request);
    if (!response.stream) response.headers.emplace_back("Cache-Control", "no-store");
    return response;
  }
  if (request.method != "GET") return ErrorResponse(405, "METHOD_NOT_ALLOWED", "only GET is served outside /v1");
  return static_files_.Serve(request.path);
}

HttpResponse HttpGateway::HandleApi(const HttpRequest& request) const {
  try {
    const bool admin_only = admin_api_.Matches(request.path);
    const auth::Authorization authorization =
        admin_only
            ? auth::Authorize(request.authorization, authenticator_, {auth::Role::kAdmin})
            : auth::Authorize(request.authorization, authenticator_, {auth::Role::kOperator, auth::Role::kAdmin});
    if (authorization.refusal == auth::Refusal::kUnauthenticated) {
      return ErrorResponse(401, "UNAUTHENTICATED", authorization.message);
    }
    if (authorization.refusal == auth::Refusal::kUnavailable) {
      spdlog::error("event=http_error method={} path={} reason=\"{}\"", request.method, request.path,
                    authorization.message);
      return ErrorResponse(503, "UNAVAILABLE", "the database is not reachable; try again");
    }
    if (!authorization) return ErrorResponse(403, "PERMISSION_DENIED", authorization.message);
    return (admin_only ? admin_api_ : api_).Dispatch(request);
  } catch (const store::Unavailable& error) {
    spdlog::error("event=http_error method={} path={} reason=\"{}\"", request.method, request.path, error.what());
    return ErrorResponse(503, "UNAVAILABLE", "the database is not reachable; try again");
  } catch (const std::exception& error) {
    spdlog::error("event=http_error method={} path={} reason=\"{}\"", request.method, request.path, error.what());
    return ErrorResponse(500, "INTERNAL", "internal error (see the mission service's log)");
  }
}

}  // namespace vantage::mission::http
