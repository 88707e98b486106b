#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "vantage/auth/principal.hpp"
#include "vantage/auth/token.hpp"

namespace vantage::auth {

// Turns a presented token into the caller it names, or nullopt for a token it does not know (or that expired or was
// revoked). Implementations are safe to call from many threads at once.
class Authenticator {
 public:
  virtual ~Authenticator() = default;
  virtual std::optional<Principal> Authenticate(std::string_view token) const = 0;
};

// Tokens fixed at start-up (from a file or the environment), kept only as digests: a presented token is hashed and
// compared with every known digest, so neither the memory nor the timing tells a token's bytes.
class StaticTokens final : public Authenticator {
 public:
  void Add(const Principal& principal, const TokenDigest& digest);
  bool empty() const { return tokens_.empty(); }
  std::optional<Principal> Authenticate(std::string_view token) const override;

 private:
  std::vector<std::pair<Principal, TokenDigest>> tokens_;
};

// Asks each authenticator in turn (e.g. the start-up tokens, then the database's); the first that knows the token wins.
class FirstOf final : public Authenticator {
 public:
  explicit FirstOf(std::vector<const Authenticator*> authenticators) : authenticators_(std::move(authenticators)) {}
  std::optional<Principal> Authenticate(std::string_view token) const override;

 private:
  std::vector<const Authenticator*> authenticators_;
};

}  // namespace vantage::auth
