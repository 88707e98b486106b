#include "mission/http/http_server.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <list>
#include <mutex>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "mission/http/json_error.hpp"
#include "mission/http/request_target.hpp"

namespace vantage::mission::http {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using tcp = asio::ip::tcp;

// Waits until the socket has data (or the peer closed it); false on timeout.
bool WaitReadable(int fd, std::chrono::milliseconds timeout) {
  pollfd entry{fd, POLLIN, 0};
  return ::poll(&entry, 1, static_cast<int>(timeout.count())) > 0;
}

tcp::endpoint ParseEndpoint(const std::string& address) {
  const std::size_t colon = address.rfind(':');
  if (colon == std::string::npos) throw std::runtime_error("listen address '" + address + "' has no port");
  std::string host = address.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  return tcp::endpoint(asio::ip::make_address(host), static_cast<unsigned short>(std::stoi(address.substr(colon + 1))));
}

using Clock = std::chrono::steady_clock;

}  // namespace

struct HttpServer::Impl {
  // A connection's socket and its current deadline. The accepting thread cuts a connection whose read or write
  // outlives its deadline by shutting the socket down, which ends the blocking call; `mutex` keeps that from hitting
  // a socket already closed (its descriptor may be another file's by then).
  struct Connection {
    tcp::socket socket;
    std::string client;  // the remote address
    std::thread thread;
    std::atomic<bool> done{false};
    std::mutex mutex;
    bool closed = false;
    std::optional<Clock::time_point> deadline;
    const char* deadline_for = "";
    explicit Connection(tcp::socket accepted, std::string remote)
        : socket(std::move(accepted)), client(std::move(remote)) {}

    void SetDeadline(std::chrono::milliseconds within, const char* what) {
      std::lock_guard lock(mutex);
      deadline = Clock::now() + within;
      deadline_for = what;
    }
    void ClearDeadline() {
      std::lock_guard lock(mutex);
      deadline.reset();
    }
    // What ran late when it cut the connection off; null when it did not.
    const char* CutIfOverdue(Clock::time_point now) {
      std::lock_guard lock(mutex);
      if (closed || !deadline || now < *deadline) return nullptr;
      ::shutdown(socket.native_handle(), SHUT_RDWR);
      deadline.reset();
      return deadline_for;
    }
    void Close() {
      std::lock_guard lock(mutex);
      beast::error_code error;
      socket.shutdown(tcp::socket::shutdown_both, error);
      socket.close(error);
      closed = true;
    }
  };

  HttpServerSettings settings;
  RequestHandler handler;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::thread accept_thread;
  std::atomic<bool> stopping{false};
  std::mutex connections_mutex;
  std::list<std::shared_ptr<Connection>> connections;
  std::atomic<std::size_t> event_streams{0};

  void AcceptLoop() {
    while (!stopping.load()) {
      const bool pending = WaitReadable(acceptor.native_handle(), std::chrono::milliseconds(100));
      CutOverdue();
      if (!pending) continue;
      beast::error_code error;
      tcp::socket socket(io);
      acceptor.accept(socket, error);
      if (error) continue;
      const tcp::endpoint remote = socket.remote_endpoint(error);
      const std::string client = error ? std::string("?") : remote.address().to_string();
      std::lock_guard lock(connections_mutex);
      ReapFinished();
      if (connections.size() >= settings.max_connections) {
        RefuseBusy(socket, "too many open connections; try again");
        continue;
      }
      const auto from_client = static_cast<std::size_t>(std::count_if(
          connections.begin(), connections.end(), [&](const auto& open) { return open->client == client; }));
      if (from_client >= settings.max_connections_per_client) {
        spdlog::warn("event=http_refused client={} reason=\"{} connections from this address\"", client, from_client);
        RefuseBusy(socket, "too many open connections from this address; try again");
        continue;
      }
      auto connection = std::make_shared<Connection>(std::move(socket), client);
      connection->thread = std::thread([this, connection] {
        Serve(*connection);
        connection->Close();
        connection->done.store(true);
      });
      connections.push_back(std::move(connection));
    }
  }

