#pragma once

#include <string>

#include "vantage/auth/authenticator.hpp"

namespace vantage::auth {

// The environment variable that may carry the service token itself (a file is the other way; the command line never
// is, since `ps` shows it to every user of the machine).
inline constexpr char kServiceTokenEnvironment[] = "VANTAGE_SERVICE_TOKEN";

// Where the token of the `service` role is configured: the mission service presents it to registration, nbv and
// thermal-model, which accept it.
struct ServiceTokenSources {
  std::string token_file;              // --service-token-file: the token, alone in a file
  std::string token_from_environment;  // VANTAGE_SERVICE_TOKEN's value
  std::string token_sha256_hex;        // --service-token-sha256: a server may know only the token's digest
};

// The token a client presents: the file's, else the environment's; empty when neither is configured. Throws
// std::runtime_error when the file cannot be read.
std::string ServiceTokenOf(const ServiceTokenSources& sources);

// What a server accepts: every configured form of the token, each as the `service` principal; empty when none is
// configured. Throws std::runtime_error for an unreadable file or a digest that is not 64 hex digits.
StaticTokens ServiceTokensOf(const ServiceTokenSources& sources);

}  // namespace vantage::auth
