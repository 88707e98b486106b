// The HTTP gateway's pieces without a database: routing, bearer auth, request targets, the map's wire format and
// the gateway's rules (health anonymous, /v1 behind the token, JSON error bodies, static files inside their root).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "mission/http/bearer_auth.hpp"
#include "mission/http/http_gateway.hpp"
#include "mission/http/json_error.hpp"
#include "mission/http/map_view.hpp"
#include "mission/http/request_target.hpp"
#include "mission/http/router.hpp"
#include "mission/http/static_files.hpp"

namespace vantage::mission::http {
namespace {

HttpRequest Get(const std::string& path, const std::string& authorization = "") {
  HttpRequest request;
  request.method = "GET";
  request.path = path;
  request.authorization = authorization;
  return request;
}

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

TEST(JsonError, BodyHasCodeAndEscapedMessage) {
  const HttpResponse response = ErrorResponse(400, "INVALID_ARGUMENT", "bad \"field\"\n");
  EXPECT_EQ(response.status, 400);
  EXPECT_EQ(response.content_type, "application/json");
  EXPECT_EQ(response.body, R"({"error":{"code":"INVALID_ARGUMENT","message":"bad \"field\"\n"}})");
  const HttpResponse from_grpc = ErrorResponse(grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, "terminal"));
  EXPECT_EQ(from_grpc.status, 409);
  EXPECT_EQ(from_grpc.body, R"({"error":{"code":"FAILED_PRECONDITION","message":"terminal"}})");
  EXPECT_EQ(HttpStatusOf(grpc::StatusCode::NOT_FOUND), 404);
  EXPECT_EQ(HttpStatusOf(grpc::StatusCode::INTERNAL), 500);
}

TEST(JsonError, EveryStatusCodeHasItsCanonicalName) {
  // The names the hand-written table gave, now absl's.
  const std::vector<std::pair<grpc::StatusCode, std::string>> names = {
      {grpc::StatusCode::OK, "OK"},
      {grpc::StatusCode::CANCELLED, "CANCELLED"},
      {grpc::StatusCode::UNKNOWN, "UNKNOWN"},
      {grpc::StatusCode::INVALID_ARGUMENT, "INVALID_ARGUMENT"},
      {grpc::StatusCode::DEADLINE_EXCEEDED, "DEADLINE_EXCEEDED"},
      {grpc::StatusCode::NOT_FOUND, "NOT_FOUND"},
      {grpc::StatusCode::ALREADY_EXISTS, "ALREADY_EXISTS"},
      {grpc::StatusCode::PERMISSION_DENIED, "PERMISSION_DENIED"},
      {grpc::StatusCode::RESOURCE_EXHAUSTED, "RESOURCE_EXHAUSTED"},
      {grpc::StatusCode::FAILED_PRECONDITION, "FAILED_PRECONDITION"},
      {grpc::StatusCode::ABORTED, "ABORTED"},
      {grpc::StatusCode::OUT_OF_RANGE, "OUT_OF_RANGE"},
      {grpc::StatusCode::UNIMPLEMENTED, "UNIMPLEMENTED"},
      {grpc::StatusCode::INTERNAL, "INTERNAL"},
      {grpc::StatusCode::UNAVAILABLE, "UNAVAILABLE"},
      {grpc::StatusCode::DATA_LOSS, "DATA_LOSS"},
      {grpc::StatusCode::UNAUTHENTICATED, "UNAUTHENTICATED"}};
  for (const auto& [code, name] : names) EXPECT_EQ(StatusCodeName(code), name);
  EXPECT_EQ(StatusCodeName(static_cast<grpc::StatusCode>(20)), "UNKNOWN") << "a code no version defines";
}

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

