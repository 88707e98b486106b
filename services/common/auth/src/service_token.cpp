#include "vantage/auth/service_token.hpp"

#include <stdexcept>

#include "vantage/auth/secret.hpp"

namespace vantage::auth {

std::string ServiceTokenOf(const ServiceTokenSources& sources) {
  if (!sources.token_file.empty()) return ReadSecretFile(sources.token_file);
  return sources.token_from_environment;
}

StaticTokens ServiceTokensOf(const ServiceTokenSources& sources) {
  const Principal service{.role = Role::kService, .robot_id = "", .token_id = "service"};
  StaticTokens tokens;
  const std::string token = ServiceTokenOf(sources);
  if (!token.empty()) tokens.Add(service, DigestOf(token));
  if (!sources.token_sha256_hex.empty()) {
    const std::optional<TokenDigest> digest = DigestFromHex(sources.token_sha256_hex);
    if (!digest) throw std::runtime_error("--service-token-sha256 must be 64 hex digits (the token's SHA-256)");
    tokens.Add(service, *digest);
  }
  return tokens;
}

}  // namespace vantage::auth
