#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

#include <grpcpp/grpcpp.h>

#include "vantage/rpc/retry.hpp"
#include "vantage/v1/registration.grpc.pb.h"

namespace vantage {
namespace {

TEST(Retry, AnUnreachableServiceIsRetriedWithBackoffThenReported) {
  // Nothing listens on this port (bound and released), so every attempt is UNAVAILABLE.
  int port = 0;
  {
    const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof(address);
    ASSERT_EQ(bind(socket_fd, reinterpret_cast<sockaddr*>(&address), length), 0);
    ASSERT_EQ(getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
    port = ntohs(address.sin_port);
    close(socket_fd);
  }
  ASSERT_NE(port, 0);
  auto stub = v1::Registration::NewStub(
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
  RetrySettings retry{.max_attempts = 3,
                      .initial_backoff = std::chrono::milliseconds(50),
                      .max_backoff = std::chrono::milliseconds(100)};
  CallCanceller canceller;
  int attempts = 0;
  const auto started = std::chrono::steady_clock::now();
  EXPECT_THROW(CallWithRetry("Registration.PutScan", std::chrono::milliseconds(500), retry, canceller,
                             [&](grpc::ClientContext& context) {
                               ++attempts;
                               v1::PutScanRequest request;
                               v1::PutScanResponse response;
                               return stub->PutScan(&context, request, &response);
                             }),
               ServiceUnavailable);
  EXPECT_EQ(attempts, 3);
  EXPECT_GE(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(150)) << "50 + 100 ms of backoff";
}

TEST(Retry, ErrorsRetryingCannotFixAreReturnedAtOnce) {
  RetrySettings retry;
  CallCanceller canceller;
  int attempts = 0;
  const grpc::Status status =
      CallWithRetry("x", std::chrono::milliseconds(100), retry, canceller, [&](grpc::ClientContext&) {
        ++attempts;
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "bad scan");
      });
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(attempts, 1);
}

TEST(Retry, ARefusedTokenPostponesTheWorkWithoutRetrying) {
  RetrySettings retry;
  CallCanceller canceller;
  for (const grpc::StatusCode code : {grpc::StatusCode::UNAUTHENTICATED, grpc::StatusCode::PERMISSION_DENIED}) {
    int attempts = 0;
    EXPECT_THROW(CallWithRetry("Registration.PutScan", std::chrono::milliseconds(100), retry, canceller,
                               [&](grpc::ClientContext&) {
                                 ++attempts;
                                 return grpc::Status(code, "the bearer token is not valid");
                               }),
                 ServiceUnavailable);
    EXPECT_EQ(attempts, 1);
  }
}

TEST(Retry, ShuttingDownCutsABackoffShort) {
  RetrySettings retry{.max_attempts = 100,
                      .initial_backoff = std::chrono::milliseconds(2000),
                      .max_backoff = std::chrono::milliseconds(2000)};
  CallCanceller canceller;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    canceller.CancelAll();
  });
  const auto started = std::chrono::steady_clock::now();
  EXPECT_THROW(CallWithRetry("x", std::chrono::milliseconds(100), retry, canceller,
                             [&](grpc::ClientContext&) { return grpc::Status(grpc::StatusCode::UNAVAILABLE, "down"); }),
               ServiceUnavailable);
  stopper.join();
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(1000));
  int attempts = 0;
  EXPECT_THROW(CallWithRetry("y", std::chrono::milliseconds(100), retry, canceller,
                             [&](grpc::ClientContext&) {
                               ++attempts;
                               return grpc::Status::OK;
                             }),
               ServiceUnavailable);
  EXPECT_EQ(attempts, 0) << "no call starts after shutdown";
}

}  // namespace
}  // namespace vantage
