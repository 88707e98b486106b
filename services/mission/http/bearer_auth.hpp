#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vantage::mission::http {

using TokenDigest = std::array<unsigned char, 32>;  // SHA-256

TokenDigest DigestOf(std::string_view token);
// Parses 64 hex digits (a digest given in configuration instead of the token itself); nullopt if malformed.
std::optional<TokenDigest> DigestFromHex(std::string_view hex);
std::string HexOf(const TokenDigest& digest);

enum class Role { kRobot, kOperator, kAdmin };

// Bearer tokens (DESIGN §7), kept only as SHA-256 digests: the plain token is hashed when configured and dropped,
// and a presented token is hashed and compared with every known digest in constant time, so neither the memory
// nor the timing tells a token's bytes.
class BearerAuth {
 public:
  void Add(Role role, const TokenDigest& digest);
  bool empty() const { return tokens_.empty(); }
  // The role of the token in an `Authorization: Bearer <token>` header, or nullopt (absent, malformed, unknown).
  std::optional<Role> RoleOf(std::string_view authorization_header) const;

 private:
  std::vector<std::pair<Role, TokenDigest>> tokens_;
};

}  // namespace vantage::mission::http
