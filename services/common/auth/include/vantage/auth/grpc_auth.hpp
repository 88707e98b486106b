#pragma once

#include <initializer_list>
#include <string_view>

#include <grpcpp/grpcpp.h>

#include "vantage/auth/authorize.hpp"

namespace vantage::auth {

// Authorize for a gRPC call, from its `authorization` metadata. Every method of every Vantage service but health
// starts with it:
//   const auth::Authorization authorization = auth::AuthorizeCall(*context, authenticator_, {auth::Role::kService});
//   if (!authorization) return auth::StatusOf(authorization);
Authorization AuthorizeCall(const grpc::ServerContext& context, const Authenticator& authenticator,
                            std::initializer_list<Role> allowed);

// UNAUTHENTICATED or PERMISSION_DENIED with the refusal's message; OK for an authorized call.
grpc::Status StatusOf(const Authorization& authorization);

// Adds `authorization: Bearer <token>` to a client call (nothing for an empty token).
void AttachToken(grpc::ClientContext& context, std::string_view token);

}  // namespace vantage::auth
