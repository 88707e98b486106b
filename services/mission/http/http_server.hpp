#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "mission/http/http_message.hpp"

namespace vantage::mission::http {

struct HttpServerSettings {
  std::string listen_address = "127.0.0.1:8060";  // host:port; port 0 picks a free one
  std::size_t max_connections = 64;
  std::chrono::milliseconds idle_timeout{30000};  // a keep-alive connection with no new request is closed
  std::size_t max_body_bytes = 1 << 20;
};

// HTTP/1.1 over Boost.Beast (the only file that includes it): one thread per connection with blocking I/O, which
// suits a dashboard's few clients and long-lived event streams. Requests go to `handler` as plain HttpRequests.
class HttpServer {
 public:
  using RequestHandler = std::function<HttpResponse(const HttpRequest&)>;
  HttpServer(HttpServerSettings settings, RequestHandler handler);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds and starts accepting; returns the bound port. Throws if the address cannot be bound.
  int Start();
  // Stops accepting, breaks open connections (event streams end) and joins every thread.
  void Stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vantage::mission::http
