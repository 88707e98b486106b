#include "mission/http/router.hpp"

#include <optional>

#include "mission/http/json_error.hpp"

namespace vantage::mission::http {
namespace {

std::optional<PathParams> Match(const std::vector<std::string>& pattern, const std::vector<std::string>& segments) {
  if (pattern.size() != segments.size()) return std::nullopt;
  PathParams params;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const std::string& expected = pattern[i];
    if (expected.size() > 2 && expected.front() == '{' && expected.back() == '}') {
      params[expected.substr(1, expected.size() - 2)] = segments[i];
    } else if (expected != segments[i]) {
      return std::nullopt;
    }
  }
  return params;
}

}  // namespace

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = path.find('/', start);
    const std::string segment = path.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!segment.empty()) segments.push_back(segment);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return segments;
}

void Router::Add(std::string method, const std::string& pattern, Handler handler) {
  routes_.push_back(Route{std::move(method), SplitPath(pattern), std::move(handler)});
}

bool Router::Matches(const std::string& path) const {
  const std::vector<std::string> segments = SplitPath(path);
  for (const Route& route : routes_) {
    if (Match(route.segments, segments)) return true;
  }
  return false;
}

HttpResponse Router::Dispatch(const HttpRequest& request) const {
  const std::vector<std::string> segments = SplitPath(request.path);
  std::string allowed;
  for (const Route& route : routes_) {
    std::optional<PathParams> params = Match(route.segments, segments);
    if (!params) continue;
    if (route.method == request.method) return route.handler(request, *params);
    allowed += (allowed.empty() ? "" : ", ") + route.method;
  }
  if (allowed.empty()) return ErrorResponse(404, "NOT_FOUND", "no resource at " + request.path);
  HttpResponse response =
      ErrorResponse(405, "METHOD_NOT_ALLOWED", request.method + " is not allowed on " + request.path);
  response.headers.emplace_back("Allow", allowed);
  return response;
}

}  // namespace vantage::mission::http
