#include "vantage/auth/grpc_auth.hpp"

#include <string>

namespace vantage::auth {

Authorization AuthorizeCall(const grpc::ServerContext& context, const Authenticator& authenticator,
                            std::initializer_list<Role> allowed) {
  const auto& metadata = context.client_metadata();
  const auto found = metadata.find("authorization");
  const std::string_view header =
      found == metadata.end() ? std::string_view() : std::string_view(found->second.data(), found->second.size());
  return Authorize(header, authenticator, allowed);
}

grpc::Status StatusOf(const Authorization& authorization) {
  switch (authorization.refusal) {
    case Refusal::kNone:
      return grpc::Status::OK;
    case Refusal::kUnauthenticated:
      return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, authorization.message);
    case Refusal::kPermissionDenied:
      return grpc::Status(grpc::StatusCode::PERMISSION_DENIED, authorization.message);
    case Refusal::kUnavailable:
      return grpc::Status(grpc::StatusCode::UNAVAILABLE, authorization.message);
  }
  return grpc::Status(grpc::StatusCode::INTERNAL, "unknown refusal");
}

void AttachToken(grpc::ClientContext& context, std::string_view token) {
  if (!token.empty()) context.AddMetadata("authorization", BearerAuthorization(token));
}

}  // namespace vantage::auth
