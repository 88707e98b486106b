// The service token's configuration: from a file or the environment for the client, and on a server also as a digest;
// each form accepted as the `service` role, anything else refused, and a broken configuration an error, not an open
// server.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "vantage/auth/service_token.hpp"
#include "vantage/auth/token.hpp"

namespace vantage::auth {
namespace {

class ServiceToken : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = std::filesystem::temp_directory_path() / ("vantage-service-token-test-" + std::to_string(::getpid()) + "-" +
                                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove(file_); }
  void Write(const std::string& content) const { std::ofstream(file_, std::ios::trunc) << content; }

  std::filesystem::path file_;
};

TEST_F(ServiceToken, TheFileWinsOverTheEnvironment) {
  Write("from-file\n");
  ServiceTokenSources sources;
  sources.token_from_environment = "from-environment";
  EXPECT_EQ(ServiceTokenOf(sources), "from-environment");
  sources.token_file = file_.string();
  EXPECT_EQ(ServiceTokenOf(sources), "from-file");  // the trailing newline an editor adds is not part of it
  EXPECT_EQ(ServiceTokenOf(ServiceTokenSources{}), "");
}

TEST_F(ServiceToken, AServerAcceptsEachConfiguredFormAsTheServiceRole) {
  const std::string token = NewToken();
  const std::string by_digest = NewToken();
  Write(token);
  ServiceTokenSources sources;
  sources.token_file = file_.string();
  sources.token_sha256_hex = HexOf(DigestOf(by_digest));
  const StaticTokens tokens = ServiceTokensOf(sources);
  for (const std::string& accepted : {token, by_digest}) {
    const std::optional<Principal> caller = tokens.Authenticate(accepted);
    ASSERT_TRUE(caller);
    EXPECT_EQ(caller->role, Role::kService);
  }
  EXPECT_FALSE(tokens.Authenticate(NewToken()));
  EXPECT_FALSE(tokens.Authenticate(""));
  EXPECT_TRUE(ServiceTokensOf(ServiceTokenSources{}).empty());
}

TEST_F(ServiceToken, ABrokenConfigurationIsAnError) {
  ServiceTokenSources missing_file;
  missing_file.token_file = (file_.string() + ".absent");
  EXPECT_THROW(ServiceTokensOf(missing_file), std::runtime_error);
  EXPECT_THROW(ServiceTokenOf(missing_file), std::runtime_error);
  Write("\n");
  ServiceTokenSources empty_file;
  empty_file.token_file = file_.string();
  EXPECT_THROW(ServiceTokensOf(empty_file), std::runtime_error);
  ServiceTokenSources bad_digest;
  bad_digest.token_sha256_hex = "not-a-digest";
  EXPECT_THROW(ServiceTokensOf(bad_digest), std::runtime_error);
}

}  // namespace
}  // namespace vantage::auth
