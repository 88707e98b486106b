#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "mission/http/http_message.hpp"

namespace vantage::mission::http {

struct HttpServerSettings {
  std::string listen_address = "127.0.0.1:8060";  // host:port; port 0 picks a free one
  // Connections at once (a thread each), of which event streams may hold at most max_event_streams and one client
  // address at most max_connections_per_client: a thousand dashboards left open, or one host's flood of sockets,
  // must leave room for the REST API. Over a cap a client gets 503 at once.
  std::size_t max_connections = 256;
  std::size_t max_event_streams = 64;
  std::size_t max_connections_per_client = 128;
  std::chrono::milliseconds idle_timeout{30000};  // a keep-alive connection with no new request is closed
  // Once a request has begun it must arrive whole within read_timeout, and every response (every chunk of a stream)
  // must be taken within write_timeout: a client sending or reading a byte now and then (slowloris) is cut off.
  std::chrono::milliseconds read_timeout{10000};
  std::chrono::milliseconds write_timeout{10000};
  std::size_t max_body_bytes = 1 << 20;
};

// HTTP/1.1 over Boost.Beast (the only file that includes it): one thread per connection with blocking I/O, which
// suits a dashboard's few clients and long-lived event streams; the accepting thread also cuts off connections whose
// read or write runs past its deadline. Requests go to `handler` as plain HttpRequests.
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
