// The check every call makes: no token or an unknown one is UNAUTHENTICATED, a known token of a role the call does not
// allow is PERMISSION_DENIED, and the caller comes from the token; secrets are read from files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "vantage/auth/authorize.hpp"
#include "vantage/auth/secret.hpp"

namespace vantage::auth {
namespace {

StaticTokens Tokens() {
  StaticTokens tokens;
  tokens.Add({.role = Role::kOperator, .robot_id = "", .token_id = "op"}, DigestOf("op-token"));
  tokens.Add({.role = Role::kRobot, .robot_id = "r-7", .token_id = "rb"}, DigestOf("robot-token"));
  return tokens;
}

TEST(Authorize, RefusesMissingUnknownAndWrongRoleTokens) {
  const StaticTokens tokens = Tokens();
  const Authorization none = Authorize("", tokens, {Role::kOperator});
  EXPECT_FALSE(none);
  EXPECT_EQ(none.refusal, Refusal::kUnauthenticated);
  EXPECT_NE(none.message.find("bearer token is required"), std::string::npos);

  const Authorization basic = Authorize("Basic b3A6dG9rZW4=", tokens, {Role::kOperator});
  EXPECT_EQ(basic.refusal, Refusal::kUnauthenticated);

  const Authorization unknown = Authorize("Bearer op-tokeN", tokens, {Role::kOperator});
  EXPECT_EQ(unknown.refusal, Refusal::kUnauthenticated);
  EXPECT_NE(unknown.message.find("not valid"), std::string::npos);

  const Authorization robot = Authorize("Bearer robot-token", tokens, {Role::kOperator, Role::kAdmin});
  EXPECT_FALSE(robot);
  EXPECT_EQ(robot.refusal, Refusal::kPermissionDenied);
  EXPECT_NE(robot.message.find("operator or admin"), std::string::npos) << robot.message;
  EXPECT_NE(robot.message.find("is robot"), std::string::npos) << robot.message;
}

// A token store that cannot be reached, as the database's is when PostgreSQL is down.
class UnreachableTokens final : public Authenticator {
 public:
  std::optional<Principal> Authenticate(std::string_view) const override {
    throw std::runtime_error("connection refused");
  }
};

TEST(Authorize, ATokenThatCannotBeCheckedIsUnavailableNotUnauthenticated) {
  const Authorization authorization = Authorize("Bearer any", UnreachableTokens(), {Role::kOperator});
  EXPECT_FALSE(authorization);
  EXPECT_EQ(authorization.refusal, Refusal::kUnavailable);
  EXPECT_NE(authorization.message.find("try again"), std::string::npos) << authorization.message;
  EXPECT_EQ(Authorize("", UnreachableTokens(), {Role::kOperator}).refusal, Refusal::kUnauthenticated);
}

TEST(Authorize, AcceptsAnAllowedRoleAndNamesTheCaller) {
  const StaticTokens tokens = Tokens();
  const Authorization robot = Authorize("Bearer robot-token", tokens, {Role::kRobot});
  ASSERT_TRUE(robot);
  EXPECT_EQ(robot.refusal, Refusal::kNone);
  EXPECT_EQ(robot.caller->robot_id, "r-7");
  EXPECT_TRUE(Authorize("bearer op-token", tokens, {Role::kAdmin, Role::kOperator}));
}

TEST(SecretFile, ReadsTheSecretWithoutItsNewlineAndRefusesEmptyOrHugeFiles) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("vantage-secret-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(folder);
  const auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(folder / name, std::ios::binary) << content;
    return folder / name;
  };
  EXPECT_EQ(ReadSecretFile(write("token", "vtk_abc\n")), "vtk_abc");
  EXPECT_THROW(ReadSecretFile(write("empty", "\n")), std::runtime_error);
  EXPECT_THROW(ReadSecretFile(write("huge", std::string(5000, 'a'))), std::runtime_error);
  EXPECT_THROW(ReadSecretFile(folder / "absent"), std::runtime_error);
  std::filesystem::remove_all(folder);
}

TEST(SecretFile, AFileWinsOverTheEnvironmentAndNeitherIsNoSecret) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("vantage-secret-env-" + std::to_string(::getpid()) + ".token");
  std::ofstream(file) << "vtk_from_file\n";
  constexpr char kVariable[] = "VANTAGE_AUTH_TEST_SECRET";
  ::unsetenv(kVariable);
  EXPECT_EQ(SecretFromFileOrEnvironment("", kVariable), "") << "nothing configured";
  ::setenv(kVariable, "vtk_from_env \n", 1);
  EXPECT_EQ(SecretFromFileOrEnvironment("", kVariable), "vtk_from_env");
  EXPECT_EQ(SecretFromFileOrEnvironment(file, kVariable), "vtk_from_file");
  EXPECT_THROW(SecretFromFileOrEnvironment(file.string() + ".absent", kVariable), std::runtime_error)
      << "a file named but missing is an error, not a fall back to the environment";
  ::unsetenv(kVariable);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace vantage::auth
