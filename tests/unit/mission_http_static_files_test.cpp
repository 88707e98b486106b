// The dashboard's files: a missing build says so.
#include <gtest/gtest.h>

#include "mission/http/static_files.hpp"

namespace vantage::mission::http {
namespace {

TEST(StaticFiles, MissingBuildSaysSo) {
  const HttpResponse response = StaticFiles("/nonexistent/vantage/dist").Serve("/");
  EXPECT_EQ(response.status, 404);
  EXPECT_NE(response.body.find("not built"), std::string::npos);
}

}  // namespace
}  // namespace vantage::mission::http
