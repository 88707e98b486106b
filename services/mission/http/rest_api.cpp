#include "mission/http/rest_api.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <google/protobuf/util/json_util.h>
#include <nlohmann/json.hpp>

#include "mission/http/json_error.hpp"
#include "mission/lib/mission_settings.hpp"
#include "mission/store/proto_json.hpp"
#include "vantage/wire/planes_files.hpp"
#include "vantage/wire/thermal_files.hpp"

namespace vantage::mission::http {
namespace {

HttpResponse JsonBody(const google::protobuf::Message& message, int status = 200) {
  HttpResponse response;
  response.status = status;
  response.body = RestJson(message);
  return response;
}

// Calls one unary Fleet method in-process; a context of its own per call, as gRPC would give.
template <typename Request, typename Response, typename Method>
HttpResponse CallFleet(FleetOperations& fleet, Method method, const Request& request, int status = 200) {
  grpc::ServerContext context;
  Response response;
  const grpc::Status result = (fleet.*method)(&context, &request, &response);
  if (!result.ok()) return ErrorResponse(result);
  return JsonBody(response, status);
}

v1::GetMissionRequest MissionRequest(const PathParams& params) {
  v1::GetMissionRequest request;
  request.set_mission_id(params.at("id"));
  return request;
}

HttpResponse MissionNotFound(const std::string& mission_id) {
  return ErrorResponse(404, "NOT_FOUND", "mission '" + mission_id + "' does not exist");
}

std::optional<double> NumberParameter(const HttpRequest& request, const std::string& name) {
  const auto found = request.query.find(name);
  if (found == request.query.end()) return std::nullopt;
  const std::string& text = found->second;
  double value = NAN;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    throw std::invalid_argument(name + " must be a number, not '" + text + "'");
  }
  return value;
}

HttpResponse Plans(Store& store, const std::string& mission_id) {
  if (!store.GetMission(mission_id)) return MissionNotFound(mission_id);
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
  std::string body = "{\"latest\":";
  const std::optional<StoredPlan> latest = store.LatestPlan(mission_id);
  body.append(latest ? RestJson(latest->plan) : std::string("null"));
  body.append(",\"latest_kind\":");
  body.append((latest ? nlohmann::json(latest->kind) : nlohmann::json()).dump());
  // Every plan's figures without its path and candidates, for the progress curves.
  body.append(",\"history\":[");
  bool first = true;
  for (v1::Plan& plan : store.ListPlans(mission_id)) {
    plan.clear_path();
    plan.clear_top_candidates();
    if (!first) body.push_back(',');
    body.append(RestJson(plan));
    first = false;
  }
  body.append("]}");
  HttpResponse response;
  response.body = std::move(body);
  return response;
}

HttpResponse Map(Store& store, MapView& map, const HttpRequest& request, const std::string& mission_id) {
  const MapViewSettings& settings = map.settings();
  double max_points = settings.default_max_points;
  double voxel_m = settings.default_voxel_m;
  try {
    max_points = NumberParameter(request, "max_points").value_or(max_points);
    voxel_m = NumberParameter(request, "voxel_m").value_or(voxel_m);
  } catch (const std::invalid_argument& error) {
    return ErrorResponse(400, "INVALID_ARGUMENT", error.what());
  }
  if (max_points < 1 || max_points > settings.max_points_limit || max_points != std::floor(max_points)) {
    return ErrorResponse(400, "INVALID_ARGUMENT",
                         "max_points must be a whole number from 1 to " + std::to_string(settings.max_points_limit));
  }
  if (voxel_m < settings.min_voxel_m || voxel_m > 10.0) {
    return ErrorResponse(400, "INVALID_ARGUMENT",
                         "voxel_m must be from " + std::to_string(settings.min_voxel_m) + " to 10 m");
  }
  if (!store.GetMission(mission_id)) return MissionNotFound(mission_id);
  HttpResponse response;
  response.content_type = "application/octet-stream";
  response.body = EncodeMap(*map.Snapshot(mission_id, voxel_m), static_cast<std::uint32_t>(max_points));
  return response;
}

// The planes answer in planes.json's own schema (the file `make demo` writes), not protobuf's JSON mapping.
HttpResponse Planes(FleetOperations& fleet, const std::string& mission_id) {
  v1::GetMissionRequest request;
  request.set_mission_id(mission_id);
  grpc::ServerContext context;
  v1::PlaneModel model;
  const grpc::Status result = fleet.GetPlanes(&context, &request, &model);
  if (!result.ok()) return ErrorResponse(result);
  HttpResponse response;
  response.body = PlanesJson(model);
  return response;
}

// The thermal results as files: what `make demo THERMAL=1` writes into runs/<id>/ (thermal_files.hpp).
enum class ThermalFile { kCloudPly, kAnomaliesJson, kDoorsJson };

HttpResponse Thermal(FleetOperations& fleet, const std::string& mission_id, ThermalFile file) {
  v1::GetMissionRequest request;
  request.set_mission_id(mission_id);
  grpc::ServerContext context;
  v1::ThermalResults results;
  const grpc::Status result = fleet.GetThermal(&context, &request, &results);
  if (!result.ok()) return ErrorResponse(result);
  HttpResponse response;
  switch (file) {
    case ThermalFile::kCloudPly:
      response.content_type = "application/octet-stream";
      response.body = ThermalPly(results.cloud(), "vantage thermal cloud, mission frame, temperature in degC");
      break;
    case ThermalFile::kAnomaliesJson:
      response.body = AnomaliesJson(results);
      break;
    case ThermalFile::kDoorsJson:
      response.body = DoorsJson(results);
      break;
  }
  return response;
}

HttpResponse OrthoimagePng(FleetOperations& fleet, const std::string& mission_id, const std::string& file) {
  const std::string suffix = ".png";
  std::uint32_t plane_id = 0;
  const bool named =
      file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0;
  const char* end = file.data() + file.size() - suffix.size();
  if (!named || std::from_chars(file.data(), end, plane_id).ptr != end) {
    return ErrorResponse(400, "INVALID_ARGUMENT", "an orthoimage is named <plane_id>.png, not '" + file + "'");
  }
  v1::GetMissionRequest request;
  request.set_mission_id(mission_id);
  grpc::ServerContext context;
  v1::ThermalResults results;
  const grpc::Status result = fleet.GetThermal(&context, &request, &results);
  if (!result.ok()) return ErrorResponse(result);
  const v1::Orthoimage* image = FindOrthoimage(results, plane_id);
  if (image == nullptr) {
    return ErrorResponse(404, "NOT_FOUND",
                         "mission '" + mission_id + "' has no orthoimage of plane " + std::to_string(plane_id));
  }
  HttpResponse response;
  response.content_type = "image/png";
  response.body = image->png();
  return response;
}

HttpResponse CreateMission(FleetOperations& fleet, const HttpRequest& request) {
  v1::CreateMissionRequest create;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;  // a misspelt setting is an error, not a silent default
  std::string body;
  try {
    body = EnumNamesFromRestWords(request.body);
  } catch (const std::invalid_argument& error) {
    return ErrorResponse(400, "INVALID_ARGUMENT", error.what());
  }
  const auto parsed = google::protobuf::util::JsonStringToMessage(body, &create, options);
  if (!parsed.ok()) {
    return ErrorResponse(400, "INVALID_ARGUMENT",
                         "the body is not a mission request as JSON: " + std::string(parsed.message()));
  }
  HttpResponse response =
      CallFleet<v1::CreateMissionRequest, v1::Mission>(fleet, &FleetOperations::CreateMission, create, 201);
  return response;
}

}  // namespace

