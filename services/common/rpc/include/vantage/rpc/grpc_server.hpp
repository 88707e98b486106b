#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "vantage/rpc/channel.hpp"

namespace vantage {

// A server's TLS: on when a certificate and its key are given (PEM files); with a client CA, clients must present a
// certificate it signed (mutual TLS). All empty: plaintext, the loopback default.
struct ServerTlsSettings {
  std::string cert_file;
  std::string key_file;
  std::string client_ca_file;
};

struct GrpcServerSettings {
  std::string listen_address = "127.0.0.1:0";
  int max_message_bytes = 64 * 1024 * 1024;
  double shutdown_grace_s = 5.0;
  // Server reflection lists every service and method to anyone who asks: off unless a deployment (the demo, a test)
  // wants tools such as grpcurl to see the schema.
  bool reflection = false;
  ServerTlsSettings tls;
};

// Builds and runs a gRPC server with grpc.health.v1 (and reflection when enabled), for the given services, until
// SIGINT or SIGTERM; on a signal it flips health to NOT_SERVING, drains for the grace period and returns.
// `on_started` receives the bound port (useful with port 0). Throws std::runtime_error when it cannot listen or
// a TLS setting is incomplete or unreadable.
void RunGrpcServer(const GrpcServerSettings& settings, const std::vector<grpc::Service*>& services,
                   const std::function<void(int port)>& on_started = {});

// RunGrpcServer as a service's main() ends with it: a server that cannot start is logged (event=fatal) and gives
// exit code 1; a drained one 0.
int ServeUntilStopped(const GrpcServerSettings& settings, const std::vector<grpc::Service*>& services);

// A plaintext channel with no token (MakeChannel(ChannelSettings) says more).
std::shared_ptr<grpc::Channel> MakeChannel(const std::string& address, int max_message_bytes = 64 * 1024 * 1024);

}  // namespace vantage
