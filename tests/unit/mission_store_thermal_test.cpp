#include <gtest/gtest.h>

#include <grpcpp/grpcpp.h>

#include "agent/spool.hpp"
#include "mission/grpc/fleet_service.hpp"
#include "mission/grpc/robot_gateway.hpp"
#include "support/database/store_fixture.hpp"
#include "support/mission_callers.hpp"
#include "support/token_channel.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::mission {
namespace {

// The thermal shots of a scan through the robot gateway (a real gRPC server on a loopback port) into the store.
class MissionStoreThermalTest : public testing::StoreFixture {
 protected:
  void SetUp() override {
    StoreFixture::SetUp();
    callers_ = std::make_unique<testing::MissionCallers>(*store_);
    const std::string robot_token = callers_->NewToken("robot", "volta-1");
    gateway_ = std::make_unique<RobotGateway>(*store_, notifier_, callers_->authenticator);
    fleet_operations_ = std::make_unique<FleetOperations>(*store_, notifier_);
    fleet_ = std::make_unique<FleetService>(*fleet_operations_, callers_->authenticator);
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(gateway_.get());
    builder.RegisterService(fleet_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(port, 0);
    robot_api_ = v1::RobotGateway::NewStub(vantage::testing::TokenChannel(port, robot_token));
    robot_id_ = store_->RegisterRobot("volta-1").robot_id();
    mission_id_ = store_->CreateMission(robot_id_, "lab", v1::MissionSettings()).mission_id();
  }

  void TearDown() override { server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1)); }

  long Count(const std::string& sql) {
    pqxx::connection connection(url_);
    pqxx::work tx(connection);
    return tx.exec1(sql)[0].as<long>();
  }

  v1::ScanHeader Header(const std::string& scan_id, std::uint32_t shots) const {
    v1::ScanHeader header;
    header.set_scan_id(scan_id);
    header.set_robot_id(robot_id_);
    header.set_mission_id(mission_id_);
    header.set_sequence(1);
    header.set_chunk_count(1);
    header.set_point_count(100);
    header.set_thermal_shot_count(shots);
    header.mutable_odometry_pose()->set_qw(1.0);
    return header;
  }

  static v1::PackedCloud Chunk() {
    PointCloud cloud;
    for (int i = 0; i < 100; ++i) cloud.points.emplace_back(i * 0.01, 2.0, 0.5);
    return PackCloud(cloud);
  }

  // A 16 × 12 shot at pan 36·index whose pixel (u, v) reads 290 + index + 0.01·(u + 16 v) K.
  static v1::ThermalShot Shot(std::uint32_t index) {
    thermal_model::ThermalShot shot;
    shot.width_px = 16;
    shot.height_px = 12;
    shot.pan_deg = 36.0 * index;
    shot.time_s = 1.5 * index;
    for (int i = 0; i < 16 * 12; ++i) shot.kelvin.push_back(static_cast<float>(290.0 + index + 0.01 * i));
    return EncodeThermalShot(shot);
  }

  struct Item {
    bool is_shot;
    std::uint32_t index;
  };

  // Sends the header with the first item, then the items in order.
  grpc::Status Upload(const v1::ScanHeader& header, const std::vector<Item>& items, v1::UploadScanResponse& response,
                      const std::map<std::uint32_t, v1::ThermalShot>& replaced = {}) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    auto writer = robot_api_->UploadScan(&context, &response);
    bool first = true;
    for (const Item& item : items) {
      v1::UploadScanRequest message;
      if (first) *message.mutable_header() = header;
      first = false;
      if (item.is_shot) {
        message.set_shot_index(item.index);
        const auto found = replaced.find(item.index);
        *message.mutable_thermal_shot() = found != replaced.end() ? found->second : Shot(item.index);
      } else {
        message.set_chunk_index(item.index);
        *message.mutable_chunk() = Chunk();
      }
      if (!writer->Write(message)) break;
    }
    writer->WritesDone();
    return writer->Finish();
  }

  ChangeNotifier notifier_;
  std::unique_ptr<testing::MissionCallers> callers_;
  std::unique_ptr<RobotGateway> gateway_;
  std::unique_ptr<FleetOperations> fleet_operations_;
  std::unique_ptr<FleetService> fleet_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<v1::RobotGateway::Stub> robot_api_;
  std::string robot_id_;
  std::string mission_id_;
};

