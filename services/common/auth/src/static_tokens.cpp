#include "vantage/auth/authenticator.hpp"

namespace vantage::auth {

void StaticTokens::Add(const Principal& principal, const TokenDigest& digest) {
  tokens_.emplace_back(principal, digest);
}

std::optional<Principal> StaticTokens::Authenticate(std::string_view token) const {
  const TokenDigest presented = DigestOf(token);
  // Every digest is compared, matched or not, so the time taken does not say which (or whether one) matched.
  std::optional<Principal> caller;
  for (const auto& [principal, digest] : tokens_) {
    if (SameDigest(presented, digest)) caller = principal;
  }
  return caller;
}

std::optional<Principal> FirstOf::Authenticate(std::string_view token) const {
  for (const Authenticator* authenticator : authenticators_) {
    if (std::optional<Principal> caller = authenticator->Authenticate(token)) return caller;
  }
  return std::nullopt;
}

}  // namespace vantage::auth