  void CutOverdue() {
    const Clock::time_point now = Clock::now();
    std::lock_guard lock(connections_mutex);
    for (const auto& connection : connections) {
      if (const char* late = connection->CutIfOverdue(now)) {
        spdlog::warn("event=http_timeout client={} reason=\"{}\"", connection->client, late);
      }
    }
  }

  void ReapFinished() {
    for (auto it = connections.begin(); it != connections.end();) {
      if ((*it)->done.load()) {
        (*it)->thread.join();
        it = connections.erase(it);
      } else {
        ++it;
      }
    }
  }

  void RefuseBusy(tcp::socket& socket, const std::string& why) {
    const HttpResponse busy = ErrorResponse(503, "UNAVAILABLE", why);
    bhttp::response<bhttp::string_body> response{bhttp::status::service_unavailable, 11};
    response.set(bhttp::field::content_type, busy.content_type);
    response.keep_alive(false);
    response.body() = busy.body;
    response.prepare_payload();
    beast::error_code error;
    bhttp::write(socket, response, error);
    socket.shutdown(tcp::socket::shutdown_both, error);
  }

  void Serve(Connection& connection) {
    tcp::socket& socket = connection.socket;
    beast::flat_buffer buffer;
    beast::error_code error;
    while (!stopping.load()) {
      if (buffer.size() == 0 && !WaitReadable(socket.native_handle(), settings.idle_timeout)) break;
      bhttp::request_parser<bhttp::string_body> parser;
      parser.body_limit(settings.max_body_bytes);
      connection.SetDeadline(settings.read_timeout, "the request did not arrive within the read timeout");
      bhttp::read(socket, buffer, parser, error);
      connection.ClearDeadline();
      if (error == bhttp::error::body_limit) {
        WriteResponse(connection, ErrorResponse(413, "RESOURCE_EXHAUSTED", "the request body is too large"), false, 11);
        break;
      }
      if (error == bhttp::error::header_limit) {
        WriteResponse(connection, ErrorResponse(431, "RESOURCE_EXHAUSTED", "the request's header is too large"), false,
                      11);
        break;
      }
      // A request that is not HTTP/1.1 gets told so; a client that left (end of stream, a cut) gets nothing.
      if (error && error.category() == bhttp::make_error_code(bhttp::error::bad_method).category() &&
          error != bhttp::error::end_of_stream && error != bhttp::error::partial_message) {
        WriteResponse(connection, ErrorResponse(400, "INVALID_ARGUMENT", "the request is not valid HTTP/1.1"), false,
                      11);
        break;
      }
      if (error) break;
      const bhttp::request<bhttp::string_body>& message = parser.get();
      const bool keep_alive = message.keep_alive();
      HttpResponse response = Respond(message);
      if (response.stream) {
        if (event_streams.fetch_add(1) >= settings.max_event_streams) {
          WriteResponse(connection, ErrorResponse(503, "UNAVAILABLE", "too many event streams open; try again"), false,
                        message.version());
        } else {
          Stream(connection, response, message.version());
        }
        event_streams.fetch_sub(1);
        break;
      }
      if (!WriteResponse(connection, response, keep_alive, message.version()) || !keep_alive) break;
    }
  }

  HttpResponse Respond(const bhttp::request<bhttp::string_body>& message) {
    const auto started = std::chrono::steady_clock::now();
    std::optional<HttpRequest> request =
        ParseTarget(std::string_view(message.target().data(), message.target().size()));
    HttpResponse response;
    if (!request) {
      response = ErrorResponse(400, "INVALID_ARGUMENT", "the request target is malformed");
    } else {
      request->method = std::string(message.method_string());
      request->authorization = std::string(message[bhttp::field::authorization]);
      request->last_event_id = std::string(message["Last-Event-ID"]);
      request->content_type = std::string(message[bhttp::field::content_type]);
      request->body = message.body();
      try {
        response = handler(*request);
      } catch (const std::exception& failure) {
        spdlog::error("event=http_error path={} reason=\"{}\"", request->path, failure.what());
        response = ErrorResponse(500, "INTERNAL", "internal error (see the mission service's log)");
      }
    }
    const double elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    // The token never reaches the log; the path does, as ids are not secrets.
    spdlog::log(response.status >= 400 ? spdlog::level::info : spdlog::level::debug,
                "event=http_request method={} path={} status={} ms={:.1f}", std::string(message.method_string()),
                request ? request->path : std::string("?"), response.status, elapsed_ms);
    return response;
  }

