#pragma once

#include "mission/grpc/admin_operations.hpp"
#include "mission/http/router.hpp"

namespace vantage::mission::http {

// The admin API over REST, the same operations as the Admin gRPC service (HttpGateway lets only admins in):
//   POST   /v1/tokens        {"role", "robot_name", "expires_in_s", "label"}  201 {"token": {...}, "secret"}
//   GET    /v1/tokens        {"tokens": [...]} (never a secret or a digest)
//   DELETE /v1/tokens/{id}   the revoked token
void AddAdminRoutes(Router& router, AdminOperations& admin);

}  // namespace vantage::mission::http
