// TLS on a service binary: a throwaway CA and certificates made with the openssl command line in a temporary folder,
// the thermal-model service started with them (a process on loopback), and clients that do and do not trust the CA.
// A client with the CA connects and, with the service token, is served; a plaintext client and a TLS client that
// trusts another CA cannot connect. With a client CA (mutual TLS) a client must also present a certificate it signed.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/service_process.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/thermal_model.grpc.pb.h"

namespace vantage {
namespace {

namespace fs = std::filesystem;

// A CA and a certificate it signs for 127.0.0.1 (the address clients dial), and one for a client, in `folder`.
class TestCa {
 public:
  TestCa(const fs::path& folder, const std::string& name) : folder_(folder / name) {
    fs::create_directories(folder_);
    Run("openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -keyout ca.key -out ca.pem "
        "-days 1 -subj '/CN=" +
        name + " test CA'");
    Sign("server", "subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth");
    Sign("client", "extendedKeyUsage=clientAuth");
  }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }

 private:
  void Run(const std::string& command) const {
    const std::string line = "cd '" + folder_.string() + "' && " + command + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(line.c_str()), 0) << line;
  }
  void Sign(const std::string& who, const std::string& extensions) const {
    std::ofstream(folder_ / (who + ".ext")) << extensions << "\n";
    Run("openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -keyout " + who + ".key -out " + who +
        ".csr -subj '/CN=" + who + "'");
    Run("openssl x509 -req -in " + who + ".csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 1 -out " + who +
        ".pem -extfile " + who + ".ext");
  }

  fs::path folder_;
};

class ServiceTls : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("vantage-tls-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    ca_ = std::make_unique<TestCa>(folder_, "vantage");
    other_ca_ = std::make_unique<TestCa>(folder_, "other");
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::unique_ptr<testing::ServiceProcess> StartService(bool mutual) const {
    testing::ServiceProcessOptions options;
    options.arguments = {"--tls-cert-file=" + ca_->File("server.pem"), "--tls-key-file=" + ca_->File("server.key")};
    if (mutual) options.arguments.push_back("--tls-client-ca-file=" + ca_->File("ca.pem"));
    return std::make_unique<testing::ServiceProcess>(VANTAGE_THERMAL_MODEL_BINARY, options);
  }

  // GetPlanes of an unknown mission: OK (and no planes) for a client that reaches the service with the token.
  static grpc::Status GetPlanes(const ChannelSettings& settings) {
    auto stub = v1::ThermalModel::NewStub(MakeChannel(settings));
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    v1::GetPlanesRequest request;
    request.set_mission_id("m1");
    v1::PlaneModel model;
    return stub->GetPlanes(&context, request, &model);
  }

  fs::path folder_;
  std::unique_ptr<TestCa> ca_;
  std::unique_ptr<TestCa> other_ca_;
};

TEST_F(ServiceTls, OnlyAClientThatTrustsTheCaConnects) {
  const auto service = StartService(false);
  ChannelSettings trusted = service->channel_settings();
  trusted.tls_ca_file = ca_->File("ca.pem");
  const grpc::Status served = GetPlanes(trusted);
  EXPECT_TRUE(served.ok()) << served.error_code() << " " << served.error_message();

  const grpc::Status plaintext = GetPlanes(service->channel_settings());
  EXPECT_EQ(plaintext.error_code(), grpc::StatusCode::UNAVAILABLE) << plaintext.error_message();

  ChannelSettings other = service->channel_settings();
  other.tls_ca_file = other_ca_->File("ca.pem");
  const grpc::Status untrusted = GetPlanes(other);
  EXPECT_EQ(untrusted.error_code(), grpc::StatusCode::UNAVAILABLE) << untrusted.error_message();

  // TLS does not stand in for the token.
  ChannelSettings anonymous = trusted;
  anonymous.bearer_token.clear();
  EXPECT_EQ(GetPlanes(anonymous).error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

TEST_F(ServiceTls, MutualTlsNeedsAClientCertificateFromTheCa) {
  const auto service = StartService(true);
  ChannelSettings without_certificate = service->channel_settings();
  without_certificate.tls_ca_file = ca_->File("ca.pem");
  EXPECT_EQ(GetPlanes(without_certificate).error_code(), grpc::StatusCode::UNAVAILABLE);

  ChannelSettings foreign_certificate = without_certificate;
  foreign_certificate.tls_cert_file = other_ca_->File("client.pem");
  foreign_certificate.tls_key_file = other_ca_->File("client.key");
  EXPECT_EQ(GetPlanes(foreign_certificate).error_code(), grpc::StatusCode::UNAVAILABLE);

  ChannelSettings with_certificate = without_certificate;
  with_certificate.tls_cert_file = ca_->File("client.pem");
  with_certificate.tls_key_file = ca_->File("client.key");
  const grpc::Status served = GetPlanes(with_certificate);
  EXPECT_TRUE(served.ok()) << served.error_code() << " " << served.error_message();
}

TEST_F(ServiceTls, IncompleteSettingsAreRefusedBeforeAnyConnection) {
  // A certificate without its key: the service exits at start (1, event=fatal naming what is missing).
  const std::string command = std::string(VANTAGE_THERMAL_MODEL_BINARY) +
                              " --listen=127.0.0.1:" + std::to_string(testing::FreePort()) +
                              " --service-token-sha256=" + std::string(64, 'a') +
                              " --tls-cert-file=" + ca_->File("server.pem") + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
  // The client side: a missing CA file throws rather than falling back to plaintext.
  ChannelSettings missing;
  missing.address = "127.0.0.1:1";
  missing.tls_ca_file = (folder_ / "no-such-ca.pem").string();
  EXPECT_THROW(MakeChannel(missing), std::runtime_error);
  ChannelSettings half;
  half.address = "127.0.0.1:1";
  half.tls_ca_file = ca_->File("ca.pem");
  half.tls_cert_file = ca_->File("client.pem");
  EXPECT_THROW(MakeChannel(half), std::runtime_error);
}

}  // namespace
}  // namespace vantage
