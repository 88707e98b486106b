#include "mission/http/admin_routes.hpp"

#include <google/protobuf/util/json_util.h>

#include "mission/http/json_error.hpp"
#include "mission/http/rest_api.hpp"

namespace vantage::mission::http {
namespace {

HttpResponse Answer(const grpc::Status& status, const google::protobuf::Message& message, int http_status = 200) {
  if (!status.ok()) return ErrorResponse(status);
  HttpResponse response;
  response.status = http_status;
  response.body = RestJson(message);
  return response;
}

HttpResponse CreateToken(AdminOperations& admin, const HttpRequest& http_request) {
  v1::CreateTokenRequest request;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;  // a misspelt field is an error, not a token of the wrong kind
  const auto parsed = google::protobuf::util::JsonStringToMessage(http_request.body, &request, options);
  if (!parsed.ok()) {
    return ErrorResponse(400, "INVALID_ARGUMENT",
                         "the body is not a token request as JSON: " + std::string(parsed.message()));
  }
  v1::CreateTokenResponse response;
  return Answer(admin.CreateToken(request, response), response, 201);
}

}  // namespace

void AddAdminRoutes(Router& router, AdminOperations& admin) {
  router.Add("POST", "/v1/tokens",
             [&admin](const HttpRequest& request, const PathParams&) { return CreateToken(admin, request); });
  router.Add("GET", "/v1/tokens", [&admin](const HttpRequest&, const PathParams&) {
    v1::ListTokensResponse response;
    return Answer(admin.ListTokens({}, response), response);
  });
  router.Add("DELETE", "/v1/tokens/{id}", [&admin](const HttpRequest&, const PathParams& params) {
    v1::RevokeTokenRequest request;
    request.set_token_id(params.at("id"));
    v1::Token response;
    return Answer(admin.RevokeToken(request, response), response);
  });
}

}  // namespace vantage::mission::http
