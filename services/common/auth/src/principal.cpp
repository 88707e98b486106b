#include "vantage/auth/principal.hpp"

#include <array>
#include <utility>

namespace vantage::auth {
namespace {

constexpr std::array<std::pair<Role, std::string_view>, 4> kNames = {{
    {Role::kRobot, "robot"},
    {Role::kOperator, "operator"},
    {Role::kAdmin, "admin"},
    {Role::kService, "service"},
}};

}  // namespace

std::string_view NameOf(Role role) {
  for (const auto& [known, name] : kNames) {
    if (known == role) return name;
  }
  return "unknown";
}

std::optional<Role> RoleFromName(std::string_view name) {
  for (const auto& [role, known] : kNames) {
    if (known == name) return role;
  }
  return std::nullopt;
}

}  // namespace vantage::auth
