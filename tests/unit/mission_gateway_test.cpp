#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <grpcpp/grpcpp.h>

#include "mission/grpc/fleet_service.hpp"
#include "mission/grpc/robot_gateway.hpp"
#include "support/database/store_fixture.hpp"
#include "support/mission_callers.hpp"
#include "support/token_channel.hpp"
#include "vantage/auth/grpc_auth.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::mission {
namespace {

// The gateway and fleet services behind a real gRPC server on a loopback port, over a real database; the robot calls
// with its robot token, the fleet calls with an operator's.
class MissionGatewayTest : public testing::StoreFixture {
 protected:
  void SetUp() override {
    StoreFixture::SetUp();
    callers_ = std::make_unique<testing::MissionCallers>(*store_);
    robot_token_ = callers_->NewToken("robot", "volta-1");
    RobotGatewaySettings settings;
    settings.limits.max_points_per_chunk = 1000;
    settings.limits.max_chunks_per_scan = 16;
    settings.limits.max_bytes_per_scan = 64 * 1024;
    settings.max_long_poll = std::chrono::milliseconds(300);
    gateway_ = std::make_unique<RobotGateway>(*store_, notifier_, callers_->authenticator, settings);
    fleet_operations_ = std::make_unique<FleetOperations>(*store_, notifier_);
    fleet_ = std::make_unique<FleetService>(*fleet_operations_, callers_->authenticator);
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(gateway_.get());
    builder.RegisterService(fleet_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(port, 0);
    robot_api_ = v1::RobotGateway::NewStub(vantage::testing::TokenChannel(port, robot_token_));
    fleet_api_ = v1::Fleet::NewStub(vantage::testing::TokenChannel(port, callers_->operator_token));

    grpc::ClientContext context;
    v1::RegisterRobotRequest request;
    request.set_name("volta-1");
    v1::RegisterRobotResponse response;
    ASSERT_TRUE(robot_api_->RegisterRobot(&context, request, &response).ok());
    robot_id_ = response.robot_id();
    grpc::ClientContext create_context;
    v1::CreateMissionRequest create;
    create.set_robot_id(robot_id_);
    create.set_name("lab");
    ASSERT_TRUE(fleet_api_->CreateMission(&create_context, create, &mission_).ok());
  }

  void TearDown() override { server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1)); }

  long Count(const std::string& sql) {
    pqxx::connection connection(url_);
    pqxx::work tx(connection);
    return tx.exec1(sql)[0].as<long>();
  }
  long RowsOfScan(const std::string& scan_id) {
    return Count("SELECT (SELECT count(*) FROM scans WHERE scan_id = '" + scan_id +
                 "') + (SELECT count(*) FROM scan_chunks WHERE scan_id = '" + scan_id + "')");
  }

  v1::ScanHeader Header(const std::string& scan_id, std::uint32_t chunk_count, std::uint64_t points) const {
    v1::ScanHeader header;
    header.set_scan_id(scan_id);
    header.set_robot_id(robot_id_);
    header.set_mission_id(mission_.mission_id());
    header.set_sequence(1);
    header.set_chunk_count(chunk_count);
    header.set_point_count(points);
    header.mutable_odometry_pose()->set_qw(1.0);
    return header;
  }

  static PointCloud Cloud(int points, double offset) {
    PointCloud cloud;
    for (int i = 0; i < points; ++i) cloud.points.emplace_back(offset + i * 0.01, 2.0, 0.5 + i * 0.001);
    return cloud;
  }

  grpc::Status Upload(const v1::ScanHeader& header, const std::vector<v1::PackedCloud>& chunks,
                      v1::UploadScanResponse& response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    auto writer = robot_api_->UploadScan(&context, &response);
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      v1::UploadScanRequest message;
      if (i == 0) *message.mutable_header() = header;
      message.set_chunk_index(static_cast<std::uint32_t>(i));
      *message.mutable_chunk() = chunks[i];
      if (!writer->Write(message)) break;
    }
    writer->WritesDone();
    return writer->Finish();
  }

  v1::Task NextTask(const std::string& finished_mission_id = "") {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    v1::NextTaskRequest request;
    request.set_robot_id(robot_id_);
    request.set_finished_mission_id(finished_mission_id);
    v1::Task task;
    EXPECT_TRUE(robot_api_->NextTask(&context, request, &task).ok());
    return task;
  }

  ChangeNotifier notifier_;
  std::unique_ptr<testing::MissionCallers> callers_;
  std::string robot_token_;
  std::unique_ptr<RobotGateway> gateway_;
  std::unique_ptr<FleetOperations> fleet_operations_;
  std::unique_ptr<FleetService> fleet_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<v1::RobotGateway::Stub> robot_api_;
  std::unique_ptr<v1::Fleet::Stub> fleet_api_;
  std::string robot_id_;
  v1::Mission mission_;
};

