#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "mission/grpc/admin_operations.hpp"
#include "mission/grpc/fleet_operations.hpp"
#include "mission/http/event_stream.hpp"
#include "mission/http/http_gateway.hpp"
#include "mission/http/http_server.hpp"
#include "mission/http/map_view.hpp"
#include "mission/http/router.hpp"
#include "mission/http/static_files.hpp"
#include "mission/lib/change_notifier.hpp"
#include "mission/store/store.hpp"
#include "vantage/auth/authenticator.hpp"

namespace vantage::mission::http {

struct HttpStackSettings {
  HttpServerSettings server;
  std::filesystem::path web_dir = "web/dist";
  MapViewSettings map;
  EventStreamSettings events;
};

// The mission service's HTTP side, wired: REST routes over the store and the Fleet and admin operations, bearer auth,
// the dashboard's files, served by the Beast server. Owns them all but the authenticator and the operations; stops
// the server first when destroyed.
class HttpStack {
 public:
  HttpStack(HttpStackSettings settings, const auth::Authenticator& authenticator, Store& store,
            const ChangeNotifier& notifier, FleetOperations& fleet, AdminOperations& admin);
  ~HttpStack() { server_.Stop(); }
  int Start() { return server_.Start(); }
  void Stop() { server_.Stop(); }

 private:
  MapView map_;
  Router router_;
  Router admin_router_;
  StaticFiles static_files_;
  HttpGateway gateway_;
  HttpServer server_;
};

}  // namespace vantage::mission::http
