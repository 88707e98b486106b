// JSON error bodies and the status names they carry.
#include <gtest/gtest.h>

#include "mission/http/json_error.hpp"

namespace vantage::mission::http {
namespace {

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

}  // namespace
}  // namespace vantage::mission::http