TEST_F(MissionGatewayTest, CreateMissionFillsTheDefaults) {
  const v1::MissionSettings& settings = mission_.settings();
  EXPECT_EQ(mission_.state(), v1::MISSION_STATE_CREATED);
  EXPECT_DOUBLE_EQ(settings.planner().resolution_m(), 0.4);
  EXPECT_DOUBLE_EQ(settings.planner().fov_min_deg(), -60.0);
  EXPECT_DOUBLE_EQ(settings.planner().fov_max_deg(), 90.0);
  EXPECT_DOUBLE_EQ(settings.planner().lambda_per_m(), 0.03);
  EXPECT_EQ(settings.planner().stop_unknown_voxels(), 20u);
  EXPECT_EQ(settings.planner().max_scans(), 30u);
  EXPECT_DOUBLE_EQ(settings.scanner_height_m(), 1.4);
  EXPECT_DOUBLE_EQ(settings.horizontal_step_deg(), 0.25);

  grpc::ClientContext context;
  v1::CreateMissionRequest request;
  request.set_robot_id("00000000-0000-0000-0000-000000000000");
  v1::Mission mission;
  EXPECT_EQ(fleet_api_->CreateMission(&context, request, &mission).error_code(), grpc::StatusCode::NOT_FOUND);

  // An unknown planner strategy is refused at creation, and no mission is made.
  grpc::ClientContext bad_context;
  request.set_robot_id(mission_.robot_id());
  request.mutable_settings()->set_planner_strategy(static_cast<v1::PlannerStrategy>(42));  // unknown to this build
  const grpc::Status refused = fleet_api_->CreateMission(&bad_context, request, &mission);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(refused.error_message().find("unknown planner_strategy 42"), std::string::npos) << refused.error_message();
  EXPECT_EQ(store_->ListMissions(mission_.robot_id()).size(), 1u);
}

TEST_F(MissionGatewayTest, RegisteringARobotIsIdempotentByName) {
  grpc::ClientContext context;
  v1::RegisterRobotRequest request;
  request.set_name("volta-1");
  v1::RegisterRobotResponse response;
  ASSERT_TRUE(robot_api_->RegisterRobot(&context, request, &response).ok());
  EXPECT_EQ(response.robot_id(), robot_id_);
}

TEST_F(MissionGatewayTest, AValidScanIsAcknowledgedOnceDurableAndResendingIsIdempotent) {
  const v1::ScanHeader header = Header("scan-ok", 2, 1500);
  const std::vector<v1::PackedCloud> chunks = {PackCloud(Cloud(800, 0.0)), PackCloud(Cloud(700, 10.0))};
  v1::UploadScanResponse response;
  ASSERT_TRUE(Upload(header, chunks, response).ok());
  EXPECT_TRUE(response.complete());
  EXPECT_EQ(response.chunks_stored(), 2u);
  EXPECT_EQ(Count("SELECT count(*) FROM scans WHERE scan_id = 'scan-ok' AND complete"), 1);

  v1::UploadScanResponse again;
  ASSERT_TRUE(Upload(header, chunks, again).ok());
  EXPECT_TRUE(again.complete());
  EXPECT_EQ(again.chunks_stored(), 2u);
  EXPECT_EQ(RowsOfScan("scan-ok"), 3);
  EXPECT_EQ(Count("SELECT count(*) FROM events WHERE type = 'scan.stored'"), 1);

  grpc::ClientContext context;
  v1::GetMissionRequest request;
  request.set_mission_id(mission_.mission_id());
  v1::ListScansResponse scans;
  ASSERT_TRUE(fleet_api_->ListScans(&context, request, &scans).ok());
  ASSERT_EQ(scans.scans_size(), 1);
  EXPECT_EQ(scans.scans(0).header().point_count(), 1500u);
  EXPECT_FALSE(scans.scans(0).registered());
}

