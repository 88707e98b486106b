#include "vantage/auth/authorize.hpp"

#include <algorithm>

namespace vantage::auth {

Authorization Authorize(std::string_view authorization_header, const Authenticator& authenticator,
                        std::initializer_list<Role> allowed) {
  Authorization authorization;
  const std::optional<std::string_view> token = BearerTokenOf(authorization_header);
  if (!token) {
    authorization.refusal = Refusal::kUnauthenticated;
    authorization.message = authorization_header.empty()
                                ? "a bearer token is required (Authorization: Bearer <token>)"
                                : "the authorization is not a bearer token (Authorization: Bearer <token>)";
    return authorization;
  }
  std::optional<Principal> caller;
  try {
    caller = authenticator.Authenticate(*token);
  } catch (const std::exception& error) {
    authorization.refusal = Refusal::kUnavailable;
    authorization.message = std::string("the token cannot be checked now (") + error.what() + "); try again";
    return authorization;
  }
  if (!caller) {
    authorization.refusal = Refusal::kUnauthenticated;
    authorization.message = "the bearer token is not valid (unknown, expired or revoked)";
    return authorization;
  }
  if (std::find(allowed.begin(), allowed.end(), caller->role) == allowed.end()) {
    authorization.refusal = Refusal::kPermissionDenied;
    std::string roles;
    for (const Role role : allowed) roles += (roles.empty() ? "" : " or ") + std::string(NameOf(role));
    authorization.message =
        "this call needs a token of role " + roles + "; the token's role is " + std::string(NameOf(caller->role));
    return authorization;
  }
  authorization.caller = std::move(caller);
  return authorization;
}

}  // namespace vantage::auth
