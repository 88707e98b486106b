#pragma once

#include <string>

#include "mission/http/http_message.hpp"

namespace vantage::mission::http {

// A GET request for the gateway and router tests, with an optional Authorization header.
inline HttpRequest Get(const std::string& path, const std::string& authorization = "") {
  HttpRequest request;
  request.method = "GET";
  request.path = path;
  request.authorization = authorization;
  return request;
}

}  // namespace vantage::mission::http
