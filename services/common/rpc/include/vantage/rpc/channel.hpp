#pragma once

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

namespace vantage {

// How a client reaches one Vantage service. The identity and the transport belong to the channel, not to each call:
// every call made on it carries the bearer token, so no call site can forget it.
struct ChannelSettings {
  std::string address;
  int max_message_bytes = 64 * 1024 * 1024;
  std::string bearer_token;  // sent as `authorization: Bearer <token>` with every call; empty: none
  // TLS when a CA is given (the server's certificate must chain to it and name the address's host); plaintext,
  // the loopback default, when empty.
  std::string tls_ca_file;
  std::string tls_cert_file;  // the client's certificate and key, for a server that requires mutual TLS
  std::string tls_key_file;
  // The name the server's certificate must carry, when it is not the address's host (a certificate for a DNS name
  // dialled by IP address); empty: the host, a DNS name or an IP address.
  std::string tls_server_name;
};

// Channel arguments every Vantage client uses: large messages, keepalive, reconnect backoff. Throws
// std::runtime_error for an unreadable TLS file or a certificate without its key (or a key without its certificate).
std::shared_ptr<grpc::Channel> MakeChannel(const ChannelSettings& settings);

}  // namespace vantage
