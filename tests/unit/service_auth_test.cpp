// Every method of every service of the registration, nbv and thermal-model binaries refuses a call without the
// service token: the test asks each running binary (a process on loopback, reflection enabled) for its services and
// methods, checks the list against the compiled schema, and calls every method by name with an empty request, as
// someone who knows only the address would. Health stays anonymous (probes need it); reflection is absent unless
// enabled; a binary with no service token configured refuses to start.
//
// Each binary is a row of Binaries(): its path, the flags it needs to start, whether it needs a database (the mission
// service: a throwaway PostgreSQL, tests/support/database), the services it must list, and whether the service token
// is what its methods accept (the mission's take robot, operator and admin tokens: for it the test checks the
// refusals only).
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>
#include <gtest/gtest.h>

#include "support/database/test_database.hpp"
#include "support/reflection_client.hpp"
#include "support/service_process.hpp"
#include "vantage/auth/service_token.hpp"
#include "vantage/auth/token.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/admin.pb.h"
#include "vantage/v1/fleet.pb.h"
#include "vantage/v1/planner.pb.h"
#include "vantage/v1/registration.pb.h"
#include "vantage/v1/robot_gateway.pb.h"
#include "vantage/v1/thermal_model.pb.h"

namespace vantage {
namespace {

struct Binary {
  std::string name;
  std::string path;
  std::vector<std::string> arguments;  // what it needs to start besides --listen and the token
  // The schema's services it must serve (the compiled descriptors are the ground truth for their methods).
  std::vector<const google::protobuf::ServiceDescriptor*> services;
  bool accepts_service_token = true;
  bool needs_database = false;
};

std::vector<Binary> Binaries() {
  return {
      {"registration",
       VANTAGE_REGISTRATION_BINARY,
       {},
       {v1::RegisterScanRequest::descriptor()->file()->service(0)},
       true},
      {"nbv", VANTAGE_NBV_BINARY, {}, {v1::PlanRequest::descriptor()->file()->service(0)}, true},
      {"thermal_model", VANTAGE_THERMAL_MODEL_BINARY, {}, {v1::AddScanRequest::descriptor()->file()->service(0)}, true},
      {"mission",
       VANTAGE_MISSION_BINARY,
       {"--http-listen=127.0.0.1:0"},
       {v1::RegisterRobotRequest::descriptor()->file()->service(0),
        v1::CreateMissionRequest::descriptor()->file()->service(0),
        v1::CreateTokenRequest::descriptor()->file()->service(0)},
       false,
       true},
  };
}

// The row's flags, with the throwaway database's URL for a binary that needs one (made on first use only).
std::vector<std::string> ArgumentsOf(const Binary& binary) {
  std::vector<std::string> arguments = binary.arguments;
  if (binary.needs_database) arguments.push_back("--database-url=" + mission::testing::TestDatabaseUrl());
  return arguments;
}

bool Listed(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

bool IsOpenService(const std::string& path) {
  return path.rfind(std::string("/") + testing::kHealthService + "/", 0) == 0 ||
         path.rfind(std::string("/") + testing::kReflectionService + "/", 0) == 0;
}

class ServiceAuth : public ::testing::TestWithParam<Binary> {
 protected:
  testing::ServiceProcess Start(bool reflection) const {
    testing::ServiceProcessOptions options;
    options.arguments = ArgumentsOf(GetParam());
    if (reflection) options.arguments.push_back("--reflection");
    return testing::ServiceProcess(GetParam().path, options);
  }
};

TEST_P(ServiceAuth, EveryMethodRefusesAnonymousAndWrongTokens) {
  testing::ServiceProcess service = Start(true);
  const auto channel = MakeChannel(service.address());  // no token on it
  const testing::ReflectedServices reflected = testing::Reflect(channel);
  ASSERT_TRUE(reflected.status.ok()) << reflected.status.error_message();
  ASSERT_TRUE(Listed(reflected.services, testing::kHealthService));

  // Reflection lists exactly the schema's methods of each service the binary must serve.
  for (const google::protobuf::ServiceDescriptor* expected : GetParam().services) {
    ASSERT_TRUE(Listed(reflected.services, expected->full_name())) << expected->full_name();
    for (int i = 0; i < expected->method_count(); ++i) {
      EXPECT_TRUE(Listed(reflected.methods, "/" + expected->full_name() + "/" + expected->method(i)->name()))
          << expected->method(i)->full_name() << " not listed";
    }
  }

  int called = 0;
  const std::string wrong_token = auth::NewToken();
  for (const std::string& method : reflected.methods) {
    if (IsOpenService(method)) continue;
    ++called;
    const grpc::Status anonymous = testing::CallByName(channel, method, "");
    EXPECT_EQ(anonymous.error_code(), grpc::StatusCode::UNAUTHENTICATED) << method << ": " << anonymous.error_message();
    const grpc::Status wrong = testing::CallByName(channel, method, wrong_token);
    EXPECT_TRUE(wrong.error_code() == grpc::StatusCode::UNAUTHENTICATED ||
                wrong.error_code() == grpc::StatusCode::PERMISSION_DENIED)
        << method << ": " << wrong.error_code() << " " << wrong.error_message();
    // The service token gets past the check: the empty request then fails on its contents, not on who sent it.
    if (!GetParam().accepts_service_token) continue;
    const grpc::Status authorized = testing::CallByName(channel, method, service.service_token());
    EXPECT_NE(authorized.error_code(), grpc::StatusCode::UNAUTHENTICATED) << method;
    EXPECT_NE(authorized.error_code(), grpc::StatusCode::PERMISSION_DENIED) << method;
    EXPECT_NE(authorized.error_code(), grpc::StatusCode::UNIMPLEMENTED) << method;
  }
  int expected_methods = 0;
  for (const google::protobuf::ServiceDescriptor* expected : GetParam().services) {
    expected_methods += expected->method_count();
  }
  EXPECT_GE(called, expected_methods);
  EXPECT_GT(called, 0);
}

TEST_P(ServiceAuth, HealthAnswersAnonymously) {
  testing::ServiceProcess service = Start(false);
  std::string answer;
  const grpc::Status status = testing::CallByName(MakeChannel(service.address()),
                                                  std::string("/") + testing::kHealthService + "/Check", "", &answer);
  ASSERT_TRUE(status.ok()) << status.error_message();
  testing::reflection::HealthCheckResponse health;
  ASSERT_TRUE(health.ParseFromString(answer));
  EXPECT_EQ(health.status(), 1);  // SERVING
}

TEST_P(ServiceAuth, ReflectionIsAbsentUnlessEnabled) {
  testing::ServiceProcess service = Start(false);
  const testing::ReflectedServices reflected = testing::Reflect(MakeChannel(service.address()));
  EXPECT_EQ(reflected.status.error_code(), grpc::StatusCode::UNIMPLEMENTED) << reflected.status.error_message();
  EXPECT_TRUE(reflected.services.empty());
}

// The binary run to its end with `arguments` and an environment without any service token; its exit status.
int ExitStatusWithoutToken(const std::string& path, std::vector<std::string> arguments,
                           const std::vector<std::string>& extra_environment = {}) {
  std::vector<std::string> environment;
  for (char** entry = environ; *entry; ++entry) {
    if (std::string(*entry).rfind("VANTAGE_SERVICE_TOKEN", 0) != 0) environment.emplace_back(*entry);
  }
  environment.insert(environment.end(), extra_environment.begin(), extra_environment.end());
  arguments.insert(arguments.begin(), path);
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (std::string& entry : environment) envp.push_back(entry.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, path.c_str(), nullptr, nullptr, argv.data(), envp.data()) != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_P(ServiceAuth, RefusesToStartWithoutAServiceToken) {
  std::vector<std::string> arguments = ArgumentsOf(GetParam());
  arguments.push_back("--listen=127.0.0.1:" + std::to_string(testing::FreePort()));
  EXPECT_EQ(ExitStatusWithoutToken(GetParam().path, arguments), 2);
  // A token file that does not exist, or a digest that is not one, is refused the same way.
  std::vector<std::string> missing_file = arguments;
  missing_file.push_back("--service-token-file=/nonexistent/vantage-token");
  EXPECT_EQ(ExitStatusWithoutToken(GetParam().path, missing_file), 2);
  std::vector<std::string> bad_digest = arguments;
  bad_digest.push_back("--service-token-sha256=abc");
  EXPECT_EQ(ExitStatusWithoutToken(GetParam().path, bad_digest), 2);
}

// The token may come from the environment, or the server may know only its SHA-256.
TEST_P(ServiceAuth, AcceptsTheTokenFromTheEnvironmentOrItsDigest) {
  if (!GetParam().accepts_service_token) GTEST_SKIP() << GetParam().name << " does not serve the service role";
  const std::string method =
      "/" + GetParam().services.front()->full_name() + "/" + GetParam().services.front()->method(0)->name();
  const std::string by_digest = auth::NewToken();
  const std::string by_environment = auth::NewToken();
  testing::ServiceProcessOptions options;
  options.arguments = ArgumentsOf(GetParam());
  options.arguments.push_back("--service-token-sha256=" + auth::HexOf(auth::DigestOf(by_digest)));
  options.environment.push_back(std::string(auth::kServiceTokenEnvironment) + "=" + by_environment);
  options.service_token = false;
  testing::ServiceProcess service(GetParam().path, options);
  const auto channel = MakeChannel(service.address());
  for (const std::string& token : {by_digest, by_environment}) {
    const grpc::Status status = testing::CallByName(channel, method, token);
    EXPECT_NE(status.error_code(), grpc::StatusCode::UNAUTHENTICATED) << status.error_message();
  }
  EXPECT_EQ(testing::CallByName(channel, method, auth::NewToken()).error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

INSTANTIATE_TEST_SUITE_P(Binaries, ServiceAuth, ::testing::ValuesIn(Binaries()),
                         [](const ::testing::TestParamInfo<Binary>& info) { return info.param.name; });

}  // namespace
}  // namespace vantage
