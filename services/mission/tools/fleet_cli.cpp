// vantage-fleet: a small operator's client for the Fleet API (create, inspect, watch, abort missions; export the
// combined cloud as PLY), used by hand and by smoke runs.
#include <cstdio>
#include <fstream>
#include <iostream>

#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>

#include "vantage/common/codec.hpp"
#include "vantage/common/grpc_server.hpp"
#include "vantage/v1/fleet.grpc.pb.h"

namespace {

using namespace vantage;

std::string Json(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  return json;
}

int Report(const grpc::Status& status, const google::protobuf::Message* message) {
  if (!status.ok()) {
    std::cerr << "error " << status.error_code() << ": " << status.error_message() << "\n";
    return 1;
  }
  if (message) std::cout << Json(*message) << "\n";
  return 0;
}

void Deadline(grpc::ClientContext& context, int seconds) {
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(seconds));
}

int Usage() {
  std::cerr << "usage: vantage-fleet ADDRESS COMMAND [ARGS]\n"
               "  robots | robot ROBOT_ID | create ROBOT_ID [NAME] [MAX_SCANS] | mission MISSION_ID\n"
               "  missions [ROBOT_ID] | abort MISSION_ID | scans MISSION_ID | plans MISSION_ID\n"
               "  watch MISSION_ID [AFTER_EVENT_ID] | export MISSION_ID OUT.ply [VOXEL_M]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return Usage();
  auto fleet = v1::Fleet::NewStub(MakeChannel(argv[1]));
  const std::string command = argv[2];
  const auto arg = [&](int i, const std::string& fallback = "") { return argc > i ? std::string(argv[i]) : fallback; };
  grpc::ClientContext context;
  if (command == "robots") {
    Deadline(context, 10);
    v1::ListRobotsResponse response;
    return Report(fleet->ListRobots(&context, {}, &response), &response);
  }
  if (command == "robot") {
    Deadline(context, 10);
    v1::GetRobotRequest request;
    request.set_robot_id(arg(3));
    v1::Robot response;
    return Report(fleet->GetRobot(&context, request, &response), &response);
  }
  if (command == "create") {
    Deadline(context, 10);
    v1::CreateMissionRequest request;
    request.set_robot_id(arg(3));
    request.set_name(arg(4, "mission"));
    if (argc > 5) request.mutable_settings()->mutable_planner()->set_max_scans(std::stoul(arg(5)));
    v1::Mission response;
    return Report(fleet->CreateMission(&context, request, &response), &response);
  }
  if (command == "missions") {
    Deadline(context, 10);
    v1::ListMissionsRequest request;
    request.set_robot_id(arg(3));
    v1::ListMissionsResponse response;
    return Report(fleet->ListMissions(&context, request, &response), &response);
  }
  v1::GetMissionRequest mission;
  mission.set_mission_id(arg(3));
  if (command == "mission") {
    Deadline(context, 10);
    v1::Mission response;
    return Report(fleet->GetMission(&context, mission, &response), &response);
  }
  if (command == "abort") {
    Deadline(context, 10);
    v1::Mission response;
    return Report(fleet->AbortMission(&context, mission, &response), &response);
  }
  if (command == "scans") {
    Deadline(context, 30);
    v1::ListScansResponse response;
    return Report(fleet->ListScans(&context, mission, &response), &response);
  }
  if (command == "plans") {
    Deadline(context, 30);
    v1::ListPlansResponse response;
    return Report(fleet->ListPlans(&context, mission, &response), &response);
  }
  if (command == "watch") {
    v1::WatchMissionRequest request;
    request.set_mission_id(arg(3));
    request.set_after_event_id(std::stoll(arg(4, "0")));
    auto reader = fleet->WatchMission(&context, request);
    v1::MissionEvent event;
    while (reader->Read(&event)) std::cout << Json(event) << "\n" << std::flush;
    return Report(reader->Finish(), nullptr);
  }
  if (command == "export") {
    Deadline(context, 600);
    v1::ExportCloudRequest request;
    request.set_mission_id(arg(3));
    request.set_voxel_m(std::stod(arg(5, "0")));
    auto reader = fleet->ExportCloud(&context, request);
    PointCloud cloud;
    v1::PackedCloud chunk;
    while (reader->Read(&chunk)) Append(cloud, UnpackCloud(chunk));
    if (const int failed = Report(reader->Finish(), nullptr)) return failed;
    std::ofstream out(arg(4));
    out << "ply\nformat ascii 1.0\nelement vertex " << cloud.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const Eigen::Vector3d& point : cloud.points) out << point.x() << " " << point.y() << " " << point.z() << "\n";
    std::cout << "{\"points\":" << cloud.size() << ",\"file\":\"" << arg(4) << "\"}\n";
    return out ? 0 : 1;
  }
  return Usage();
}
