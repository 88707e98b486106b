#include "mission/grpc/admin_operations.hpp"

#include <spdlog/spdlog.h>

#include "vantage/auth/principal.hpp"
#include "vantage/auth/token.hpp"

namespace vantage::mission {
namespace {

constexpr std::size_t kMaxLabelBytes = 200;
constexpr std::size_t kMaxRobotNameBytes = 200;

grpc::Status Invalid(const std::string& message) { return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, message); }

}  // namespace

AdminOperations::AdminOperations(Store& store) : store_(store) {}

grpc::Status AdminOperations::CreateToken(const v1::CreateTokenRequest& request, v1::CreateTokenResponse& response) {
  const std::optional<auth::Role> role = auth::RoleFromName(request.role());
  // The service role's tokens are the services' own start-up secrets, not the database's.
  if (!role || *role == auth::Role::kService) {
    return Invalid("role must be robot, operator or admin, not '" + request.role() + "'");
  }
  if (*role == auth::Role::kRobot && request.robot_name().empty()) {
    return Invalid("a robot token needs robot_name (the robot is registered if it is new)");
  }
  if (*role != auth::Role::kRobot && !request.robot_name().empty()) {
    return Invalid("only a robot token names a robot; a " + request.role() + " token has no robot_name");
  }
  if (request.robot_name().size() > kMaxRobotNameBytes) {
    return Invalid("robot_name is longer than " + std::to_string(kMaxRobotNameBytes) + " bytes");
  }
  if (request.label().size() > kMaxLabelBytes) {
    return Invalid("label is longer than " + std::to_string(kMaxLabelBytes) + " bytes");
  }
  if (request.expires_in_s() > kMaxTokenLifetimeS) {
    return Invalid("expires_in_s is at most " + std::to_string(kMaxTokenLifetimeS) + " (10 years; 0: never)");
  }
  const std::string secret = auth::NewToken();
  try {
    *response.mutable_token() = store_.CreateToken({.digest_hex = auth::HexOf(auth::DigestOf(secret)),
                                                    .role = request.role(),
                                                    .robot_name = request.robot_name(),
                                                    .label = request.label(),
                                                    .expires_in_s = request.expires_in_s()});
  } catch (const store::Invalid& error) {
    return Invalid(error.what());
  }
  response.set_secret(secret);
  spdlog::info("event=token_created token={} role={} robot={} expires_at=\"{}\"", response.token().token_id(),
               response.token().role(), response.token().robot_id(), response.token().expires_at());
  return grpc::Status::OK;
}

grpc::Status AdminOperations::ListTokens(const v1::ListTokensRequest&, v1::ListTokensResponse& response) {
  for (v1::Token& token : store_.ListTokens()) *response.add_tokens() = std::move(token);
  return grpc::Status::OK;
}

grpc::Status AdminOperations::RevokeToken(const v1::RevokeTokenRequest& request, v1::Token& response) {
  std::optional<v1::Token> revoked = store_.RevokeToken(request.token_id());
  if (!revoked) return grpc::Status(grpc::StatusCode::NOT_FOUND, "token '" + request.token_id() + "' does not exist");
  response = std::move(*revoked);
  spdlog::info("event=token_revoked token={} role={} robot={}", response.token_id(), response.role(),
               response.robot_id());
  return grpc::Status::OK;
}

}  // namespace vantage::mission
