#include "vantage/rpc/status.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vantage/rpc/retry.hpp"
#include "vantage/v1/registration.pb.h"
#include "vantage/wire/codec.hpp"

namespace vantage {
namespace {

template <class Exception>
grpc::Status Thrown(const std::string& message) {
  return Handle([&]() -> grpc::Status { throw Exception(message); });
}

TEST(StatusOf, MapsEachExceptionKindToOneCodeWithItsMessage) {
  EXPECT_EQ(Thrown<CodecError>("bad crc").error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(Thrown<CodecError>("bad crc").error_message(), "bad crc");
  EXPECT_EQ(Thrown<std::invalid_argument>("x").error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(Thrown<std::length_error>("x").error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(Thrown<std::out_of_range>("x").error_code(), grpc::StatusCode::OUT_OF_RANGE);
  EXPECT_EQ(Thrown<ServiceUnavailable>("x").error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(Thrown<std::runtime_error>("disk full").error_code(), grpc::StatusCode::INTERNAL);
  EXPECT_EQ(Thrown<std::runtime_error>("disk full").error_message(), "disk full");
  EXPECT_EQ(Handle([]() -> grpc::Status { throw 42; }).error_code(), grpc::StatusCode::UNKNOWN);
}

TEST(StatusOf, AHandlerThatReturnsKeepsItsStatus) {
  EXPECT_TRUE(Handle([] { return grpc::Status::OK; }).ok());
  EXPECT_EQ(Handle([] { return grpc::Status(grpc::StatusCode::NOT_FOUND, "no map"); }).error_message(), "no map");
}

TEST(MissingScansStatus, NamesTheScansInTheMessageAndTheDetails) {
  v1::RegisterScanResponse response;
  const grpc::Status status = MissingScansStatus("the combined map", {"s1", "s2"}, response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(status.error_message(), "the combined map lacks scans: s1,s2");
  v1::RegisterScanResponse details;
  ASSERT_TRUE(details.ParseFromString(status.error_details()));
  EXPECT_EQ(std::vector<std::string>(details.missing_scan_ids().begin(), details.missing_scan_ids().end()),
            (std::vector<std::string>{"s1", "s2"}));
}

}  // namespace
}  // namespace vantage
