// The HTTP server's own defences, on a loopback port with a trivial handler: clients that send or read slowly are
// cut off at the timeouts without taking the API down, and event streams and one address's connections are capped.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "mission/http/http_server.hpp"
#include "support/http_exchange.hpp"

namespace vantage::mission::http {
namespace {

using namespace std::chrono_literals;

int Connect(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  return fd;
}

void SetReceiveTimeout(int fd, std::chrono::milliseconds timeout) {
  const timeval value{.tv_sec = static_cast<time_t>(timeout.count() / 1000),
                      .tv_usec = static_cast<suseconds_t>(timeout.count() % 1000 * 1000)};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &value, sizeof(value));
}

// Reads until the server closes the connection or `timeout` passes without a byte; the bytes read, and whether it
// ended by the server closing it.
std::pair<std::string, bool> ReadUntilClosed(int fd, std::chrono::milliseconds timeout) {
  SetReceiveTimeout(fd, timeout);
  std::string bytes;
  char buffer[65536];
  while (true) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n > 0) {
      bytes.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    const bool closed = n == 0 || errno == ECONNRESET;
    return {bytes, closed};
  }
}

class HttpServerTest : public ::testing::Test {
 protected:
  void Start(HttpServerSettings settings) {
    settings.listen_address = "127.0.0.1:0";
    server_ = std::make_unique<HttpServer>(settings, [this](const HttpRequest& request) {
      HttpResponse response;
      if (request.path == "/events") {
        response.content_type = "text/event-stream";
        response.stream = [this](const ChunkWriter& write) {
          while (!stop_.load() && write("data: tick\n\n")) std::this_thread::sleep_for(20ms);
        };
      } else if (request.path == "/big") {
        response.body.assign(64u << 20, 'x');
      } else {
        response.body = R"({"ok":true})";
      }
      return response;
    });
    port_ = server_->Start();
  }
  void TearDown() override {
    stop_.store(true);
    if (server_) server_->Stop();
  }

  std::unique_ptr<HttpServer> server_;
  std::atomic<bool> stop_{false};
  int port_ = 0;
};

HttpServerSettings Timeouts(std::chrono::milliseconds read, std::chrono::milliseconds write) {
  HttpServerSettings settings;
  settings.read_timeout = read;
  settings.write_timeout = write;
  return settings;
}

TEST_F(HttpServerTest, SixtyFourSlowlorisClientsAreCutOffWhileTheApiAnswers) {
  Start(Timeouts(600ms, 600ms));
  std::vector<int> slow;
  for (int i = 0; i < 64; ++i) {
    const int fd = Connect(port_);
    const std::string partial = "GET /v1/robots HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
    ASSERT_EQ(send(fd, partial.data(), partial.size(), 0), static_cast<ssize_t>(partial.size()));
    slow.push_back(fd);
  }
  // The 64 half-sent requests hold 64 threads; the API still answers (the old cap of 64 said 503).
  const Reply reply = Exchange(port_, "GET", "/v1/robots", "", "", 2000ms);
  EXPECT_EQ(reply.status, 200) << reply.head;
  // Each slow client is closed by the server at its read timeout without an answer.
  for (const int fd : slow) {
    const auto [bytes, closed] = ReadUntilClosed(fd, 3000ms);
    EXPECT_TRUE(closed) << "a slow client still open after 3 s";
    EXPECT_EQ(bytes, "");
    close(fd);
  }
  EXPECT_EQ(Exchange(port_, "GET", "/v1/robots", "", "", 2000ms).status, 200);
}

TEST_F(HttpServerTest, AClientThatStopsReadingIsCutOffAtTheWriteTimeout) {
  Start(Timeouts(600ms, 500ms));
  const int fd = Connect(port_);
  // 64 MiB is far more than loopback's socket buffers hold, so the server's write blocks until the cut.
  const std::string request = "GET /big HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ASSERT_EQ(send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  std::this_thread::sleep_for(2s);  // reads nothing while the server's write blocks
  const auto [bytes, closed] = ReadUntilClosed(fd, 3000ms);
  close(fd);
  EXPECT_TRUE(closed);
  EXPECT_LT(bytes.size(), 64u << 20) << "the 64 MiB body was not cut off";
  EXPECT_EQ(Exchange(port_, "GET", "/v1/robots", "", "", 2000ms).status, 200);
}

TEST_F(HttpServerTest, EventStreamsAreCappedAndTheApiStillAnswers) {
  HttpServerSettings settings;
  settings.max_event_streams = 4;
  Start(settings);
  std::vector<int> streams;
  for (int i = 0; i < 4; ++i) {
    const int fd = Connect(port_);
    const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    ASSERT_EQ(send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
    SetReceiveTimeout(fd, 2000ms);
    char head[256];
    ASSERT_GT(recv(fd, head, sizeof(head), 0), 12);
    EXPECT_EQ(std::string(head, 12), "HTTP/1.1 200");
    streams.push_back(fd);
  }
  const Reply refused = Exchange(port_, "GET", "/events", "", "", 2000ms);
  EXPECT_EQ(refused.status, 503);
  EXPECT_NE(refused.body.find("too many event streams"), std::string::npos) << refused.body;
  EXPECT_EQ(Exchange(port_, "GET", "/v1/robots", "", "", 2000ms).status, 200);
  // A stream whose client left frees its place at the next event.
  close(streams.back());
  streams.pop_back();
  int status = 0;
  for (int attempt = 0; attempt < 50 && status != 200; ++attempt) {
    std::this_thread::sleep_for(50ms);
    const int fd = Connect(port_);
    const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    send(fd, request.data(), request.size(), 0);
    SetReceiveTimeout(fd, 2000ms);
    char head[256];
    if (recv(fd, head, sizeof(head), 0) >= 12) status = std::stoi(std::string(head + 9, 3));
    close(fd);
  }
  EXPECT_EQ(status, 200);
  for (const int fd : streams) close(fd);
}

TEST_F(HttpServerTest, OneAddressCannotTakeEveryConnection) {
  HttpServerSettings settings;
  settings.max_connections_per_client = 8;
  Start(settings);
  std::vector<int> idle;
  for (int i = 0; i < 8; ++i) idle.push_back(Connect(port_));
  std::this_thread::sleep_for(300ms);  // accepted
  const Reply refused = Exchange(port_, "GET", "/v1/robots", "", "", 2000ms);
  EXPECT_EQ(refused.status, 503);
  EXPECT_NE(refused.body.find("from this address"), std::string::npos) << refused.body;
  close(idle.back());
  idle.pop_back();
  int status = 0;
  for (int attempt = 0; attempt < 50 && status != 200; ++attempt) {
    std::this_thread::sleep_for(50ms);
    status = Exchange(port_, "GET", "/v1/robots", "", "", 2000ms).status;
  }
  EXPECT_EQ(status, 200);
  for (const int fd : idle) close(fd);
}

}  // namespace
}  // namespace vantage::mission::http
