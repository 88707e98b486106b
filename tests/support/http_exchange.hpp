#pragma once

// A plain socket client for the tests of the HTTP server: one request on its own connection, read to the end.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace vantage::mission::http {

struct Reply {
  int status = 0;
  std::string head;
  std::string body;
};

// One request on its own connection ("Connection: close"), read to the end.
// With a receive timeout, a reply that does not end within it is cut off there (recv gives up) instead of blocking.
inline Reply Exchange(int port, const std::string& method, const std::string& target, const std::string& token = "",
                      const std::string& body = "",
                      std::chrono::milliseconds receive_timeout = std::chrono::milliseconds(0)) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (receive_timeout.count() > 0) {
    const timeval timeout{.tv_sec = static_cast<time_t>(receive_timeout.count() / 1000),
                          .tv_usec = static_cast<suseconds_t>(receive_timeout.count() % 1000 * 1000)};
    EXPECT_EQ(setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout)), 0);
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  std::string request = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n";
  if (!token.empty()) request += "Authorization: Bearer " + token + "\r\n";
  if (!body.empty()) request += "Content-Type: application/json\r\n";
  request += "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  EXPECT_EQ(send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  std::string raw;
  char buffer[65536];
  for (ssize_t n; (n = recv(fd, buffer, sizeof(buffer), 0)) > 0;) raw.append(buffer, static_cast<std::size_t>(n));
  close(fd);
  Reply reply;
  const std::size_t end = raw.find("\r\n\r\n");
  if (end == std::string::npos || raw.size() < 12) return reply;
  reply.status = std::stoi(raw.substr(9, 3));
  reply.head = raw.substr(0, end);
  reply.body = raw.substr(end + 4);
  return reply;
}

}  // namespace vantage::mission::http
