// Bearer tokens: only a configured token is accepted, by its digest, with its role.
#include <gtest/gtest.h>

#include "mission/http/bearer_auth.hpp"

namespace vantage::mission::http {
namespace {

TEST(BearerAuth, AcceptsOnlyTheConfiguredTokenAndKeepsItsDigest) {
  BearerAuth auth;
  auth.Add(Role::kOperator, DigestOf("s3cret-token"));
  EXPECT_EQ(auth.RoleOf("Bearer s3cret-token"), Role::kOperator);
  EXPECT_EQ(auth.RoleOf("bearer s3cret-token"), Role::kOperator);  // the scheme is case-insensitive (RFC 7235)
  EXPECT_FALSE(auth.RoleOf("Bearer s3cret-tokeN"));
  EXPECT_FALSE(auth.RoleOf("Bearer s3cret-toke"));
  EXPECT_FALSE(auth.RoleOf("Bearer "));
  EXPECT_FALSE(auth.RoleOf(""));
  EXPECT_FALSE(auth.RoleOf("Basic s3cret-token"));
  EXPECT_FALSE(auth.RoleOf("s3cret-token"));
  // The known SHA-256 of "abc" (FIPS 180-2), and a digest given as hex works like the token.
  EXPECT_EQ(HexOf(DigestOf("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  BearerAuth by_digest;
  by_digest.Add(Role::kAdmin, *DigestFromHex(HexOf(DigestOf("other"))));
  EXPECT_EQ(by_digest.RoleOf("Bearer other"), Role::kAdmin);
  EXPECT_FALSE(DigestFromHex("abc"));
  EXPECT_FALSE(DigestFromHex(std::string(64, 'g')));
}

}  // namespace
}  // namespace vantage::mission::http
