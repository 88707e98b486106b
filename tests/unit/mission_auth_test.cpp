// Who may call the mission service (issue 12): the gateway, fleet and admin services behind a real gRPC server on a
// loopback port, over a real PostgreSQL, called with no token, a wrong, an expired and a revoked token, another
// robot's token, an operator's token on admin calls. Each refused call gets its code and leaves the database as it
// was (every row of every table compared before and after).
#include <chrono>
#include <cstdio>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include <grpcpp/grpcpp.h>

#include "mission/grpc/admin_service.hpp"
#include "mission/grpc/fleet_service.hpp"
#include "mission/grpc/robot_gateway.hpp"
#include "support/database/store_fixture.hpp"
#include "support/mission_callers.hpp"
#include "support/token_channel.hpp"
#include "vantage/wire/codec.hpp"

namespace vantage::mission {
namespace {

using Code = grpc::StatusCode;

// The stubs of one caller.
struct Client {
  std::unique_ptr<v1::RobotGateway::Stub> robot;
  std::unique_ptr<v1::Fleet::Stub> fleet;
  std::unique_ptr<v1::Admin::Stub> admin;
};

std::chrono::system_clock::time_point In(int seconds) {
  return std::chrono::system_clock::now() + std::chrono::seconds(seconds);
}

class MissionAuthTest : public testing::StoreFixture {
 protected:
  void SetUp() override {
    StoreFixture::SetUp();
    callers_ = std::make_unique<testing::MissionCallers>(*store_);
    robot_a_token_ = callers_->NewToken("robot", "robot-a", &robot_a_record_);
    robot_b_token_ = callers_->NewToken("robot", "robot-b", &robot_b_record_);
    RobotGatewaySettings settings;
    settings.max_long_poll = std::chrono::milliseconds(200);
    gateway_ = std::make_unique<RobotGateway>(*store_, notifier_, callers_->authenticator, settings);
    fleet_operations_ = std::make_unique<FleetOperations>(*store_, notifier_);
    fleet_ = std::make_unique<FleetService>(*fleet_operations_, callers_->authenticator);
    admin_ = std::make_unique<AdminService>(callers_->admin, callers_->authenticator);
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(gateway_.get());
    builder.RegisterService(fleet_.get());
    builder.RegisterService(admin_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(port_, 0);
    mission_a_ = store_->CreateMission(robot_a_record_.robot_id(), "a's mission", {});
  }
  void TearDown() override { server_->Shutdown(In(1)); }

  Client As(const std::string& token) const {
    const auto channel = vantage::testing::TokenChannel(port_, token);
    return {v1::RobotGateway::NewStub(channel), v1::Fleet::NewStub(channel), v1::Admin::NewStub(channel)};
  }

  // Every row of every table the service writes, as text: equal before and after means the call changed nothing.
  std::string Snapshot() const {
    pqxx::connection connection(url_);
    pqxx::work tx(connection);
    std::string rows;
    for (const char* table : {"robots", "missions", "scans", "scan_chunks", "thermal_shots", "events", "tokens"}) {
      rows += std::string(table) + ":" +
              tx.exec1(std::string("SELECT coalesce(string_agg(t::text, '|' ORDER BY t::text), '') FROM ") + table +
                       " t")[0]
                  .as<std::string>() +
              "\n";
    }
    return rows;
  }

  v1::ScanHeader HeaderOfA(const std::string& scan_id, const std::string& robot_id) const {
    v1::ScanHeader header;
    header.set_scan_id(scan_id);
    header.set_robot_id(robot_id);
    header.set_mission_id(mission_a_.mission_id());
    header.set_sequence(1);
    header.set_chunk_count(1);
    header.set_point_count(10);
    header.mutable_odometry_pose()->set_qw(1.0);
    return header;
  }

  static grpc::Status Upload(v1::RobotGateway::Stub& stub, const v1::ScanHeader& header) {
    PointCloud cloud;
    for (int i = 0; i < 10; ++i) cloud.points.emplace_back(1.0 + 0.1 * i, 2.0, 0.5);
    grpc::ClientContext context;
    context.set_deadline(In(10));
    v1::UploadScanResponse response;
    auto writer = stub.UploadScan(&context, &response);
    v1::UploadScanRequest message;
    *message.mutable_header() = header;
    *message.mutable_chunk() = PackCloud(cloud);
    writer->Write(message);
    writer->WritesDone();
    return writer->Finish();
  }

  // One call of every method of the three services, as `client`.
  std::vector<std::pair<std::string, std::function<grpc::Status(Client&)>>> EveryMethod() const {
    const std::string robot_id = robot_a_record_.robot_id();
    const std::string mission_id = mission_a_.mission_id();
    const v1::ScanHeader header = HeaderOfA("scan-probe", robot_id);
    v1::GetMissionRequest mission;
    mission.set_mission_id(mission_id);
    v1::GetRobotRequest robot;
    robot.set_robot_id(robot_id);
    const auto unary = [](auto call) {
      return [call](Client& client) {
        grpc::ClientContext context;
        context.set_deadline(In(5));
        return call(client, context);
      };
    };
    return {
        {"RobotGateway.RegisterRobot", unary([](Client& c, grpc::ClientContext& x) {
           v1::RegisterRobotRequest request;
           request.set_name("robot-a");
           v1::RegisterRobotResponse response;
           return c.robot->RegisterRobot(&x, request, &response);
         })},
        {"RobotGateway.Heartbeat", unary([robot_id](Client& c, grpc::ClientContext& x) {
           v1::HeartbeatRequest request;
           request.set_robot_id(robot_id);
           request.mutable_odometry_pose()->set_qw(1.0);
           v1::HeartbeatResponse response;
           return c.robot->Heartbeat(&x, request, &response);
         })},
        {"RobotGateway.UploadScan", [header](Client& c) { return Upload(*c.robot, header); }},
        {"RobotGateway.NextTask", unary([robot_id](Client& c, grpc::ClientContext& x) {
           v1::NextTaskRequest request;
           request.set_robot_id(robot_id);
           v1::Task response;
           return c.robot->NextTask(&x, request, &response);
         })},
        {"Fleet.ListRobots", unary([](Client& c, grpc::ClientContext& x) {
           v1::ListRobotsResponse response;
           return c.fleet->ListRobots(&x, {}, &response);
         })},
        {"Fleet.GetRobot", unary([robot](Client& c, grpc::ClientContext& x) {
           v1::Robot response;
           return c.fleet->GetRobot(&x, robot, &response);
         })},
        {"Fleet.CreateMission", unary([robot_id](Client& c, grpc::ClientContext& x) {
           v1::CreateMissionRequest request;
           request.set_robot_id(robot_id);
           v1::Mission response;
           return c.fleet->CreateMission(&x, request, &response);
         })},
        {"Fleet.GetMission", unary([mission](Client& c, grpc::ClientContext& x) {
           v1::Mission response;
           return c.fleet->GetMission(&x, mission, &response);
         })},
        {"Fleet.ListMissions", unary([](Client& c, grpc::ClientContext& x) {
           v1::ListMissionsResponse response;
           return c.fleet->ListMissions(&x, {}, &response);
         })},
        {"Fleet.AbortMission", unary([mission](Client& c, grpc::ClientContext& x) {
           v1::Mission response;
           return c.fleet->AbortMission(&x, mission, &response);
         })},
        {"Fleet.ListScans", unary([mission](Client& c, grpc::ClientContext& x) {
           v1::ListScansResponse response;
           return c.fleet->ListScans(&x, mission, &response);
         })},
        {"Fleet.ListPlans", unary([mission](Client& c, grpc::ClientContext& x) {
           v1::ListPlansResponse response;
           return c.fleet->ListPlans(&x, mission, &response);
         })},
        {"Fleet.WatchMission", unary([mission_id](Client& c, grpc::ClientContext& x) {
           v1::WatchMissionRequest request;
           request.set_mission_id(mission_id);
           auto reader = c.fleet->WatchMission(&x, request);
           v1::MissionEvent event;
           while (reader->Read(&event)) {
           }
           return reader->Finish();
         })},
        {"Fleet.ExportCloud", unary([mission_id](Client& c, grpc::ClientContext& x) {
           v1::ExportCloudRequest request;
           request.set_mission_id(mission_id);
           auto reader = c.fleet->ExportCloud(&x, request);
           v1::PackedCloud chunk;
           while (reader->Read(&chunk)) {
           }
           return reader->Finish();
         })},
        {"Fleet.GetPlanes", unary([mission](Client& c, grpc::ClientContext& x) {
           v1::PlaneModel response;
           return c.fleet->GetPlanes(&x, mission, &response);
         })},
        {"Fleet.GetThermal", unary([mission](Client& c, grpc::ClientContext& x) {
           v1::ThermalResults response;
           return c.fleet->GetThermal(&x, mission, &response);
         })},
        {"Fleet.GetCalibration", unary([robot](Client& c, grpc::ClientContext& x) {
           v1::CameraCalibration response;
           return c.fleet->GetCalibration(&x, robot, &response);
         })},
        {"Admin.CreateToken", unary([](Client& c, grpc::ClientContext& x) {
           v1::CreateTokenRequest request;
           request.set_role("admin");
           v1::CreateTokenResponse response;
           return c.admin->CreateToken(&x, request, &response);
         })},
        {"Admin.ListTokens", unary([](Client& c, grpc::ClientContext& x) {
           v1::ListTokensResponse response;
           return c.admin->ListTokens(&x, {}, &response);
         })},
        {"Admin.RevokeToken", unary([this](Client& c, grpc::ClientContext& x) {
           v1::RevokeTokenRequest request;
           request.set_token_id(robot_b_record_.token_id());
           v1::Token response;
           return c.admin->RevokeToken(&x, request, &response);
         })},
    };
  }

  // Calls every method as `token` and expects `code` from each, and the database unchanged.
  void ExpectEveryMethodRefused(const std::string& token, Code code, const std::string& who) {
    Client client = As(token);
    const std::string before = Snapshot();
    for (const auto& [method, call] : EveryMethod()) {
      const grpc::Status status = call(client);
      EXPECT_EQ(status.error_code(), code) << who << " calling " << method << ": " << status.error_message();
    }
    EXPECT_EQ(Snapshot(), before) << who << "'s refused calls changed the database";
  }

  ChangeNotifier notifier_;
  std::unique_ptr<testing::MissionCallers> callers_;
  std::string robot_a_token_, robot_b_token_;
  v1::Token robot_a_record_, robot_b_record_;
  std::unique_ptr<RobotGateway> gateway_;
  std::unique_ptr<FleetOperations> fleet_operations_;
  std::unique_ptr<FleetService> fleet_;
  std::unique_ptr<AdminService> admin_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  v1::Mission mission_a_;
};

TEST_F(MissionAuthTest, EveryMethodRefusesNoTokenAndAWrongOne) {
  EXPECT_EQ(EveryMethod().size(), 4u + 13u + 3u) << "a method of the three services is missing from the table";
  ExpectEveryMethodRefused("", Code::UNAUTHENTICATED, "an anonymous caller");
  ExpectEveryMethodRefused("vtk_" + std::string(64, '0'), Code::UNAUTHENTICATED, "a made-up token");
}

TEST_F(MissionAuthTest, ExpiredAndRevokedTokensAreRefused) {
  v1::Token expiring;
  const std::string expired = callers_->NewToken("operator", "", &expiring);
  {
    pqxx::connection connection(url_);
    pqxx::work tx(connection);
    tx.exec_params("UPDATE tokens SET expires_at = now() - interval '1 second' WHERE token_id = $1",
                   expiring.token_id());
    tx.commit();
  }
  ExpectEveryMethodRefused(expired, Code::UNAUTHENTICATED, "an expired token");

  v1::Token revoking;
  const std::string revoked = callers_->NewToken("admin", "", &revoking);
  v1::RevokeTokenRequest request;
  request.set_token_id(revoking.token_id());
  v1::Token answer;
  ASSERT_TRUE(callers_->admin.RevokeToken(request, answer).ok());
  EXPECT_FALSE(answer.revoked_at().empty());
  ExpectEveryMethodRefused(revoked, Code::UNAUTHENTICATED, "a revoked token");
}

TEST_F(MissionAuthTest, ARobotSpeaksOnlyForItself) {
  Client robot_b = As(robot_b_token_);
  const std::string before = Snapshot();
  const std::string robot_a_id = robot_a_record_.robot_id();
  // Robot b's token, robot a's id in the header (the upload of issue 12's attack), or no id: a's mission is not b's.
  for (const std::string& claimed : {robot_a_id, std::string()}) {
    const grpc::Status upload = Upload(*robot_b.robot, HeaderOfA("scan-by-b", claimed));
    EXPECT_EQ(upload.error_code(), Code::PERMISSION_DENIED)
        << "claimed '" << claimed << "': " << upload.error_message();
  }
  {
    grpc::ClientContext context;
    v1::NextTaskRequest request;
    request.set_robot_id(robot_a_id);
    v1::Task task;
    EXPECT_EQ(robot_b.robot->NextTask(&context, request, &task).error_code(), Code::PERMISSION_DENIED);
  }
  {
    grpc::ClientContext context;
    v1::HeartbeatRequest request;
    request.set_robot_id(robot_a_id);
    request.mutable_odometry_pose()->set_qw(1.0);
    v1::HeartbeatResponse response;
    EXPECT_EQ(robot_b.robot->Heartbeat(&context, request, &response).error_code(), Code::PERMISSION_DENIED);
  }
  {
    // Knowing robot a's name no longer gets its id.
    grpc::ClientContext context;
    v1::RegisterRobotRequest request;
    request.set_name("robot-a");
    v1::RegisterRobotResponse response;
    EXPECT_EQ(robot_b.robot->RegisterRobot(&context, request, &response).error_code(), Code::PERMISSION_DENIED);
    EXPECT_TRUE(response.robot_id().empty());
  }
  {
    // Another robot's mission cannot be ended by it either.
    grpc::ClientContext context;
    v1::GetMissionRequest request;
    request.set_mission_id(mission_a_.mission_id());
    v1::Mission response;
    EXPECT_EQ(robot_b.fleet->AbortMission(&context, request, &response).error_code(), Code::PERMISSION_DENIED);
  }
  EXPECT_EQ(Snapshot(), before);

  // Robot b's own calls go through, and register says who it is.
  grpc::ClientContext context;
  v1::RegisterRobotResponse response;
  ASSERT_TRUE(robot_b.robot->RegisterRobot(&context, {}, &response).ok());
  EXPECT_EQ(response.robot_id(), robot_b_record_.robot_id());
  // Robot a, with no robot id in the header at all, uploads into its mission, stored as robot a's.
  Client robot_a = As(robot_a_token_);
  const grpc::Status own = Upload(*robot_a.robot, HeaderOfA("scan-by-a", ""));
  ASSERT_TRUE(own.ok()) << own.error_message();
  EXPECT_EQ(store_->FindScan("scan-by-a")->header.robot_id(), robot_a_id);
}

TEST_F(MissionAuthTest, RobotsCannotUseFleetOrAdminOperatorsCannotUseAdmin) {
  for (const auto& [token, who] :
       {std::pair{robot_a_token_, "robot a"}, std::pair{callers_->operator_token, "an operator"}}) {
    Client client = As(token);
    const std::string before = Snapshot();
    for (const auto& [method, call] : EveryMethod()) {
      const bool robot = who == std::string("robot a");
      const bool open_to_caller = robot ? method.rfind("RobotGateway.", 0) == 0 || method == "Fleet.AbortMission"
                                        : method.rfind("Fleet.", 0) == 0;
      if (open_to_caller) continue;
      const grpc::Status status = call(client);
      EXPECT_EQ(status.error_code(), Code::PERMISSION_DENIED)
          << who << " calling " << method << ": " << status.error_message();
    }
    EXPECT_EQ(Snapshot(), before) << who;
  }
  // An operator may read the fleet.
  Client operator_client = As(callers_->operator_token);
  grpc::ClientContext context;
  v1::ListRobotsResponse robots;
  ASSERT_TRUE(operator_client.fleet->ListRobots(&context, {}, &robots).ok());
  EXPECT_EQ(robots.robots_size(), 2);
}

TEST_F(MissionAuthTest, AnAdminCreatesListsAndRevokesTokens) {
  Client admin = As(callers_->admin_token);
  v1::CreateTokenResponse created;
  {
    grpc::ClientContext context;
    v1::CreateTokenRequest request;
    request.set_role("robot");
    request.set_robot_name("robot-new");
    request.set_label("bench unit 7");
    request.set_expires_in_s(3600);
    ASSERT_TRUE(admin.admin->CreateToken(&context, request, &created).ok());
  }
  EXPECT_EQ(created.secret().rfind("vtk_", 0), 0u);
  EXPECT_EQ(created.secret().size(), 4u + 64u) << "256 random bits";
  EXPECT_EQ(created.token().role(), "robot");
  EXPECT_EQ(created.token().robot_name(), "robot-new");
  EXPECT_FALSE(created.token().expires_at().empty());
  EXPECT_TRUE(created.token().revoked_at().empty());
  // The robot was registered with its token, and the token is that robot.
  Client robot = As(created.secret());
  {
    grpc::ClientContext context;
    v1::RegisterRobotResponse response;
    ASSERT_TRUE(robot.robot->RegisterRobot(&context, {}, &response).ok());
    EXPECT_EQ(response.robot_id(), created.token().robot_id());
    EXPECT_EQ(store_->GetRobot(response.robot_id())->name(), "robot-new");
  }
  // Only the digest is stored, and the list shows neither it nor the secret.
  {
    pqxx::connection connection(url_);
    pqxx::work tx(connection);
    EXPECT_EQ(tx.exec_params1("SELECT count(*) FROM tokens WHERE digest = $1",
                              auth::HexOf(auth::DigestOf(created.secret())))[0]
                  .as<int>(),
              1);
  }
  v1::ListTokensResponse listed;
  {
    grpc::ClientContext context;
    ASSERT_TRUE(admin.admin->ListTokens(&context, {}, &listed).ok());
  }
  EXPECT_EQ(listed.tokens_size(), 3);  // robot a, robot b, the new one
  const std::string listing = listed.SerializeAsString();
  EXPECT_EQ(listing.find(created.secret()), std::string::npos);
  EXPECT_EQ(listing.find(auth::HexOf(auth::DigestOf(created.secret()))), std::string::npos);

  // Bad requests make nothing.
  const std::string before = Snapshot();
  for (const auto& [role, robot_name] :
       {std::pair{"service", ""}, std::pair{"robot", ""}, std::pair{"operator", "x"}, std::pair{"root", ""}}) {
    grpc::ClientContext context;
    v1::CreateTokenRequest request;
    request.set_role(role);
    request.set_robot_name(robot_name);
    v1::CreateTokenResponse response;
    EXPECT_EQ(admin.admin->CreateToken(&context, request, &response).error_code(), Code::INVALID_ARGUMENT) << role;
    EXPECT_TRUE(response.secret().empty());
  }
  {
    grpc::ClientContext context;
    v1::RevokeTokenRequest request;
    request.set_token_id("00000000-0000-0000-0000-000000000000");
    v1::Token response;
    EXPECT_EQ(admin.admin->RevokeToken(&context, request, &response).error_code(), Code::NOT_FOUND);
  }
  EXPECT_EQ(Snapshot(), before);

  // Revoked: refused within a second (StoredTokens caches an answer for at most 1 s).
  {
    grpc::ClientContext context;
    v1::RevokeTokenRequest request;
    request.set_token_id(created.token().token_id());
    v1::Token response;
    ASSERT_TRUE(admin.admin->RevokeToken(&context, request, &response).ok());
    EXPECT_FALSE(response.revoked_at().empty());
  }
  const auto revoked_at = std::chrono::steady_clock::now();
  grpc::Status status;
  do {
    grpc::ClientContext context;
    v1::RegisterRobotResponse response;
    status = robot.robot->RegisterRobot(&context, {}, &response);
    if (status.error_code() == Code::UNAUTHENTICATED) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  } while (std::chrono::steady_clock::now() - revoked_at < std::chrono::milliseconds(1500));
  const double refused_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - revoked_at).count();
  EXPECT_EQ(status.error_code(), Code::UNAUTHENTICATED);
  EXPECT_LE(refused_after_s, 1.2);
  std::printf("a revoked token was refused over gRPC %.2f s after its revocation\n", refused_after_s);
}

// The cache alone, without a server: a revoked token keeps working at most cache_for, and not after.
TEST_F(MissionAuthTest, StoredTokensForgetARevokedTokenWithinASecond) {
  const StoredTokens tokens(*store_);
  const std::optional<auth::Principal> before = tokens.Authenticate(robot_a_token_);
  ASSERT_TRUE(before.has_value());
  EXPECT_EQ(before->role, auth::Role::kRobot);
  EXPECT_EQ(before->robot_id, robot_a_record_.robot_id());
  EXPECT_EQ(before->token_id, robot_a_record_.token_id());
  ASSERT_TRUE(store_->RevokeToken(robot_a_record_.token_id()).has_value());
  const auto revoked_at = std::chrono::steady_clock::now();
  while (tokens.Authenticate(robot_a_token_) &&
         std::chrono::steady_clock::now() - revoked_at < std::chrono::seconds(3)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double refused_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - revoked_at).count();
  EXPECT_FALSE(tokens.Authenticate(robot_a_token_).has_value());
  EXPECT_LE(refused_after_s, 1.2);
  std::printf("StoredTokens refused a revoked token %.2f s after its revocation\n", refused_after_s);
  EXPECT_FALSE(tokens.Authenticate("").has_value());
  EXPECT_THROW({ const StoredTokens too_long(*store_, {.cache_for = std::chrono::milliseconds(5000)}); },
               std::invalid_argument);
}

}  // namespace
}  // namespace vantage::mission
