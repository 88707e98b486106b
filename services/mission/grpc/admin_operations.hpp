#pragma once

#include <grpcpp/grpcpp.h>

#include "mission/store/store.hpp"
#include "vantage/v1/admin.pb.h"

namespace vantage::mission {

// What the admin API does: tokens made, listed and revoked. One implementation for the Admin gRPC service
// (admin_service.hpp) and REST's /v1/tokens, each of which checks for an admin first.
class AdminOperations {
 public:
  explicit AdminOperations(Store& store);

  // A fresh random token (auth::NewToken); only its digest is stored, the secret is in the response alone.
  grpc::Status CreateToken(const v1::CreateTokenRequest& request, v1::CreateTokenResponse& response);
  grpc::Status ListTokens(const v1::ListTokensRequest& request, v1::ListTokensResponse& response);
  grpc::Status RevokeToken(const v1::RevokeTokenRequest& request, v1::Token& response);

 private:
  Store& store_;
};

}  // namespace vantage::mission
