#include "mission/http/http_stack.hpp"

#include "mission/http/rest_api.hpp"

namespace vantage::mission::http {

HttpStack::HttpStack(HttpStackSettings settings, const auth::Authenticator& authenticator, Store& store,
                     const ChangeNotifier& notifier, FleetService& fleet)
    : map_(store, settings.map),
      static_files_(settings.web_dir),
      gateway_(router_, authenticator, static_files_),
      server_(settings.server, [this](const HttpRequest& request) { return gateway_.Handle(request); }) {
  AddRestRoutes(router_, store, notifier, fleet, map_, settings.events);
}

}  // namespace vantage::mission::http
