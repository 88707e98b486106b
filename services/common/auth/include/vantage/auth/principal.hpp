#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vantage::auth {

// What a token may do (DESIGN §7): a robot its own scans, tasks and heartbeats; an operator missions and results;
// an admin robots and tokens; the service role is the mission service calling registration, nbv and thermal-model.
enum class Role { kRobot, kOperator, kAdmin, kService };

std::string_view NameOf(Role role);  // "robot", "operator", "admin", "service"
std::optional<Role> RoleFromName(std::string_view name);

// Who a valid token says the caller is.
struct Principal {
  Role role = Role::kOperator;
  std::string robot_id;  // a robot token's robot; empty for the other roles
  std::string token_id;  // names the token in logs and the admin API without revealing it
};

}  // namespace vantage::auth