TEST_F(MissionStoreThermalTest, ShotsBetweenChunksAreStoredAndLoadedBackExactly) {
  v1::UploadScanResponse response;
  ASSERT_TRUE(Upload(Header("scan-t", 3), {{true, 1}, {false, 0}, {true, 0}, {true, 2}}, response).ok());
  EXPECT_TRUE(response.complete());
  EXPECT_EQ(response.thermal_shots_stored(), 3u);

  const auto shots = store_->LoadThermalShots("scan-t");
  ASSERT_EQ(shots.size(), 3u);
  for (std::uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(shots[i].first, i);
    const thermal_model::ThermalShot decoded = DecodeThermalShot(shots[i].second);
    EXPECT_EQ(decoded.pan_deg, 36.0 * i);
    EXPECT_EQ(decoded.time_s, 1.5 * i);
    EXPECT_NEAR(decoded.At(5, 3), 290.0 + i + 0.01 * (5 + 16 * 3), 0.006);
  }
  EXPECT_EQ(store_->CountThermalShots("scan-t"), 3u);
  EXPECT_EQ(store_->FindScan("scan-t")->header.thermal_shot_count(), 3u);
  EXPECT_EQ(store_->FindScan("scan-t")->thermal_shots_stored, 3u);
  EXPECT_TRUE(store_->LoadThermalShots("no-such-scan").empty());
}

TEST_F(MissionStoreThermalTest, TheScanIsCompleteOnlyOnceEveryShotIsDurableAndResendingIsIdempotent) {
  v1::UploadScanResponse response;
  ASSERT_TRUE(Upload(Header("scan-p", 3), {{false, 0}, {true, 0}}, response).ok());
  EXPECT_FALSE(response.complete());  // all chunks, one shot of three
  EXPECT_EQ(response.chunks_stored(), 1u);
  EXPECT_EQ(response.thermal_shots_stored(), 1u);
  EXPECT_EQ(Count("SELECT count(*) FROM events WHERE type = 'scan.stored'"), 0);

  // The link came back: the robot re-sends the whole scan; the stored shot is not duplicated.
  ASSERT_TRUE(Upload(Header("scan-p", 3), {{false, 0}, {true, 0}, {true, 1}, {true, 2}}, response).ok());
  EXPECT_TRUE(response.complete());
  EXPECT_EQ(response.thermal_shots_stored(), 3u);
  EXPECT_EQ(Count("SELECT count(*) FROM thermal_shots WHERE scan_id = 'scan-p'"), 3);

  ASSERT_TRUE(Upload(Header("scan-p", 3), {{false, 0}, {true, 2}}, response).ok());
  EXPECT_TRUE(response.complete());
  EXPECT_EQ(response.thermal_shots_stored(), 3u);
  EXPECT_EQ(Count("SELECT count(*) FROM thermal_shots WHERE scan_id = 'scan-p'"), 3);
  EXPECT_EQ(Count("SELECT count(*) FROM events WHERE type = 'scan.stored'"), 1);
}

