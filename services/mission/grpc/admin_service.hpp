#pragma once

#include "mission/grpc/admin_operations.hpp"
#include "vantage/auth/authenticator.hpp"
#include "vantage/v1/admin.grpc.pb.h"

namespace vantage::mission {

// The admin gRPC API: every method needs an admin's token, then does what AdminOperations does.
class AdminService final : public v1::Admin::Service {
 public:
  AdminService(AdminOperations& operations, const auth::Authenticator& authenticator);

  grpc::Status CreateToken(grpc::ServerContext* context, const v1::CreateTokenRequest* request,
                           v1::CreateTokenResponse* response) override;
  grpc::Status ListTokens(grpc::ServerContext* context, const v1::ListTokensRequest* request,
                          v1::ListTokensResponse* response) override;
  grpc::Status RevokeToken(grpc::ServerContext* context, const v1::RevokeTokenRequest* request,
                           v1::Token* response) override;

 private:
  grpc::Status CheckAdmin(const grpc::ServerContext& context) const;

  AdminOperations& operations_;
  const auth::Authenticator& authenticator_;
};

}  // namespace vantage::mission