TEST_F(MissionGatewayTest, ATruncatedChunkIsRejectedAndNothingIsStored) {
  std::vector<v1::PackedCloud> chunks = {PackCloud(Cloud(500, 0.0)), PackCloud(Cloud(500, 10.0))};
  chunks[1].set_data(chunks[1].data().substr(0, chunks[1].data().size() / 2));
  v1::UploadScanResponse response;
  const grpc::Status status = Upload(Header("scan-cut", 2, 1000), chunks, response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("chunk 1 of scan scan-cut"), std::string::npos) << status.error_message();
  EXPECT_NE(status.error_message().find("truncated"), std::string::npos) << status.error_message();
  EXPECT_EQ(RowsOfScan("scan-cut"), 0);

  // The same cut with a matching CRC still fails, in the decompressor.
  chunks[1].set_crc32(Crc32(chunks[1].data()));
  const grpc::Status resealed = Upload(Header("scan-cut", 2, 1000), chunks, response);
  EXPECT_EQ(resealed.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(resealed.error_message().find("truncated or corrupt"), std::string::npos) << resealed.error_message();
  EXPECT_EQ(RowsOfScan("scan-cut"), 0);
  EXPECT_EQ(Count("SELECT count(*) FROM events WHERE type = 'scan.stored'"), 0);
}

TEST_F(MissionGatewayTest, NanCoordinatesAreRejectedAndNothingIsStored) {
  PointCloud bad = Cloud(100, 0.0);
  bad.points[42].y() = std::numeric_limits<double>::quiet_NaN();
  const std::vector<v1::PackedCloud> chunks = {PackCloud(Cloud(100, 5.0)), PackCloudFloat32(bad)};
  v1::UploadScanResponse response;
  const grpc::Status status = Upload(Header("scan-nan", 2, 200), chunks, response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("point 42 has a NaN or infinite coordinate"), std::string::npos)
      << status.error_message();
  EXPECT_EQ(RowsOfScan("scan-nan"), 0);
}

TEST_F(MissionGatewayTest, AnUnknownMissionIsNotFoundAndNothingIsStored) {
  for (const std::string& mission_id : {std::string("6f1c3f0e-9a53-4a57-a1f5-0d9d3f0e2b11"), std::string("nope")}) {
    v1::ScanHeader header = Header("scan-lost", 1, 100);
    header.set_mission_id(mission_id);
    v1::UploadScanResponse response;
    const grpc::Status status = Upload(header, {PackCloud(Cloud(100, 0.0))}, response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_EQ(status.error_message(), "mission '" + mission_id + "' does not exist");
  }
  EXPECT_EQ(RowsOfScan("scan-lost"), 0);
}

TEST_F(MissionGatewayTest, LimitsAndOrderAreEnforced) {
  v1::UploadScanResponse response;
  // A scan over a limit will never be taken: INVALID_ARGUMENT, which the robot does not retry (RESOURCE_EXHAUSTED is
  // retryable, and an agent sent it again for ever).
  const grpc::Status too_big = Upload(Header("scan-big", 1, 1001), {PackCloud(Cloud(1001, 0.0))}, response);
  EXPECT_EQ(too_big.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(too_big.error_message().find("the limit is 1000"), std::string::npos) << too_big.error_message();

  const grpc::Status too_many = Upload(Header("scan-many", 17, 100), {PackCloud(Cloud(100, 0.0))}, response);
  EXPECT_EQ(too_many.error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  // Within the point limits, but more bytes than the services take in one call: 16 chunks of 1000 random points
  // (about 12 kB each, incompressible) against the fixture's 64 kB.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  std::vector<v1::PackedCloud> heavy;
  for (int c = 0; c < 16; ++c) {
    PointCloud cloud;
    for (int i = 0; i < 1000; ++i)
      cloud.points.emplace_back(coordinate(random), coordinate(random), coordinate(random));
    heavy.push_back(PackCloudFloat32(cloud));
  }
  const grpc::Status too_heavy = Upload(Header("scan-heavy", 16, 16000), heavy, response);
  EXPECT_EQ(too_heavy.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(too_heavy.error_message().find("larger than 65536 bytes"), std::string::npos) << too_heavy.error_message();
  EXPECT_EQ(RowsOfScan("scan-heavy"), 0);

  v1::ScanHeader out_of_order = Header("scan-late", 1, 100);
  out_of_order.set_sequence(3);
  const grpc::Status late = Upload(out_of_order, {PackCloud(Cloud(100, 0.0))}, response);
  EXPECT_EQ(late.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(late.error_message().find("expects 1"), std::string::npos) << late.error_message();

  const grpc::Status bad_index =
      Upload(Header("scan-index", 1, 200), {PackCloud(Cloud(100, 0.0)), PackCloud(Cloud(100, 1.0))}, response);
  EXPECT_EQ(bad_index.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(Count("SELECT count(*) FROM scans") + Count("SELECT count(*) FROM scan_chunks"), 0);
}

TEST_F(MissionGatewayTest, NextTaskFollowsTheMission) {
  const v1::Task first = NextTask();
  EXPECT_EQ(first.kind(), v1::Task::KIND_SCAN);
  EXPECT_EQ(first.mission_id(), mission_.mission_id());
  EXPECT_EQ(first.scan_sequence(), 1u);
  EXPECT_EQ(first.path_size(), 0);
  EXPECT_DOUBLE_EQ(first.scanner().fov_min_deg(), -60.0);
  EXPECT_DOUBLE_EQ(first.scanner().fov_max_deg(), 90.0);
  EXPECT_DOUBLE_EQ(first.scanner().scanner_height_m(), 1.4);
  EXPECT_EQ(first.mission_state(), v1::MISSION_STATE_SCANNING);

  v1::UploadScanResponse response;
  ASSERT_TRUE(Upload(Header("scan-1", 1, 100), {PackCloud(Cloud(100, 0.0))}, response).ok());
  const auto started = std::chrono::steady_clock::now();
  const v1::Task waiting = NextTask();
  EXPECT_EQ(waiting.kind(), v1::Task::KIND_WAIT) << "the scan is stored but not processed";
  EXPECT_GE(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(250)) << "it long-polled";

  grpc::ClientContext context;
  v1::GetMissionRequest request;
  request.set_mission_id(mission_.mission_id());
  v1::Mission aborted;
  ASSERT_TRUE(fleet_api_->AbortMission(&context, request, &aborted).ok());
  EXPECT_EQ(aborted.state(), v1::MISSION_STATE_ABORTED);
  const v1::Task done = NextTask();
  EXPECT_EQ(done.kind(), v1::Task::KIND_DONE);
  EXPECT_EQ(done.reason(), "aborted by an operator");

  grpc::ClientContext again_context;
  v1::Mission again;
  EXPECT_TRUE(fleet_api_->AbortMission(&again_context, request, &again).ok()) << "aborting is idempotent";
  EXPECT_EQ(again.state(), v1::MISSION_STATE_ABORTED);

  // The whole history streams, then the stream ends because the mission is over.
  grpc::ClientContext watch_context;
  watch_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  v1::WatchMissionRequest watch;
  watch.set_mission_id(mission_.mission_id());
  auto reader = fleet_api_->WatchMission(&watch_context, watch);
  std::vector<std::string> types;
  v1::MissionEvent event;
  while (reader->Read(&event)) types.push_back(event.type());
  EXPECT_TRUE(reader->Finish().ok());
  const std::vector<std::string> expected = {"mission.created", "state.changed", "scan.stored", "state.changed",
                                             "mission.aborted"};
  EXPECT_EQ(types, expected);
}

// A fleet robot serves one mission after another (the demo's calibration mission, then its scanning mission): once
// the robot says it finished its mission, NextTask holds the poll and answers WAIT instead of repeating DONE, until
// the robot's next mission is created; then its first scan.
TEST_F(MissionGatewayTest, NextTaskAfterAFinishedMissionWaitsForTheNextMission) {
  grpc::ClientContext abort_context;
  v1::GetMissionRequest abort;
  abort.set_mission_id(mission_.mission_id());
  v1::Mission aborted;
  ASSERT_TRUE(fleet_api_->AbortMission(&abort_context, abort, &aborted).ok());
  const v1::Task done = NextTask();
  EXPECT_EQ(done.kind(), v1::Task::KIND_DONE);
  EXPECT_EQ(done.mission_id(), mission_.mission_id());

  const auto started = std::chrono::steady_clock::now();
  const v1::Task waiting = NextTask(mission_.mission_id());
  EXPECT_EQ(waiting.kind(), v1::Task::KIND_WAIT);
  EXPECT_NE(waiting.reason().find("waiting for this robot's next mission"), std::string::npos) << waiting.reason();
  EXPECT_GE(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(250)) << "it long-polled";
  EXPECT_EQ(NextTask("another-mission").kind(), v1::Task::KIND_DONE) << "only the mission the robot finished is old";

  grpc::ClientContext create_context;
  v1::CreateMissionRequest create;
  create.set_robot_id(robot_id_);
  create.set_name("lab, second mission");
  v1::Mission next;
  ASSERT_TRUE(fleet_api_->CreateMission(&create_context, create, &next).ok());
  const v1::Task first = NextTask(mission_.mission_id());
  EXPECT_EQ(first.kind(), v1::Task::KIND_SCAN);
  EXPECT_EQ(first.mission_id(), next.mission_id());
  EXPECT_EQ(first.scan_sequence(), 1u);
}

TEST_F(MissionGatewayTest, ExportCloudTransformsEachScanByItsPoseAndDownsamples) {
  // Two points 4 mm apart share a 1 cm voxel; the third is alone.
  PointCloud cloud;
  cloud.points = {{1.0005, 2.0005, 0.5005}, {1.0045, 2.0045, 0.5045}, {3.0005, 2.0005, 0.5005}};
  v1::UploadScanResponse response;
  ASSERT_TRUE(Upload(Header("scan-1", 1, 3), {PackCloud(cloud)}, response).ok());
  const Eigen::Isometry3d pose = PlanarPose(10.0, -5.0, M_PI / 2.0, 1.4);
  v1::RegistrationQuality quality;
  quality.set_passed(true);
  ASSERT_TRUE(store_->SaveRegistration(mission_.mission_id(), "scan-1", ToProto(pose, "mission"), quality));

  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  v1::ExportCloudRequest request;
  request.set_mission_id(mission_.mission_id());
  auto reader = fleet_api_->ExportCloud(&context, request);
  PointCloud exported;
  v1::PackedCloud chunk;
  while (reader->Read(&chunk)) Append(exported, UnpackCloud(chunk));
  ASSERT_TRUE(reader->Finish().ok());
  ASSERT_EQ(exported.size(), 2u);
  EXPECT_LT((exported.points[0] - pose * cloud.points[0]).norm(), 2e-4);
  EXPECT_LT((exported.points[1] - pose * cloud.points[2]).norm(), 2e-4);

  grpc::ClientContext unknown_context;
  request.set_mission_id("6f1c3f0e-9a53-4a57-a1f5-0d9d3f0e2b11");
  auto unknown = fleet_api_->ExportCloud(&unknown_context, request);
  while (unknown->Read(&chunk)) {
  }
  EXPECT_EQ(unknown->Finish().error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(MissionGatewayTest, AFullSizeScanIsStoredDurably) {
  // 2.5 M points (DESIGN §6 target: stored in <= 2 s on loopback) through a gateway with the default limits.
  RobotGateway gateway(*store_, notifier_, callers_->authenticator);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.SetMaxReceiveMessageSize(64 << 20);
  builder.RegisterService(&gateway);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  grpc::ChannelArguments arguments;
  arguments.SetMaxSendMessageSize(64 << 20);
  auto stub = v1::RobotGateway::NewStub(
      grpc::CreateCustomChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials(), arguments));

  PointCloud cloud;
  const int points = 2'500'000;
  cloud.points.reserve(points);
  for (int i = 0; i < points; ++i) {
    const double azimuth = i * 1e-4;
    // Smooth walls plus ~1 mm of pseudo-random range noise, like a real scan (noise is what costs bytes).
    const double noise = 0.002 * (static_cast<double>((static_cast<std::uint32_t>(i) * 2654435761u) % 1000u) / 1000.0);
    const double range = 3.0 + 2.0 * std::sin(i * 3e-3) + noise;
    cloud.points.emplace_back(range * std::cos(azimuth), range * std::sin(azimuth), 0.001 * (i % 3000));
  }
  const std::vector<v1::PackedCloud> chunks = PackChunks(cloud);
  const auto started = std::chrono::steady_clock::now();
  grpc::ClientContext context;
  auth::AttachToken(context, robot_token_);
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  v1::UploadScanResponse response;
  auto writer = stub->UploadScan(&context, &response);
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    v1::UploadScanRequest message;
    if (i == 0) *message.mutable_header() = Header("scan-full", static_cast<std::uint32_t>(chunks.size()), points);
    message.set_chunk_index(static_cast<std::uint32_t>(i));
    *message.mutable_chunk() = chunks[i];
    ASSERT_TRUE(writer->Write(message));
  }
  writer->WritesDone();
  ASSERT_TRUE(writer->Finish().ok());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_TRUE(response.complete());
  std::size_t bytes = 0;
  for (const v1::PackedCloud& chunk : chunks) bytes += chunk.data().size();
  std::printf("2.5 M points: %zu chunks, %.1f MB on the wire (%.0f %% of float32 xyz), stored in %.2f s\n",
              chunks.size(), static_cast<double>(bytes) / 1e6,
              100.0 * static_cast<double>(bytes) / (static_cast<double>(points) * 12.0), seconds);
  EXPECT_EQ(Count("SELECT point_count FROM scans WHERE scan_id = 'scan-full' AND complete"), points);
  server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
}

}  // namespace
}  // namespace vantage::mission
