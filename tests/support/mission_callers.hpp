#pragma once

#include <string>

#include <gtest/gtest.h>

#include "mission/grpc/admin_operations.hpp"
#include "mission/grpc/stored_tokens.hpp"
#include "vantage/auth/authenticator.hpp"

namespace vantage::mission::testing {

// The callers of a mission-service test, checked as vantage-mission checks them: an admin and an operator token given
// at start-up, then the database's tokens (robot tokens made through the admin operations, as `vantage-ctl token
// create` makes them).
struct MissionCallers {
  explicit MissionCallers(Store& store) : stored(store), admin(store), authenticator({&startup, &stored}) {
    startup.Add({.role = auth::Role::kAdmin, .robot_id = "", .token_id = "test-admin"}, auth::DigestOf(admin_token));
    startup.Add({.role = auth::Role::kOperator, .robot_id = "", .token_id = "test-operator"},
                auth::DigestOf(operator_token));
  }

  // A new token of `role` made by the admin operations (a robot token's robot registered if new); its record in
  // `record`.
  std::string NewToken(const std::string& role, const std::string& robot_name = "", v1::Token* record = nullptr) {
    v1::CreateTokenRequest request;
    request.set_role(role);
    request.set_robot_name(robot_name);
    request.set_label("test");
    v1::CreateTokenResponse response;
    const grpc::Status status = admin.CreateToken(request, response);
    EXPECT_TRUE(status.ok()) << status.error_message();
    if (record != nullptr) *record = response.token();
    return response.secret();
  }

  const std::string admin_token = auth::NewToken();
  const std::string operator_token = auth::NewToken();
  auth::StaticTokens startup;
  StoredTokens stored;
  AdminOperations admin;
  auth::FirstOf authenticator;
};

}  // namespace vantage::mission::testing
