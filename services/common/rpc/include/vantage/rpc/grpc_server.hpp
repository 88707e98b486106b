#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

namespace vantage {

struct GrpcServerSettings {
  std::string listen_address = "127.0.0.1:0";
  int max_message_bytes = 64 * 1024 * 1024;
  double shutdown_grace_s = 5.0;
};

// Builds and runs a gRPC server with grpc.health.v1 and reflection on, for the given services, until SIGINT or
// SIGTERM; on a signal it flips health to NOT_SERVING, drains for the grace period and returns.
// `on_started` receives the bound port (useful with port 0).
void RunGrpcServer(const GrpcServerSettings& settings, const std::vector<grpc::Service*>& services,
                   const std::function<void(int port)>& on_started = {});

// RunGrpcServer as a service's main() ends with it: a server that cannot start is logged (event=fatal) and gives
// exit code 1; a drained one 0.
int ServeUntilStopped(const GrpcServerSettings& settings, const std::vector<grpc::Service*>& services);

// Channel arguments every Vantage client uses: large messages, keepalive, reconnect backoff.
std::shared_ptr<grpc::Channel> MakeChannel(const std::string& address, int max_message_bytes = 64 * 1024 * 1024);

}  // namespace vantage
