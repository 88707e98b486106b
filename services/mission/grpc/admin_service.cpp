#include "mission/grpc/admin_service.hpp"

#include "vantage/auth/grpc_auth.hpp"

namespace vantage::mission {

AdminService::AdminService(AdminOperations& operations, const auth::Authenticator& authenticator)
    : operations_(operations), authenticator_(authenticator) {}

grpc::Status AdminService::CheckAdmin(const grpc::ServerContext& context) const {
  return auth::StatusOf(auth::AuthorizeCall(context, authenticator_, {auth::Role::kAdmin}));
}

grpc::Status AdminService::CreateToken(grpc::ServerContext* context, const v1::CreateTokenRequest* request,
                                       v1::CreateTokenResponse* response) {
  if (grpc::Status refused = CheckAdmin(*context); !refused.ok()) return refused;
  return operations_.CreateToken(*request, *response);
}

grpc::Status AdminService::ListTokens(grpc::ServerContext* context, const v1::ListTokensRequest* request,
                                      v1::ListTokensResponse* response) {
  if (grpc::Status refused = CheckAdmin(*context); !refused.ok()) return refused;
  return operations_.ListTokens(*request, *response);
}

grpc::Status AdminService::RevokeToken(grpc::ServerContext* context, const v1::RevokeTokenRequest* request,
                                       v1::Token* response) {
  if (grpc::Status refused = CheckAdmin(*context); !refused.ok()) return refused;
  return operations_.RevokeToken(*request, *response);
}

}  // namespace vantage::mission
