// Bearer tokens: digests, the header's parsing, fresh tokens, and start-up tokens accepted only by their digest.
#include <gtest/gtest.h>

#include <set>

#include "vantage/auth/authenticator.hpp"
#include "vantage/auth/token.hpp"

namespace vantage::auth {
namespace {

TEST(Token, DigestIsSha256AndRoundTripsThroughHex) {
  // The known SHA-256 of "abc" (FIPS 180-2).
  EXPECT_EQ(HexOf(DigestOf("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(DigestFromHex(HexOf(DigestOf("other"))), DigestOf("other"));
  EXPECT_EQ(DigestFromHex("BA7816BF8F01CFEA414140DE5DAE2223B00361A396177A9CB410FF61F20015AD"), DigestOf("abc"));
  EXPECT_FALSE(DigestFromHex("abc"));
  EXPECT_FALSE(DigestFromHex(std::string(64, 'g')));
  EXPECT_TRUE(SameDigest(DigestOf("x"), DigestOf("x")));
  EXPECT_FALSE(SameDigest(DigestOf("x"), DigestOf("y")));
}

TEST(Token, BearerHeaderParsing) {
  EXPECT_EQ(BearerTokenOf("Bearer s3cret"), "s3cret");
  EXPECT_EQ(BearerTokenOf("bearer s3cret "), "s3cret");  // the scheme is case-insensitive (RFC 7235)
  EXPECT_EQ(BearerTokenOf("BEARER   s3cret"), "s3cret");
  EXPECT_FALSE(BearerTokenOf("Bearer "));
  EXPECT_FALSE(BearerTokenOf("Bearer    "));
  EXPECT_FALSE(BearerTokenOf(""));
  EXPECT_FALSE(BearerTokenOf("Basic s3cret"));
  EXPECT_FALSE(BearerTokenOf("s3cret"));
}

TEST(Token, NewTokensAreLongAndDistinct) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string token = NewToken();
    ASSERT_EQ(token.size(), 4u + 64u);
    EXPECT_EQ(token.rfind("vtk_", 0), 0u);
    EXPECT_TRUE(DigestFromHex(token.substr(4))) << token;  // 256 bits of hex after the prefix
    seen.insert(token);
  }
  EXPECT_EQ(seen.size(), 100u);
}

TEST(StaticTokens, AcceptOnlyAConfiguredTokenWithItsPrincipal) {
  StaticTokens tokens;
  tokens.Add({.role = Role::kOperator, .robot_id = "", .token_id = "op"}, DigestOf("s3cret-token"));
  tokens.Add({.role = Role::kRobot, .robot_id = "r-1", .token_id = "rb"}, DigestOf("robot-token"));
  const std::optional<Principal> op = tokens.Authenticate("s3cret-token");
  ASSERT_TRUE(op);
  EXPECT_EQ(op->role, Role::kOperator);
  EXPECT_EQ(op->token_id, "op");
  const std::optional<Principal> robot = tokens.Authenticate("robot-token");
  ASSERT_TRUE(robot);
  EXPECT_EQ(robot->role, Role::kRobot);
  EXPECT_EQ(robot->robot_id, "r-1");
  EXPECT_FALSE(tokens.Authenticate("s3cret-tokeN"));
  EXPECT_FALSE(tokens.Authenticate("s3cret-toke"));
  EXPECT_FALSE(tokens.Authenticate(""));

  StaticTokens others;
  others.Add({.role = Role::kAdmin, .robot_id = "", .token_id = "ad"}, DigestOf("admin-token"));
  const FirstOf both({&tokens, &others});
  EXPECT_EQ(both.Authenticate("admin-token")->role, Role::kAdmin);
  EXPECT_EQ(both.Authenticate("robot-token")->role, Role::kRobot);
  EXPECT_FALSE(both.Authenticate("nobody"));
}

}  // namespace
}  // namespace vantage::auth
