#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mission/http/http_message.hpp"

namespace vantage::mission::http {

using PathParams = std::map<std::string, std::string>;
using Handler = std::function<HttpResponse(const HttpRequest&, const PathParams&)>;

// Resource routes like "/v1/missions/{id}/scans": literal segments match exactly, "{name}" segments match any one
// non-empty segment and are handed to the handler. An unknown path is 404; a known path with another method is 405.
class Router {
 public:
  void Add(std::string method, const std::string& pattern, Handler handler);
  // Whether some route's pattern matches the path (whatever its method).
  bool Matches(const std::string& path) const;
  HttpResponse Dispatch(const HttpRequest& request) const;

 private:
  struct Route {
    std::string method;
    std::vector<std::string> segments;
    Handler handler;
  };
  std::vector<Route> routes_;
};

std::vector<std::string> SplitPath(const std::string& path);

}  // namespace vantage::mission::http
