#include "mission/http/http_stack.hpp"

#include "mission/http/admin_routes.hpp"
#include "mission/http/rest_api.hpp"

namespace vantage::mission::http {

HttpStack::HttpStack(HttpStackSettings settings, const auth::Authenticator& authenticator, Store& store,
                     const ChangeNotifier& notifier, FleetOperations& fleet, AdminOperations& admin)
    : map_(store, settings.map),
      static_files_(settings.web_dir),
      gateway_(router_, admin_router_, authenticator, static_files_),
      server_(settings.server, [this](const HttpRequest& request) { return gateway_.Handle(request); }) {
  AddRestRoutes(router_, store, notifier, fleet, map_, settings.events);
  AddAdminRoutes(admin_router_, admin);
}

}  // namespace vantage::mission::http
