#pragma once

#include <string>
#include <vector>

#include "vantage/auth/authenticator.hpp"
#include "vantage/rpc/channel.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"

namespace vantage {

// The flags of who may call a server and how it is reached, the same on every Vantage service:
//   server transport  --tls-cert-file --tls-key-file --tls-client-ca-file --reflection
//   client transport  --tls-ca-file --tls-client-cert-file --tls-client-key-file --tls-server-name
//   service token     --service-token-file (or VANTAGE_SERVICE_TOKEN), and on a server --service-token-sha256
// Secrets come from files or the environment only: no flag takes a token itself, since `ps` shows command lines.
std::vector<FlagSpec> ServerTransportFlagSpecs();
void ApplyServerTransportFlags(const Flags& flags, GrpcServerSettings& settings);

std::vector<FlagSpec> ClientTransportFlagSpecs();
void ApplyClientTransportFlags(const Flags& flags, ChannelSettings& settings);

// `accepting`: a server's flags (it may be given only the token's digest); else a client's.
std::vector<FlagSpec> ServiceTokenFlagSpecs(bool accepting);

// A server's `service` tokens. With none configured the server would be open to anyone, so this logs why
// (event=config_error) and exits 2 instead, as it does for an unreadable file or a malformed digest.
auth::StaticTokens RequireServiceTokens(const Flags& flags);
// The token a client presents to the services, or the same exit when none is configured.
std::string RequireServiceToken(const Flags& flags);

}  // namespace vantage
