#include "thermal_commands.hpp"
#include "ctl_calls.hpp"
#include "vantage/auth/grpc_auth.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <fmt/format.h>
#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>

#include "vantage/wire/thermal_files.hpp"

namespace vantage {
namespace {

void WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace

int PrintCalibration(v1::Fleet::Stub& fleet, const std::string& token, const std::string& robot_id) {
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(10));
  v1::GetRobotRequest request;
  request.set_robot_id(robot_id);
  v1::CameraCalibration calibration;
  const grpc::Status status = fleet.GetCalibration(&context, request, &calibration);
  if (!status.ok()) return Fail("GetCalibration", status);
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(calibration, &json, options);
  std::cout << json << "\n";
  return 0;
}

int CalibrateRobot(v1::Fleet::Stub& fleet, const std::string& token, const Flags& flags, const std::string& robot_id) {
  v1::CreateMissionRequest request;
  request.set_robot_id(robot_id);
  request.set_name(flags.Get("name") == "demo" ? "calibration" : flags.Get("name"));
  request.mutable_settings()->set_kind(v1::MISSION_KIND_CALIBRATION);
  request.mutable_settings()->mutable_planner()->set_max_scans(1);
  v1::Mission mission;
  {
    grpc::ClientContext context;
    auth::AttachToken(context, token);
    context.set_deadline(In(10));
    const grpc::Status status = fleet.CreateMission(&context, request, &mission);
    if (!status.ok()) return Fail("CreateMission", status);
  }
  std::cerr << "calibration mission " << mission.mission_id() << " for robot " << robot_id << "\n";
  const auto deadline = In(flags.GetDouble("timeout-s"));
  while (std::chrono::system_clock::now() < deadline) {
    grpc::ClientContext context;
    auth::AttachToken(context, token);
    context.set_deadline(In(10));
    v1::GetMissionRequest get;
    get.set_mission_id(mission.mission_id());
    if (fleet.GetMission(&context, get, &mission).ok() &&
        (mission.state() == v1::MISSION_STATE_COMPLETED || mission.state() == v1::MISSION_STATE_FAILED ||
         mission.state() == v1::MISSION_STATE_ABORTED)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  std::cerr << "mission " << mission.mission_id() << " " << v1::MissionState_Name(mission.state()) << ": "
            << mission.stop_reason() << "\n";
  if (mission.state() != v1::MISSION_STATE_COMPLETED) return 1;
  return PrintCalibration(fleet, token, robot_id);
}

int WriteThermalFiles(v1::Fleet::Stub& fleet, const std::string& token, const std::string& mission_id,
                      const std::string& out_dir) {
  if (out_dir.empty()) {
    std::cerr << "vantage-ctl: thermal needs --out-dir DIR\n";
    return 2;
  }
  grpc::ClientContext context;
  auth::AttachToken(context, token);
  context.set_deadline(In(120));
  v1::GetMissionRequest request;
  request.set_mission_id(mission_id);
  v1::ThermalResults results;
  const grpc::Status status = fleet.GetThermal(&context, request, &results);
  if (!status.ok()) return Fail("GetThermal", status);
  const std::filesystem::path dir(out_dir);
  std::filesystem::create_directories(dir / "orthoimages");
  WriteThermalPly((dir / "thermal.ply").string(), results.cloud(),
                  "vantage mission " + mission_id + ", mission frame, temperature in degC");
  WriteFile(dir / "anomalies.json", AnomaliesJson(results));
  WriteFile(dir / "doors.json", DoorsJson(results));
  for (const v1::Orthoimage& image : results.orthoimages()) {
    WriteFile(dir / "orthoimages" / (std::to_string(image.plane_id()) + ".png"), image.png());
  }
  std::cout << fmt::format(
      "{{\"thermal_points\":{},\"anomalies\":{},\"orthoimages\":{},\"doors\":{},\"sensed_structural_share\":{:.4f}}}\n",
      results.cloud().temperature_c_size(), results.anomalies_size(), results.orthoimages_size(), results.doors_size(),
      results.sensed_structural_share());
  return 0;
}

}  // namespace vantage