TEST_F(MissionStoreThermalTest, BadShotsAreRefusedWithTheirReasonAndChangeNothing) {
  const auto rows = [&] {
    return Count(
        "SELECT (SELECT count(*) FROM scans) + (SELECT count(*) FROM scan_chunks) + "
        "(SELECT count(*) FROM thermal_shots)");
  };
  v1::UploadScanResponse response;
  // An index past the header's count.
  grpc::Status status = Upload(Header("scan-b", 2), {{false, 0}, {true, 0}, {true, 2}}, response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("thermal shot 2 of scan scan-b: index out of range"), std::string::npos)
      << status.error_message();
  EXPECT_EQ(rows(), 0);

  // A truncated shot, and one with a NaN pan.
  v1::ThermalShot cut = Shot(1);
  cut.mutable_data()->resize(cut.data().size() / 2);
  status = Upload(Header("scan-b", 2), {{false, 0}, {true, 0}, {true, 1}}, response, {{1, cut}});
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("CRC mismatch"), std::string::npos) << status.error_message();
  v1::ThermalShot nan_pan = Shot(0);
  nan_pan.set_pan_deg(std::nan(""));
  status = Upload(Header("scan-b", 2), {{false, 0}, {true, 0}}, response, {{0, nan_pan}});
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("pan_deg"), std::string::npos) << status.error_message();
  EXPECT_EQ(rows(), 0);

  // Too many shots for the limits.
  status = Upload(Header("scan-b", 100000), {{false, 0}}, response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("thermal shots, the limit is 360"), std::string::npos)
      << status.error_message();
  EXPECT_EQ(rows(), 0);

  // A scan started with 2 shots cannot be continued as one with 3.
  ASSERT_TRUE(Upload(Header("scan-b", 2), {{false, 0}}, response).ok());
  status = Upload(Header("scan-b", 3), {{true, 2}}, response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(status.error_message().find("2 thermal shots"), std::string::npos) << status.error_message();
  EXPECT_EQ(Count("SELECT count(*) FROM thermal_shots"), 0);
}

TEST_F(MissionStoreThermalTest, SaveThermalShotIsIdempotentAndChecksTheScan) {
  v1::UploadScanResponse response;
  ASSERT_TRUE(Upload(Header("scan-s", 2), {{false, 0}}, response).ok());
  EXPECT_TRUE(store_->SaveThermalShot("scan-s", 1, Shot(1)));
  EXPECT_FALSE(store_->SaveThermalShot("scan-s", 1, Shot(1)));
  EXPECT_THROW(store_->SaveThermalShot("scan-s", 2, Shot(2)), store::Invalid);
  EXPECT_THROW(store_->SaveThermalShot("no-such-scan", 0, Shot(0)), store::Conflict);
  EXPECT_EQ(store_->CountThermalShots("scan-s"), 1u);
}

TEST_F(MissionStoreThermalTest, TheAgentsUploadStreamIsStoredWhole) {
  // What the edge agent sends from its spool (agent::UploadMessage): the header, the chunks, then the shots; for a
  // scan of two chunks and one that saw nothing (one empty chunk, as PackChunks gives).
  for (const std::uint32_t points : {200u, 0u}) {
    agent::SpooledScan scan;
    if (points > 0) {
      scan.chunks = {Chunk(), Chunk()};
    } else {
      scan.chunks = PackChunks(PointCloud{});
    }
    for (std::uint32_t k = 0; k < 3; ++k) scan.thermal_shots.push_back(Shot(k));
    scan.header = Header("scan-agent-" + std::to_string(points), 3);
    scan.header.set_sequence(points > 0 ? 1 : 2);
    scan.header.set_chunk_count(static_cast<std::uint32_t>(scan.chunks.size()));
    scan.header.set_point_count(points);
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    v1::UploadScanResponse response;
    auto writer = robot_api_->UploadScan(&context, &response);
    for (std::size_t i = 0; i < agent::UploadMessageCount(scan); ++i)
      ASSERT_TRUE(writer->Write(agent::UploadMessage(scan, i)));
    writer->WritesDone();
    const grpc::Status status = writer->Finish();
    ASSERT_TRUE(status.ok()) << status.error_message();
    EXPECT_TRUE(response.complete());
    EXPECT_EQ(response.chunks_stored(), scan.chunks.size());
    EXPECT_EQ(response.thermal_shots_stored(), 3u);
    const auto stored = store_->LoadThermalShots(scan.header.scan_id());
    ASSERT_EQ(stored.size(), 3u);
    for (std::uint32_t k = 0; k < 3; ++k) {
      EXPECT_EQ(stored[k].first, k);
      EXPECT_EQ(stored[k].second.SerializeAsString(), scan.thermal_shots[k].SerializeAsString());
    }
  }
}

TEST_F(MissionStoreThermalTest, AScanWithoutACameraCompletesWithItsChunks) {
  v1::UploadScanResponse response;
  ASSERT_TRUE(Upload(Header("scan-0", 0), {{false, 0}}, response).ok());
  EXPECT_TRUE(response.complete());
  EXPECT_EQ(response.thermal_shots_stored(), 0u);
}

}  // namespace
}  // namespace vantage::mission
