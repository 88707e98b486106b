#include "vantage/rpc/security_flags.hpp"

#include <cstdlib>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "vantage/auth/service_token.hpp"

namespace vantage {
namespace {

constexpr char kNoServiceToken[] =
    "no service token: give --service-token-file (a file holding the token, mode 0600), VANTAGE_SERVICE_TOKEN, or "
    "on a server --service-token-sha256";

[[noreturn]] void ExitWithConfigError(const std::string& reason) {
  spdlog::critical("event=config_error reason=\"{}\"", reason);
  std::exit(2);
}

auth::ServiceTokenSources SourcesOf(const Flags& flags, bool accepting) {
  auth::ServiceTokenSources sources;
  sources.token_file = flags.Get("service-token-file");
  const char* from_environment = std::getenv(auth::kServiceTokenEnvironment);
  if (from_environment) sources.token_from_environment = from_environment;
  if (accepting) sources.token_sha256_hex = flags.Get("service-token-sha256");
  return sources;
}

}  // namespace

std::vector<FlagSpec> ServerTransportFlagSpecs() {
  return {
      {"tls-cert-file", "", "serve TLS with this certificate (PEM; with --tls-key-file); plaintext when empty",
       "VANTAGE_TLS_CERT_FILE"},
      {"tls-key-file", "", "the TLS certificate's private key (PEM)", "VANTAGE_TLS_KEY_FILE"},
      {"tls-client-ca-file", "", "require client certificates signed by this CA (PEM): mutual TLS",
       "VANTAGE_TLS_CLIENT_CA_FILE"},
      {"reflection", "false", "serve gRPC reflection (lists every method to any caller; for grpcurl and tests)",
       "VANTAGE_REFLECTION"},
  };
}

void ApplyServerTransportFlags(const Flags& flags, GrpcServerSettings& settings) {
  settings.tls.cert_file = flags.Get("tls-cert-file");
  settings.tls.key_file = flags.Get("tls-key-file");
  settings.tls.client_ca_file = flags.Get("tls-client-ca-file");
  settings.reflection = flags.GetBool("reflection");
}

std::vector<FlagSpec> ClientTransportFlagSpecs() {
  return {
      {"tls-ca-file", "", "reach the services over TLS, checking their certificates against this CA (PEM)",
       "VANTAGE_TLS_CA_FILE"},
      {"tls-client-cert-file", "", "the client certificate (PEM) for services that require mutual TLS",
       "VANTAGE_TLS_CLIENT_CERT_FILE"},
      {"tls-client-key-file", "", "the client certificate's private key (PEM)", "VANTAGE_TLS_CLIENT_KEY_FILE"},
      {"tls-server-name", "", "the name the services' certificates carry, when not the host of their addresses",
       "VANTAGE_TLS_SERVER_NAME"},
  };
}

void ApplyClientTransportFlags(const Flags& flags, ChannelSettings& settings) {
  settings.tls_ca_file = flags.Get("tls-ca-file");
  settings.tls_cert_file = flags.Get("tls-client-cert-file");
  settings.tls_key_file = flags.Get("tls-client-key-file");
  settings.tls_server_name = flags.Get("tls-server-name");
}

std::vector<FlagSpec> ServiceTokenFlagSpecs(bool accepting) {
  std::vector<FlagSpec> specs = {
      {"service-token-file", "",
       accepting ? "file holding the token the mission service presents (role service); or VANTAGE_SERVICE_TOKEN"
                 : "file holding the token to present to registration, nbv and thermal-model; or "
                   "VANTAGE_SERVICE_TOKEN",
       "VANTAGE_SERVICE_TOKEN_FILE"},
  };
  if (accepting) {
    specs.push_back({"service-token-sha256", "", "the service token's SHA-256 (64 hex digits) instead of the token",
                     "VANTAGE_SERVICE_TOKEN_SHA256"});
  }
  return specs;
}

auth::StaticTokens RequireServiceTokens(const Flags& flags) {
  auth::StaticTokens tokens;
  try {
    tokens = auth::ServiceTokensOf(SourcesOf(flags, true));
  } catch (const std::exception& error) {
    ExitWithConfigError(error.what());
  }
  if (tokens.empty()) ExitWithConfigError(kNoServiceToken);
  return tokens;
}

std::string RequireServiceToken(const Flags& flags) {
  std::string token;
  try {
    token = auth::ServiceTokenOf(SourcesOf(flags, false));
  } catch (const std::exception& error) {
    ExitWithConfigError(error.what());
  }
  if (token.empty()) ExitWithConfigError(kNoServiceToken);
  return token;
}

}  // namespace vantage