  static void SetHead(bhttp::response_header<>& head, const HttpResponse& response) {
    head.set(bhttp::field::server, "vantage-mission");
    head.set(bhttp::field::content_type, response.content_type);
    head.set("X-Content-Type-Options", "nosniff");
    for (const auto& [name, value] : response.headers) head.set(name, value);
  }

  bool WriteResponse(Connection& connection, const HttpResponse& response, bool keep_alive, unsigned version) {
    bhttp::response<bhttp::string_body> message{static_cast<bhttp::status>(response.status), version};
    SetHead(message, response);
    message.keep_alive(keep_alive);
    message.body() = response.body;
    message.prepare_payload();
    beast::error_code error;
    connection.SetDeadline(settings.write_timeout, "the response was not taken within the write timeout");
    bhttp::write(connection.socket, message, error);
    connection.ClearDeadline();
    return !error;
  }

  // A chunked body written as the handler produces it; the connection closes when it ends.
  void Stream(Connection& connection, const HttpResponse& response, unsigned version) {
    tcp::socket& socket = connection.socket;
    bhttp::response<bhttp::empty_body> head{static_cast<bhttp::status>(response.status), version};
    SetHead(head, response);
    head.keep_alive(false);
    head.chunked(true);
    bhttp::response_serializer<bhttp::empty_body> serializer{head};
    beast::error_code error;
    connection.SetDeadline(settings.write_timeout, "the stream's head was not taken within the write timeout");
    bhttp::write_header(socket, serializer, error);
    connection.ClearDeadline();
    if (error) return;
    const ChunkWriter write = [&](std::string_view piece) {
      if (stopping.load() || error) return false;
      if (piece.empty()) return true;
      connection.SetDeadline(settings.write_timeout, "an event was not taken within the write timeout");
      asio::write(socket, bhttp::make_chunk(asio::const_buffer(piece.data(), piece.size())), error);
      connection.ClearDeadline();
      return !error;
    };
    try {
      response.stream(write);
    } catch (const std::exception& failure) {
      spdlog::error("event=http_stream_error reason=\"{}\"", failure.what());
    }
    if (error) return;
    connection.SetDeadline(settings.write_timeout, "the stream's end was not taken within the write timeout");
    asio::write(socket, bhttp::make_chunk_last(), error);
    connection.ClearDeadline();
  }
};

HttpServer::HttpServer(HttpServerSettings settings, RequestHandler handler) : impl_(std::make_unique<Impl>()) {
  impl_->settings = std::move(settings);
  impl_->handler = std::move(handler);
}

HttpServer::~HttpServer() { Stop(); }

int HttpServer::Start() {
  const tcp::endpoint endpoint = ParseEndpoint(impl_->settings.listen_address);
  impl_->acceptor.open(endpoint.protocol());
  impl_->acceptor.set_option(asio::socket_base::reuse_address(true));
  beast::error_code error;
  impl_->acceptor.bind(endpoint, error);
  if (error) throw std::runtime_error("cannot listen on " + impl_->settings.listen_address + ": " + error.message());
  impl_->acceptor.listen(asio::socket_base::max_listen_connections);
  const int port = impl_->acceptor.local_endpoint().port();
  impl_->accept_thread = std::thread([this] { impl_->AcceptLoop(); });
  return port;
}

void HttpServer::Stop() {
  if (!impl_ || impl_->stopping.exchange(true)) return;
  if (impl_->accept_thread.joinable()) impl_->accept_thread.join();
  std::lock_guard lock(impl_->connections_mutex);
  // Breaks blocking reads and writes at the socket level; the connection threads then return.
  for (const auto& connection : impl_->connections) {
    const std::lock_guard connection_lock(connection->mutex);
    if (!connection->closed) ::shutdown(connection->socket.native_handle(), SHUT_RDWR);
  }
  for (const auto& connection : impl_->connections) connection->thread.join();
  impl_->connections.clear();
  beast::error_code error;
  impl_->acceptor.close(error);
}

}  // namespace vantage::mission::http
