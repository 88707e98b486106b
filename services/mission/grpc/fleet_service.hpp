#pragma once

#include <chrono>

#include "mission/lib/change_notifier.hpp"
#include "mission/lib/mission_settings.hpp"
#include "mission/store/store.hpp"
#include "vantage/v1/fleet.grpc.pb.h"

namespace vantage::mission {

struct FleetSettings {
  MissionDefaults defaults;
  std::chrono::milliseconds watch_poll_interval{200};
  double export_voxel_m = 0.01;
  // A caller's voxel_m: a finer one makes every point its own voxel (the whole mission held in the de-duplicating set)
  // and a coordinate over a tiny voxel overflows the voxel key.
  double min_export_voxel_m = 0.005;
  double max_export_voxel_m = 10.0;
  std::uint32_t export_points_per_chunk = 262144;
};

// The operators' API: robots, missions, scans, plans, the live event stream, the combined cloud and the planes.
class FleetService final : public v1::Fleet::Service {
 public:
  FleetService(Store& store, ChangeNotifier& notifier, FleetSettings settings = {});

  grpc::Status ListRobots(grpc::ServerContext* context, const v1::ListRobotsRequest* request,
                          v1::ListRobotsResponse* response) override;
  grpc::Status GetRobot(grpc::ServerContext* context, const v1::GetRobotRequest* request, v1::Robot* response) override;
  grpc::Status CreateMission(grpc::ServerContext* context, const v1::CreateMissionRequest* request,
                             v1::Mission* response) override;
  grpc::Status GetMission(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                          v1::Mission* response) override;
  grpc::Status ListMissions(grpc::ServerContext* context, const v1::ListMissionsRequest* request,
                            v1::ListMissionsResponse* response) override;
  grpc::Status AbortMission(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                            v1::Mission* response) override;
  grpc::Status ListScans(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                         v1::ListScansResponse* response) override;
  grpc::Status ListPlans(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                         v1::ListPlansResponse* response) override;
  grpc::Status WatchMission(grpc::ServerContext* context, const v1::WatchMissionRequest* request,
                            grpc::ServerWriter<v1::MissionEvent>* writer) override;
  grpc::Status ExportCloud(grpc::ServerContext* context, const v1::ExportCloudRequest* request,
                           grpc::ServerWriter<v1::PackedCloud>* writer) override;
  grpc::Status GetPlanes(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                         v1::PlaneModel* response) override;
  grpc::Status GetThermal(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                          v1::ThermalResults* response) override;
  grpc::Status GetCalibration(grpc::ServerContext* context, const v1::GetRobotRequest* request,
                              v1::CameraCalibration* response) override;

 private:
  Store& store_;
  ChangeNotifier& notifier_;
  FleetSettings settings_;
};

}  // namespace vantage::mission
