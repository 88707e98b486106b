#pragma once

#include "mission/grpc/fleet_operations.hpp"
#include "mission/http/event_stream.hpp"
#include "mission/http/map_view.hpp"
#include "mission/http/router.hpp"
#include "mission/lib/change_notifier.hpp"
#include "mission/store/store.hpp"

namespace vantage::mission::http {

// The REST resources under /v1, a thin binding: robots, missions and their scans and plans answer through the
// Fleet operations the gRPC service calls (same validation, same errors), the map through MapView, events through
// the stream.
//   GET  /v1/robots                 GET /v1/robots/{id}
//   GET  /v1/missions[?robot_id=]   POST /v1/missions {"robot_id", "name", "settings"}   GET /v1/missions/{id}
//   POST /v1/missions/{id}/abort    GET /v1/missions/{id}/scans
//   GET  /v1/missions/{id}/plans    the latest plan (path, top candidates) and every plan's figures
//   GET  /v1/missions/{id}/map?max_points=N&voxel_m=V   the decimated combined map (EncodeMap's format)
//   GET  /v1/missions/{id}/planes  the structural planes as planes.json (services/common/wire/planes_files.hpp)
//   GET  /v1/missions/{id}/events[?after=N]            Server-Sent Events
void AddRestRoutes(Router& router, Store& store, const ChangeNotifier& notifier, FleetOperations& fleet, MapView& map,
                   EventStreamSettings event_settings = {});

// A message as a REST body: proto field names, zeros and empty lists printed (a client need not know defaults).
std::string RestJson(const google::protobuf::Message& message);

}  // namespace vantage::mission::http
