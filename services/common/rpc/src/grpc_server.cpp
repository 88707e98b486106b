#include "vantage/rpc/grpc_server.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/impl/server_builder_option.h>
#include <spdlog/spdlog.h>

#include "vantage/rpc/pem_file.hpp"

namespace vantage {
namespace {

// Signal handlers can only touch a lock-free flag; the server loop polls it.
std::atomic<bool> stop_requested{false};
extern "C" void RequestStop(int) { stop_requested.store(true); }

// Reflection for this server only when enabled. Loading libgrpc++_reflection registers its plugin for every server
// the process builds (a static initializer calls InitProtoReflectionServerBuilderPlugin), so the option removes
// that plugin from the builder and adds one back only when asked.
class ReflectionOption final : public grpc::ServerBuilderOption {
 public:
  explicit ReflectionOption(bool enabled) : enabled_(enabled) {}
  void UpdateArguments(grpc::ChannelArguments*) override {}
  void UpdatePlugins(std::vector<std::unique_ptr<grpc::ServerBuilderPlugin>>* plugins) override {
    auto reflection = std::make_unique<grpc::reflection::ProtoServerReflectionPlugin>();
    const std::string name = reflection->name();
    std::erase_if(*plugins, [&](const std::unique_ptr<grpc::ServerBuilderPlugin>& plugin) {
      return plugin && plugin->name() == name;
    });
    if (enabled_) plugins->push_back(std::move(reflection));
  }

 private:
  bool enabled_;
};

std::shared_ptr<grpc::ServerCredentials> CredentialsOf(const ServerTlsSettings& tls) {
  if (tls.cert_file.empty() && tls.key_file.empty()) {
    if (!tls.client_ca_file.empty()) throw std::runtime_error("a TLS client CA needs a server certificate and key");
    return grpc::InsecureServerCredentials();
  }
  if (tls.cert_file.empty() || tls.key_file.empty()) {
    throw std::runtime_error("TLS needs both a certificate and its key (" +
                             std::string(tls.cert_file.empty() ? "certificate" : "key") + " missing)");
  }
  grpc::SslServerCredentialsOptions options(tls.client_ca_file.empty()
                                                ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                                : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
  options.pem_key_cert_pairs.push_back({ReadPemFile(tls.key_file), ReadPemFile(tls.cert_file)});
  if (!tls.client_ca_file.empty()) options.pem_root_certs = ReadPemFile(tls.client_ca_file);
  return grpc::SslServerCredentials(options);
}

}  // namespace

void RunGrpcServer(const GrpcServerSettings& settings, const std::vector<grpc::Service*>& services,
                   const std::function<void(int port)>& on_started) {
  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  builder.SetOption(std::make_unique<ReflectionOption>(settings.reflection));
  int port = 0;
  builder.AddListeningPort(settings.listen_address, CredentialsOf(settings.tls), &port);
  builder.SetMaxReceiveMessageSize(settings.max_message_bytes);
  builder.SetMaxSendMessageSize(settings.max_message_bytes);
  for (grpc::Service* service : services) builder.RegisterService(service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) throw std::runtime_error("cannot listen on " + settings.listen_address);
  server->GetHealthCheckService()->SetServingStatus(true);
  const char* transport = settings.tls.cert_file.empty()        ? "plaintext"
                          : settings.tls.client_ca_file.empty() ? "tls"
                                                                : "mutual_tls";
  spdlog::info("event=listening address={} port={} transport={} reflection={}", settings.listen_address, port,
               transport, settings.reflection);
  if (on_started) on_started(port);

  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  while (!stop_requested.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));

  spdlog::info("event=draining grace_s={}", settings.shutdown_grace_s);
  server->GetHealthCheckService()->SetServingStatus(false);
  server->Shutdown(std::chrono::system_clock::now() +
                   std::chrono::milliseconds(static_cast<long>(settings.shutdown_grace_s * 1000)));
  spdlog::info("event=stopped");
}

int ServeUntilStopped(const GrpcServerSettings& settings, const std::vector<grpc::Service*>& services) {
  try {
    RunGrpcServer(settings, services);
  } catch (const std::exception& error) {
    spdlog::error("event=fatal error=\"{}\"", error.what());
    return 1;
  }
  return 0;
}

std::shared_ptr<grpc::Channel> MakeChannel(const std::string& address, int max_message_bytes) {
  ChannelSettings settings;
  settings.address = address;
  settings.max_message_bytes = max_message_bytes;
  return MakeChannel(settings);
}

}  // namespace vantage
