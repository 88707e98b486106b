// The gateway's rules: health anonymous, /v1 behind the token, JSON error bodies without internal detail,
// the dashboard's files and nothing outside their root.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "mission/http/http_gateway.hpp"
#include "mission/http/router.hpp"
#include "mission/http/static_files.hpp"
#include "support/http_requests.hpp"
#include "vantage/auth/authenticator.hpp"

namespace vantage::mission::http {
namespace {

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
    auth_.Add({.role = auth::Role::kOperator, .robot_id = "", .token_id = "op"}, auth::DigestOf("op-token"));
    auth_.Add({.role = auth::Role::kRobot, .robot_id = "r-1", .token_id = "rb"}, auth::DigestOf("robot-token"));
    auth_.Add({.role = auth::Role::kAdmin, .robot_id = "", .token_id = "ad"}, auth::DigestOf("admin-token"));
    admin_router_.Add("GET", "/v1/tokens", [](const HttpRequest&, const PathParams&) {
      HttpResponse response;
      response.body = R"({"tokens":[]})";
      return response;
    });
    files_ = std::make_unique<StaticFiles>(root_ / "dist");
    gateway_ = std::make_unique<HttpGateway>(router_, admin_router_, auth_, *files_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path root_;
  Router router_;
  Router admin_router_;
  auth::StaticTokens auth_;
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

TEST_F(GatewayTest, AdminRoutesNeedAnAdminTheOthersAnOperatorOrAdmin) {
  EXPECT_EQ(gateway_->Handle(Get("/v1/tokens")).status, 401);
  const HttpResponse operator_call = gateway_->Handle(Get("/v1/tokens", "Bearer op-token"));
  EXPECT_EQ(operator_call.status, 403);
  EXPECT_NE(operator_call.body.find("\"code\":\"PERMISSION_DENIED\""), std::string::npos) << operator_call.body;
  EXPECT_EQ(gateway_->Handle(Get("/v1/tokens", "Bearer robot-token")).status, 403);
  const HttpResponse admin_call = gateway_->Handle(Get("/v1/tokens", "Bearer admin-token"));
  EXPECT_EQ(admin_call.status, 200);
  EXPECT_EQ(admin_call.body, R"({"tokens":[]})");
  EXPECT_EQ(gateway_->Handle(Get("/v1/robots", "Bearer admin-token")).status, 200)
      << "an admin may do what operators do";
  EXPECT_EQ(gateway_->Handle(Get("/v1/robots", "Bearer robot-token")).status, 403);
}

}  // namespace
}  // namespace vantage::mission::http
