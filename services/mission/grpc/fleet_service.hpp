#pragma once

#include "mission/grpc/fleet_operations.hpp"
#include "vantage/auth/authenticator.hpp"
#include "vantage/v1/fleet.grpc.pb.h"

namespace vantage::mission {

// The operators' gRPC API: every method needs an operator's or an admin's token, then does what FleetOperations
// does. The one exception is AbortMission, which a robot may call for a mission of its own (the agent ends a mission
// it cannot carry out).
class FleetService final : public v1::Fleet::Service {
 public:
  FleetService(FleetOperations& operations, const auth::Authenticator& authenticator);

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
  // OK for an operator's or admin's call; else UNAUTHENTICATED or PERMISSION_DENIED.
  grpc::Status CheckOperator(const grpc::ServerContext& context) const;

  FleetOperations& operations_;
  const auth::Authenticator& authenticator_;
};

}  // namespace vantage::mission
