#include "mission/grpc/fleet_service.hpp"

#include "vantage/auth/grpc_auth.hpp"

namespace vantage::mission {

FleetService::FleetService(FleetOperations& operations, const auth::Authenticator& authenticator)
    : operations_(operations), authenticator_(authenticator) {}

grpc::Status FleetService::CheckOperator(const grpc::ServerContext& context) const {
  return auth::StatusOf(auth::AuthorizeCall(context, authenticator_, {auth::Role::kOperator, auth::Role::kAdmin}));
}

grpc::Status FleetService::AbortMission(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                                        v1::Mission* response) {
  const auth::Authorization authorization =
      auth::AuthorizeCall(*context, authenticator_, {auth::Role::kOperator, auth::Role::kAdmin, auth::Role::kRobot});
  if (!authorization) return auth::StatusOf(authorization);
  if (authorization.caller->role == auth::Role::kRobot) {
    v1::Mission mission;
    const grpc::Status found = operations_.GetMission(context, request, &mission);
    if (!found.ok()) return found;
    if (mission.robot_id() != authorization.caller->robot_id) {
      return grpc::Status(grpc::StatusCode::PERMISSION_DENIED,
                          "mission " + mission.mission_id() + " is not this robot's; a robot ends only its own");
    }
  }
  return operations_.AbortMission(context, request, response);
}

grpc::Status FleetService::ListRobots(grpc::ServerContext* context, const v1::ListRobotsRequest* request,
                                      v1::ListRobotsResponse* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.ListRobots(context, request, response);
}

grpc::Status FleetService::GetRobot(grpc::ServerContext* context, const v1::GetRobotRequest* request,
                                    v1::Robot* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.GetRobot(context, request, response);
}

grpc::Status FleetService::CreateMission(grpc::ServerContext* context, const v1::CreateMissionRequest* request,
                                         v1::Mission* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.CreateMission(context, request, response);
}

grpc::Status FleetService::GetMission(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                                      v1::Mission* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.GetMission(context, request, response);
}

grpc::Status FleetService::ListMissions(grpc::ServerContext* context, const v1::ListMissionsRequest* request,
                                        v1::ListMissionsResponse* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.ListMissions(context, request, response);
}

grpc::Status FleetService::ListScans(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                                     v1::ListScansResponse* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.ListScans(context, request, response);
}

grpc::Status FleetService::ListPlans(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                                     v1::ListPlansResponse* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.ListPlans(context, request, response);
}

grpc::Status FleetService::WatchMission(grpc::ServerContext* context, const v1::WatchMissionRequest* request,
                                        grpc::ServerWriter<v1::MissionEvent>* writer) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.WatchMission(context, request, writer);
}

grpc::Status FleetService::ExportCloud(grpc::ServerContext* context, const v1::ExportCloudRequest* request,
                                       grpc::ServerWriter<v1::PackedCloud>* writer) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.ExportCloud(context, request, writer);
}

grpc::Status FleetService::GetPlanes(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                                     v1::PlaneModel* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.GetPlanes(context, request, response);
}

grpc::Status FleetService::GetThermal(grpc::ServerContext* context, const v1::GetMissionRequest* request,
                                      v1::ThermalResults* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.GetThermal(context, request, response);
}

grpc::Status FleetService::GetCalibration(grpc::ServerContext* context, const v1::GetRobotRequest* request,
                                          v1::CameraCalibration* response) {
  if (grpc::Status refused = CheckOperator(*context); !refused.ok()) return refused;
  return operations_.GetCalibration(context, request, response);
}

}  // namespace vantage::mission