TEST(EncodeMap, HeadPointsAndEvenDecimation) {
  MapSnapshot snapshot;
  snapshot.scans = 3;
  snapshot.voxel_m = 0.05;
  for (int i = 0; i < 10; ++i) {
    snapshot.xyz.insert(snapshot.xyz.end(), {static_cast<float>(i), 2.0f * static_cast<float>(i), -1.0f});
    snapshot.intensity.push_back(0.1f * static_cast<float>(i));
  }
  const std::string whole = EncodeMap(snapshot, 100);
  ASSERT_EQ(whole.size(), 32u + 10 * 16);
  EXPECT_EQ(whole.substr(0, 4), "VPC1");
  const auto u32 = [](const std::string& bytes, std::size_t offset) {
    std::uint32_t value = 0;
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
  };
  const auto f32 = [](const std::string& bytes, std::size_t offset) {
    float value = 0;
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
  };
  EXPECT_EQ(u32(whole, 4), 10u);
  EXPECT_EQ(u32(whole, 8), 1u);  // intensities follow
  EXPECT_EQ(u32(whole, 12), 10u);
  EXPECT_EQ(u32(whole, 16), 3u);
  EXPECT_FLOAT_EQ(f32(whole, 20), 0.05f);
  EXPECT_EQ(f32(whole, 32 + 12 * 7 + 4), 14.0f);        // point 7's y
  EXPECT_FLOAT_EQ(f32(whole, 32 + 120 + 4 * 7), 0.7f);  // point 7's intensity

  const std::string half = EncodeMap(snapshot, 5);
  ASSERT_EQ(half.size(), 32u + 5 * 16);
  EXPECT_EQ(u32(half, 4), 5u);
  EXPECT_EQ(u32(half, 12), 10u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(f32(half, 32 + 12 * k), 2.0f * static_cast<float>(k)) << "every second point";

  snapshot.intensity.clear();
  const std::string plain = EncodeMap(snapshot, 3);
  EXPECT_EQ(plain.size(), 32u + 3 * 12);
  EXPECT_EQ(u32(plain, 8), 0u);
}

class GatewayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() / ("vantage-web-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root_ / "dist" / "assets");
    std::ofstream(root_ / "dist" / "index.html") << "<html>dashboard</html>";
    std::ofstream(root_ / "dist" / "assets" / "app-1234.js") << "console.log(1)";
    std::ofstream(root_ / "secret.txt") << "outside the root";
    router_.Add("GET", "/v1/robots", [](const HttpRequest&, const PathParams&) {
      HttpResponse response;
      response.body = R"({"robots":[]})";
      return response;
    });
    router_.Add("GET", "/v1/fails", [](const HttpRequest&, const PathParams&) -> HttpResponse {
      throw std::runtime_error("database detail that must not leak");
    });
    auth_.Add(Role::kOperator, DigestOf("op-token"));
    auth_.Add(Role::kRobot, DigestOf("robot-token"));
    files_ = std::make_unique<StaticFiles>(root_ / "dist");
    gateway_ = std::make_unique<HttpGateway>(router_, auth_, *files_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path root_;
  Router router_;
  BearerAuth auth_;
  std::unique_ptr<StaticFiles> files_;
  std::unique_ptr<HttpGateway> gateway_;
};

TEST_F(GatewayTest, HealthIsTheOnlyAnonymousEndpoint) {
  EXPECT_EQ(gateway_->Handle(Get("/healthz")).status, 200);
  const HttpResponse anonymous = gateway_->Handle(Get("/v1/robots"));
  EXPECT_EQ(anonymous.status, 401);
  EXPECT_NE(anonymous.body.find("\"code\":\"UNAUTHENTICATED\""), std::string::npos);
  bool challenge = false;
  for (const auto& [name, value] : anonymous.headers) challenge |= name == "WWW-Authenticate";
  EXPECT_TRUE(challenge);
  EXPECT_EQ(gateway_->Handle(Get("/v1/robots", "Bearer wrong")).status, 401);
  EXPECT_EQ(gateway_->Handle(Get("/v1/unknown")).status, 401) << "no route is revealed without a token";
  EXPECT_EQ(gateway_->Handle(Get("/v1/robots", "Bearer robot-token")).status, 403);
  const HttpResponse ok = gateway_->Handle(Get("/v1/robots", "Bearer op-token"));
  EXPECT_EQ(ok.status, 200);
  EXPECT_EQ(ok.body, R"({"robots":[]})");
}

TEST_F(GatewayTest, HandlerFailureIs500WithoutDetail) {
  const HttpResponse failed = gateway_->Handle(Get("/v1/fails", "Bearer op-token"));
  EXPECT_EQ(failed.status, 500);
  EXPECT_NE(failed.body.find("\"code\":\"INTERNAL\""), std::string::npos);
  EXPECT_EQ(failed.body.find("database detail"), std::string::npos);
}

TEST_F(GatewayTest, ServesTheDashboardButNothingOutsideIt) {
  const HttpResponse index = gateway_->Handle(Get("/"));
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.body, "<html>dashboard</html>");
  EXPECT_EQ(index.content_type, "text/html; charset=utf-8");
  const HttpResponse script = gateway_->Handle(Get("/assets/app-1234.js"));
  EXPECT_EQ(script.status, 200);
  EXPECT_EQ(script.content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(gateway_->Handle(Get("/../secret.txt")).status, 404);
  EXPECT_EQ(gateway_->Handle(Get("/assets/../../secret.txt")).status, 404);
  EXPECT_EQ(gateway_->Handle(Get("/missing.js")).status, 404);
  HttpRequest post = Get("/");
  post.method = "POST";
  EXPECT_EQ(gateway_->Handle(post).status, 405);
}

TEST(StaticFiles, MissingBuildSaysSo) {
  const HttpResponse response = StaticFiles("/nonexistent/vantage/dist").Serve("/");
  EXPECT_EQ(response.status, 404);
  EXPECT_NE(response.body.find("not built"), std::string::npos);
}

}  // namespace
}  // namespace vantage::mission::http
