#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "vantage/auth/authenticator.hpp"

namespace vantage::auth {

// kUnavailable: the token could not be checked now (its store is down); the caller should retry, not give up.
enum class Refusal { kNone, kUnauthenticated, kPermissionDenied, kUnavailable };

// The outcome of checking a call: its caller, or why it is refused and a message that says what to do.
struct Authorization {
  std::optional<Principal> caller;
  Refusal refusal = Refusal::kNone;
  std::string message;

  explicit operator bool() const { return caller.has_value(); }
};

// Checks an `Authorization` header's bearer token and that its role is one of `allowed`. Shared by the gRPC and the
// REST side so both refuse the same calls with the same words.
Authorization Authorize(std::string_view authorization_header, const Authenticator& authenticator,
                        std::initializer_list<Role> allowed);

}  // namespace vantage::auth
