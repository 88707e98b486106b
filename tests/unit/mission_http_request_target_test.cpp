// Request targets: the path and query string decoded.
#include <gtest/gtest.h>

#include "mission/http/request_target.hpp"

namespace vantage::mission::http {
namespace {

TEST(RequestTarget, DecodesPathAndQuery) {
  const std::optional<HttpRequest> request = ParseTarget("/v1/missions/a%20b/map?max_points=1000&voxel_m=0.05&x=a+b");
  ASSERT_TRUE(request);
  EXPECT_EQ(request->path, "/v1/missions/a b/map");
  EXPECT_EQ(request->query.at("max_points"), "1000");
  EXPECT_EQ(request->query.at("voxel_m"), "0.05");
  EXPECT_EQ(request->query.at("x"), "a b");
  EXPECT_FALSE(ParseTarget("/bad%2"));
  EXPECT_FALSE(ParseTarget("/bad%zz"));
  EXPECT_FALSE(ParseTarget("/nul%00"));
  EXPECT_FALSE(ParseTarget("relative"));
}

}  // namespace
}  // namespace vantage::mission::http