std::string RestJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(message, &json, options).ok()) {
    throw std::runtime_error("cannot print " + message.GetTypeName() + " as JSON");
  }
  return RestWordsFromEnumNames(std::move(json));
}

void AddRestRoutes(Router& router, Store& store, const ChangeNotifier& notifier, FleetOperations& fleet, MapView& map,
                   EventStreamSettings event_settings) {
  router.Add("GET", "/v1/robots", [&fleet](const HttpRequest&, const PathParams&) {
    return CallFleet<v1::ListRobotsRequest, v1::ListRobotsResponse>(fleet, &FleetOperations::ListRobots, {});
  });
  router.Add("GET", "/v1/robots/{id}", [&fleet](const HttpRequest&, const PathParams& params) {
    v1::GetRobotRequest request;
    request.set_robot_id(params.at("id"));
    return CallFleet<v1::GetRobotRequest, v1::Robot>(fleet, &FleetOperations::GetRobot, request);
  });
  router.Add("GET", "/v1/missions", [&fleet](const HttpRequest& http_request, const PathParams&) {
    v1::ListMissionsRequest request;
    if (const auto robot = http_request.query.find("robot_id"); robot != http_request.query.end()) {
      request.set_robot_id(robot->second);
    }
    return CallFleet<v1::ListMissionsRequest, v1::ListMissionsResponse>(fleet, &FleetOperations::ListMissions, request);
  });
  router.Add("POST", "/v1/missions",
             [&fleet](const HttpRequest& request, const PathParams&) { return CreateMission(fleet, request); });
  router.Add("GET", "/v1/missions/{id}", [&fleet](const HttpRequest&, const PathParams& params) {
    return CallFleet<v1::GetMissionRequest, v1::Mission>(fleet, &FleetOperations::GetMission, MissionRequest(params));
  });
  router.Add("POST", "/v1/missions/{id}/abort", [&fleet](const HttpRequest&, const PathParams& params) {
    return CallFleet<v1::GetMissionRequest, v1::Mission>(fleet, &FleetOperations::AbortMission, MissionRequest(params));
  });
  router.Add("GET", "/v1/missions/{id}/scans", [&fleet](const HttpRequest&, const PathParams& params) {
    return CallFleet<v1::GetMissionRequest, v1::ListScansResponse>(fleet, &FleetOperations::ListScans,
                                                                   MissionRequest(params));
  });
  router.Add("GET", "/v1/missions/{id}/plans",
             [&store](const HttpRequest&, const PathParams& params) { return Plans(store, params.at("id")); });
  router.Add("GET", "/v1/missions/{id}/planes",
             [&fleet](const HttpRequest&, const PathParams& params) { return Planes(fleet, params.at("id")); });
  router.Add("GET", "/v1/missions/{id}/thermal", [&fleet](const HttpRequest&, const PathParams& params) {
    return Thermal(fleet, params.at("id"), ThermalFile::kCloudPly);
  });
  router.Add("GET", "/v1/missions/{id}/anomalies", [&fleet](const HttpRequest&, const PathParams& params) {
    return Thermal(fleet, params.at("id"), ThermalFile::kAnomaliesJson);
  });
  router.Add("GET", "/v1/missions/{id}/doors", [&fleet](const HttpRequest&, const PathParams& params) {
    return Thermal(fleet, params.at("id"), ThermalFile::kDoorsJson);
  });
  router.Add("GET", "/v1/missions/{id}/orthoimages/{file}", [&fleet](const HttpRequest&, const PathParams& params) {
    return OrthoimagePng(fleet, params.at("id"), params.at("file"));
  });
  router.Add("GET", "/v1/robots/{id}/calibration", [&fleet](const HttpRequest&, const PathParams& params) {
    v1::GetRobotRequest request;
    request.set_robot_id(params.at("id"));
    return CallFleet<v1::GetRobotRequest, v1::CameraCalibration>(fleet, &FleetOperations::GetCalibration, request);
  });
  router.Add("GET", "/v1/missions/{id}/map", [&store, &map](const HttpRequest& request, const PathParams& params) {
    return Map(store, map, request, params.at("id"));
  });
  router.Add("GET", "/v1/missions/{id}/events",
             [&store, &notifier, event_settings](const HttpRequest& request, const PathParams& params) {
               const std::string& mission_id = params.at("id");
               if (!store.GetMission(mission_id)) return MissionNotFound(mission_id);
               std::string after = request.last_event_id;
               if (const auto found = request.query.find("after"); found != request.query.end()) after = found->second;
               std::int64_t after_event_id = 0;
               if (!after.empty()) {
                 const auto [end, error] = std::from_chars(after.data(), after.data() + after.size(), after_event_id);
                 if (error != std::errc() || end != after.data() + after.size() || after_event_id < 0) {
                   return ErrorResponse(400, "INVALID_ARGUMENT", "the event id to resume after must be a number");
                 }
               }
               return MissionEventStream(store, notifier, mission_id, after_event_id, event_settings);
             });
}

}  // namespace vantage::mission::http
