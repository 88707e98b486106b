#include "vantage/rpc/channel.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

#include <grpcpp/support/client_interceptor.h>

#include "vantage/auth/token.hpp"
#include "vantage/rpc/pem_file.hpp"

namespace vantage {
namespace {

namespace experimental = grpc::experimental;

// Adds the channel's `authorization` header to each call's initial metadata.
class BearerTokenInterceptor final : public experimental::Interceptor {
 public:
  explicit BearerTokenInterceptor(std::string authorization) : authorization_(std::move(authorization)) {}

  void Intercept(experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(experimental::InterceptionHookPoints::PRE_SEND_INITIAL_METADATA)) {
      methods->GetSendInitialMetadata()->emplace("authorization", authorization_);
    }
    methods->Proceed();
  }

 private:
  const std::string authorization_;
};

class BearerTokenInterceptorFactory final : public experimental::ClientInterceptorFactoryInterface {
 public:
  explicit BearerTokenInterceptorFactory(std::string_view token) : authorization_(auth::BearerAuthorization(token)) {}

  experimental::Interceptor* CreateClientInterceptor(experimental::ClientRpcInfo*) override {
    return new BearerTokenInterceptor(authorization_);
  }

 private:
  std::string authorization_;
};

std::shared_ptr<grpc::ChannelCredentials> CredentialsOf(const ChannelSettings& settings) {
  if (settings.tls_cert_file.empty() != settings.tls_key_file.empty()) {
    throw std::runtime_error(std::string("a TLS client certificate needs its key and a key its certificate (") +
                             (settings.tls_cert_file.empty() ? "certificate" : "key") + " missing)");
  }
  if (settings.tls_ca_file.empty()) {
    if (!settings.tls_cert_file.empty()) {
      throw std::runtime_error("a TLS client certificate is given but no CA to check the server with");
    }
    return grpc::InsecureChannelCredentials();
  }
  grpc::SslCredentialsOptions options;
  options.pem_root_certs = ReadPemFile(settings.tls_ca_file);
  if (!settings.tls_cert_file.empty()) {
    options.pem_cert_chain = ReadPemFile(settings.tls_cert_file);
    options.pem_private_key = ReadPemFile(settings.tls_key_file);
  }
  return grpc::SslCredentials(options);
}

}  // namespace

std::shared_ptr<grpc::Channel> MakeChannel(const ChannelSettings& settings) {
  grpc::ChannelArguments arguments;
  arguments.SetMaxReceiveMessageSize(settings.max_message_bytes);
  arguments.SetMaxSendMessageSize(settings.max_message_bytes);
  arguments.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 20000);
  arguments.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 1000);
  arguments.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, 100);
  if (!settings.tls_server_name.empty()) arguments.SetSslTargetNameOverride(settings.tls_server_name);
  const std::shared_ptr<grpc::ChannelCredentials> credentials = CredentialsOf(settings);
  if (settings.bearer_token.empty()) return grpc::CreateCustomChannel(settings.address, credentials, arguments);
  std::vector<std::unique_ptr<experimental::ClientInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(std::make_unique<BearerTokenInterceptorFactory>(settings.bearer_token));
  return experimental::CreateCustomChannelWithInterceptors(settings.address, credentials, arguments,
                                                           std::move(interceptors));
}

}  // namespace vantage
