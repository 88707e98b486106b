// vantage-ctl: a small fleet tool over the Fleet and Admin gRPC APIs, used by `make demo` and the integration test,
// and handy for operators: list robots, create, watch and abort missions; for admins: make and revoke tokens. Every
// call carries the ctl's bearer token (--token-file, or env VANTAGE_TOKEN).
#include <chrono>
#include <iostream>
#include <optional>
#include <thread>

#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>

#include "ctl_calls.hpp"
#include "thermal_commands.hpp"
#include "token_commands.hpp"
#include "vantage/auth/grpc_auth.hpp"
#include "vantage/auth/secret.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/enum_words.hpp"
#include "vantage/v1/fleet.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/planes_files.hpp"
#include "vantage/wire/ply.hpp"

namespace vantage {
namespace {

bool Terminal(v1::MissionState state) {
  return state == v1::MISSION_STATE_COMPLETED || state == v1::MISSION_STATE_ABORTED ||
         state == v1::MISSION_STATE_FAILED;
}

int ListRobots(v1::Fleet::Stub& fleet, const std::string& token) {
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(10));
  v1::ListRobotsResponse response;
  const grpc::Status status = fleet.ListRobots(&context, {}, &response);
  if (!status.ok()) return Fail("ListRobots", status);
  for (const v1::Robot& robot : response.robots()) {
    std::cout << robot.robot_id() << "  " << robot.name() << "  " << robot.status() << "  " << robot.last_seen_at()
              << "\n";
  }
  return 0;
}

// Waits until a robot with this name has registered, for up to `timeout_s`, retrying while the service starts.
std::string WaitForRobot(v1::Fleet::Stub& fleet, const std::string& token, const std::string& name, double timeout_s) {
  const auto deadline = In(timeout_s);
  while (std::chrono::system_clock::now() < deadline) {
    grpc::ClientContext context;
    auth::AttachToken(context, token);
    context.set_deadline(In(5));
    v1::ListRobotsResponse response;
    if (fleet.ListRobots(&context, {}, &response).ok()) {
      for (const v1::Robot& robot : response.robots()) {
        if (robot.name() == name) return robot.robot_id();
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  return {};
}

int CreateMission(v1::Fleet::Stub& fleet, const std::string& token, const Flags& flags) {
  // The words people type ("bimbot", "ndt"), checked before waiting for a robot; the mission service checks the rest.
  const std::optional<v1::PlannerStrategy> strategy = v1::EnumFromWord<v1::PlannerStrategy>(flags.Get("strategy"));
  if (!strategy) {
    std::cerr << "vantage-ctl: unknown --strategy '" << flags.Get("strategy")
              << "' (known: " << v1::EnumWords<v1::PlannerStrategy>() << ")\n";
    return 2;
  }
  const std::optional<v1::RegistrationMethod> method =
      v1::EnumFromWord<v1::RegistrationMethod>(flags.Get("registration"));
  if (!method) {
    std::cerr << "vantage-ctl: unknown --registration '" << flags.Get("registration")
              << "' (known: " << v1::EnumWords<v1::RegistrationMethod>() << ")\n";
    return 2;
  }
  std::string robot_id = flags.Get("robot-id");
  if (robot_id.empty()) robot_id = WaitForRobot(fleet, token, flags.Get("robot-name"), flags.GetDouble("timeout-s"));
  if (robot_id.empty()) {
    std::cerr << "vantage-ctl: no robot named '" << flags.Get("robot-name") << "' registered within "
              << flags.Get("timeout-s") << " s\n";
    return 1;
  }
  v1::CreateMissionRequest request;
  request.set_robot_id(robot_id);
  request.set_name(flags.Get("name"));
  v1::PlannerSettings& planner = *request.mutable_settings()->mutable_planner();
  planner.set_max_scans(static_cast<std::uint32_t>(flags.GetInt("max-scans")));
  planner.set_resolution_m(flags.GetDouble("resolution-m"));
  request.mutable_settings()->set_planner_strategy(*strategy);
  if (!flags.Get("mep-phase").empty()) request.mutable_settings()->set_mep_phase(flags.GetBool("mep-phase"));
  request.mutable_settings()->set_registration_method(*method);
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(10));
  v1::Mission mission;
  const grpc::Status status = fleet.CreateMission(&context, request, &mission);
  if (!status.ok()) return Fail("CreateMission", status);
  std::cout << mission.mission_id() << "\n";
  return 0;
}

// Streams the mission's events as progress lines until it ends; reconnects (from the last event seen) when the
// mission service restarts. Exit code 0 only for a completed mission.
int Watch(v1::Fleet::Stub& fleet, const std::string& token, const Flags& flags) {
  const std::string mission_id = flags.Get("mission");
  const auto deadline = In(flags.GetDouble("timeout-s"));
  std::int64_t last_event = 0;
  v1::MissionState state = v1::MISSION_STATE_UNSPECIFIED;
  while (std::chrono::system_clock::now() < deadline) {
    grpc::ClientContext context;
    auth::AttachToken(context, token);
    context.set_deadline(deadline);
    v1::WatchMissionRequest request;
    request.set_mission_id(mission_id);
    request.set_after_event_id(last_event);
    auto reader = fleet.WatchMission(&context, request);
    v1::MissionEvent event;
    while (reader->Read(&event)) {
      last_event = event.event_id();
      if (event.state() != v1::MISSION_STATE_UNSPECIFIED) state = event.state();
      std::cout << "[" << event.created_at() << "] " << event.type() << " " << event.json() << std::endl;
    }
    const grpc::Status status = reader->Finish();
    if (Terminal(state)) break;
    if (status.error_code() == grpc::StatusCode::NOT_FOUND ||
        status.error_code() == grpc::StatusCode::INVALID_ARGUMENT) {
      return Fail("WatchMission", status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  std::cout << "mission " << mission_id << " " << v1::MissionState_Name(state) << std::endl;
  return state == v1::MISSION_STATE_COMPLETED ? 0 : 1;
}

// Prints a response as one JSON line (proto field names), for scripts.
int PrintJson(const std::string& what, const grpc::Status& status, const google::protobuf::Message& message) {
  if (!status.ok()) return Fail(what, status);
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  std::cout << json << "\n";
  return 0;
}

// The read-only queries: one request, one JSON answer.
int Query(v1::Fleet::Stub& fleet, const std::string& token, const std::string& command, const Flags& flags) {
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(30));
  v1::GetMissionRequest mission;
  mission.set_mission_id(flags.Get("mission"));
  if (command == "robot") {
    v1::GetRobotRequest request;
    request.set_robot_id(flags.Get("robot-id"));
    v1::Robot response;
    return PrintJson("GetRobot", fleet.GetRobot(&context, request, &response), response);
  }
  if (command == "missions") {
    v1::ListMissionsRequest request;
    request.set_robot_id(flags.Get("robot-id"));
    v1::ListMissionsResponse response;
    return PrintJson("ListMissions", fleet.ListMissions(&context, request, &response), response);
  }
  if (command == "mission") {
    v1::Mission response;
    return PrintJson("GetMission", fleet.GetMission(&context, mission, &response), response);
  }
  if (command == "scans") {
    v1::ListScansResponse response;
    return PrintJson("ListScans", fleet.ListScans(&context, mission, &response), response);
  }
  if (command == "planes") {
    // planes.json, as the REST API answers it and vantage-eval writes it.
    v1::PlaneModel response;
    const grpc::Status status = fleet.GetPlanes(&context, mission, &response);
    if (!status.ok()) return Fail("GetPlanes", status);
    std::cout << PlanesJson(response);
    return 0;
  }
  v1::ListPlansResponse response;
  return PrintJson("ListPlans", fleet.ListPlans(&context, mission, &response), response);
}

// The mission's registered cloud (mission frame, voxel-downsampled by the service) as a binary PLY.
int Export(v1::Fleet::Stub& fleet, const std::string& token, const Flags& flags) {
  const std::string out = flags.Get("out");
  if (out.empty()) {
    std::cerr << "vantage-ctl: export needs --out FILE.ply\n";
    return 2;
  }
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(600));
  v1::ExportCloudRequest request;
  request.set_mission_id(flags.Get("mission"));
  request.set_voxel_m(flags.GetDouble("voxel-m"));
  auto reader = fleet.ExportCloud(&context, request);
  PointCloud cloud;
  v1::PackedCloud chunk;
  while (reader->Read(&chunk)) Append(cloud, UnpackCloud(chunk));
  const grpc::Status status = reader->Finish();
  if (!status.ok()) return Fail("ExportCloud", status);
  WritePly(out, cloud, "vantage mission " + request.mission_id() + ", mission frame");
  std::cout << "{\"points\":" << cloud.size() << ",\"file\":\"" << out << "\"}\n";
  return 0;
}

int Abort(v1::Fleet::Stub& fleet, const std::string& token, const Flags& flags) {
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(10));
  v1::GetMissionRequest request;
  request.set_mission_id(flags.Get("mission"));
  v1::Mission mission;
  const grpc::Status status = fleet.AbortMission(&context, request, &mission);
  if (!status.ok()) return Fail("AbortMission", status);
  std::cout << mission.mission_id() << " " << v1::MissionState_Name(mission.state()) << "\n";
  return 0;
}

}  // namespace
}  // namespace vantage

int main(int argc, char** argv) {
  using vantage::FlagSpec;
  const std::string command = argc > 1 && argv[1][0] != '-' ? argv[1] : "";
  const std::string subcommand = command == "token" && argc > 2 && argv[2][0] != '-' ? argv[2] : "";
  const int words = (command.empty() ? 0 : 1) + (subcommand.empty() ? 0 : 1);
  const vantage::Flags flags(
      argc - words, argv + words,
      "vantage-ctl COMMAND [options]: a fleet tool over Vantage's Fleet gRPC API.\n"
      "Commands: robots | create-mission | watch | abort (progress lines);\n"
      "          robot | missions | mission | scans | plans | planes (one JSON line each) | export (a PLY file);\n"
      "          calibrate (a calibration mission for --robot-name/--robot-id, prints its reprojection error) |\n"
      "          calibration (the robot's stored calibration) | thermal (the mission's thermal files into --out-dir);\n"
      "          token create|list|revoke (admin: bearer tokens; create prints the secret, or writes it to --out).\n"
      "The ctl's own token: --token-file FILE, or env VANTAGE_TOKEN.",
      {
          FlagSpec{"fleet", "127.0.0.1:50060", "address of the mission service's Fleet API", "VANTAGE_FLEET"},
          FlagSpec{"robot-id", "", "create-mission/robot/missions: the robot's id", ""},
          FlagSpec{"robot-name", "sim-1",
                   "create-mission: wait for a robot of this name when no id is given; token create: the robot token's "
                   "robot",
                   ""},
          FlagSpec{"name", "demo", "create-mission: the mission's name", ""},
          FlagSpec{"max-scans", "30", "create-mission: a hard cap on the number of scans", ""},
          FlagSpec{"resolution-m", "0.4", "create-mission: occupancy map resolution of the structural phase", ""},
          FlagSpec{"strategy", "vantage", "create-mission: next-best-view strategy: vantage, bimbot or random", ""},
          FlagSpec{"mep-phase", "",
                   "create-mission: true/false: follow the structural phase with the MEP phase "
                   "(empty: the mission service's default)",
                   ""},
          FlagSpec{"registration", "icp",
                   "create-mission: how scans are aligned: icp (from odometry) or ndt (from the robot's IMU; for "
                   "bare, symmetric rooms)",
                   ""},
          FlagSpec{"mission", "", "watch/abort/mission/scans/plans/planes: the mission id", ""},
          FlagSpec{"out", "", "export: the PLY file to write; token create: the file for the secret (mode 0600)", ""},
          FlagSpec{"out-dir", "", "thermal: the directory to write thermal.ply, anomalies.json, orthoimages/ into", ""},
          FlagSpec{"voxel-m", "0.01", "export: voxel size of the exported cloud (0: every point)", ""},
          FlagSpec{"timeout-s", "1800", "create-mission: how long to wait for the robot; watch: for the end", ""},
          FlagSpec{"token-file", "", "file holding the ctl's bearer token (else env VANTAGE_TOKEN)",
                   "VANTAGE_TOKEN_FILE"},
          FlagSpec{"role", "", "token create: robot, operator or admin", ""},
          FlagSpec{"expires-in-s", "0", "token create: lifetime in seconds (0: never expires)", ""},
          FlagSpec{"label", "", "token create: what the token is for", ""},
          FlagSpec{"token-id", "", "token revoke: the token's id (from token list)", ""},
      });
  std::string token;
  try {
    token = vantage::auth::SecretFromFileOrEnvironment(flags.Get("token-file"), "VANTAGE_TOKEN");
  } catch (const std::exception& error) {
    std::cerr << "vantage-ctl: " << error.what() << "\n";
    return 2;
  }
  const auto channel = vantage::MakeChannel(flags.Get("fleet"));
  if (command == "token") {
    auto admin = vantage::v1::Admin::NewStub(channel);
    return vantage::TokenCommand(*admin, token, subcommand, flags);
  }
  auto fleet = vantage::v1::Fleet::NewStub(channel);
  if (command == "robots") return vantage::ListRobots(*fleet, token);
  if (command == "create-mission") return vantage::CreateMission(*fleet, token, flags);
  if (command == "watch") return vantage::Watch(*fleet, token, flags);
  if (command == "abort") return vantage::Abort(*fleet, token, flags);
  if (command == "export") return vantage::Export(*fleet, token, flags);
  if (command == "thermal")
    return vantage::WriteThermalFiles(*fleet, token, flags.Get("mission"), flags.Get("out-dir"));
  if (command == "calibrate" || command == "calibration") {
    std::string robot_id = flags.Get("robot-id");
    if (robot_id.empty())
      robot_id = vantage::WaitForRobot(*fleet, token, flags.Get("robot-name"), flags.GetDouble("timeout-s"));
    if (robot_id.empty()) {
      std::cerr << "vantage-ctl: no robot named '" << flags.Get("robot-name") << "' registered\n";
      return 1;
    }
    return command == "calibrate" ? vantage::CalibrateRobot(*fleet, token, flags, robot_id)
                                  : vantage::PrintCalibration(*fleet, token, robot_id);
  }
  if (command == "robot" || command == "missions" || command == "mission" || command == "scans" || command == "plans" ||
      command == "planes") {
    return vantage::Query(*fleet, token, command, flags);
  }
  std::cerr << "vantage-ctl: unknown command '" << command << "'; see --help\n";
  return 2;
}
