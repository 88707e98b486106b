#pragma once

#include <string>

#include "vantage/rpc/flags.hpp"
#include "vantage/v1/admin.grpc.pb.h"

namespace vantage {

// vantage-ctl token create|list|revoke, over the Admin API (the ctl's own token must be an admin's):
//   create --role robot|operator|admin [--robot-name N] [--expires-in-s S] [--label L] [--out FILE]
//          prints the new token's secret (or writes it to FILE, mode 0600) and its record on stderr
//   list   one JSON line per token (never a secret)
//   revoke --token-id ID
int TokenCommand(v1::Admin::Stub& admin, const std::string& token, const std::string& subcommand, const Flags& flags);

}  // namespace vantage
