#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace vantage::mission::http {

// A request as the handlers see it: no Beast types, so routing, auth and the REST binding test without sockets.
struct HttpRequest {
  std::string method;  // "GET", "POST", ...
  std::string path;    // decoded, without the query
  std::map<std::string, std::string> query;
  std::string authorization;  // the Authorization header, "" if absent
  std::string last_event_id;  // the Last-Event-ID header, "" if absent
  std::string content_type;
  std::string body;
};

// Writes one piece of a streamed body; false once the client has gone (or the server stops), so the stream ends.
using ChunkWriter = std::function<bool(std::string_view)>;

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
  // Set for a streamed response (Server-Sent Events): the server sends the head, then calls it with a writer until
  // it returns; `body` is then ignored.
  std::function<void(const ChunkWriter&)> stream;
};

}  // namespace vantage::mission::http
