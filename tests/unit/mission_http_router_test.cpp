// The REST router: literal and {parameter} segments, 404 for an unknown path, 405 with Allow for a wrong method.
#include <gtest/gtest.h>

#include "mission/http/router.hpp"
#include "support/http_requests.hpp"

namespace vantage::mission::http {
namespace {

TEST(Router, MatchesLiteralAndParameterSegments) {
  Router router;
  router.Add("GET", "/v1/missions", [](const HttpRequest&, const PathParams&) {
    HttpResponse response;
    response.body = "list";
    return response;
  });
  router.Add("GET", "/v1/missions/{id}/scans", [](const HttpRequest&, const PathParams& params) {
    HttpResponse response;
    response.body = "scans of " + params.at("id");
    return response;
  });
  EXPECT_EQ(router.Dispatch(Get("/v1/missions")).body, "list");
  EXPECT_EQ(router.Dispatch(Get("/v1/missions/")).body, "list");  // a trailing slash is the same resource
  EXPECT_EQ(router.Dispatch(Get("/v1/missions/abc/scans")).body, "scans of abc");
  EXPECT_TRUE(router.Matches("/v1/missions/x/scans"));
  EXPECT_FALSE(router.Matches("/v1/missions/x/plans"));
}

TEST(Router, UnknownPathIs404AndWrongMethodIs405WithAllow) {
  Router router;
  router.Add("GET", "/v1/robots", [](const HttpRequest&, const PathParams&) { return HttpResponse{}; });
  const HttpResponse missing = router.Dispatch(Get("/v1/nothing"));
  EXPECT_EQ(missing.status, 404);
  EXPECT_NE(missing.body.find("\"code\":\"NOT_FOUND\""), std::string::npos) << missing.body;
  HttpRequest post = Get("/v1/robots");
  post.method = "POST";
  const HttpResponse wrong = router.Dispatch(post);
  EXPECT_EQ(wrong.status, 405);
  ASSERT_EQ(wrong.headers.size(), 1u);
  EXPECT_EQ(wrong.headers[0].first, "Allow");
  EXPECT_EQ(wrong.headers[0].second, "GET");
}

}  // namespace
}  // namespace vantage::mission::http
