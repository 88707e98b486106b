// Runs the vantage-nbv binary on loopback and drives it through the generated stub.

#include <chrono>
#include <csignal>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "support/service_process.hpp"
#include "support/two_room_world.hpp"
#include "vantage/auth/grpc_auth.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/planner.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage {
namespace {

class NbvServer : public ::testing::Test {
 protected:
  void SetUp() override {
    service_ = std::make_unique<testing::ServiceProcess>(VANTAGE_NBV_BINARY);
    address_ = service_->address();
    stub_ = v1::Planner::NewStub(MakeChannel(service_->channel_settings()));
  }

  v1::InsertScanRequest ScanRequest(const std::string& scan_id, const Eigen::Isometry3d& pose) const {
    const nbv::testing::TwoRoomWorld world;
    const PointCloud mission_points = world.Scan(pose.translation(), 0.5);
    v1::InsertScanRequest request;
    request.set_mission_id("m1");
    request.set_scan_id(scan_id);
    *request.mutable_pose() = ToProto(pose, "mission");
    request.set_max_range_m(30.0);
    for (const v1::PackedCloud& chunk : PackChunks(Transformed(mission_points, pose.inverse())))
      *request.add_chunks() = chunk;
    return request;
  }

  grpc::Status Call(const v1::InsertScanRequest& request, v1::InsertScanResponse& response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    auth::AttachToken(context, service_->service_token());
    return stub_->InsertScan(&context, request, &response);
  }
  grpc::Status Call(const v1::PlanRequest& request, v1::PlanResponse& response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    auth::AttachToken(context, service_->service_token());
    return stub_->PlanNextView(&context, request, &response);
  }
  grpc::Status Call(const v1::GetMapSnapshotRequest& request, v1::MapSnapshot& response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    auth::AttachToken(context, service_->service_token());
    return stub_->GetMapSnapshot(&context, request, &response);
  }
  grpc::Status Call(const v1::LoadMapSnapshotRequest& request, v1::LoadMapSnapshotResponse& response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    auth::AttachToken(context, service_->service_token());
    return stub_->LoadMapSnapshot(&context, request, &response);
  }
  v1::MapSnapshot Snapshot() {
    v1::GetMapSnapshotRequest request;
    request.set_mission_id("m1");
    v1::MapSnapshot snapshot;
    const grpc::Status status = Call(request, snapshot);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return snapshot;
  }
  // Kills the service as a crash would and starts it again on the same port.
  void Restart() {
    service_->Kill();
    service_->Start();
    // A channel with subchannels of its own: from the process-wide pool, it would get the killed server's connection
    // back and report ready before the new process listens. (Each call attaches the token: this channel has none.)
    grpc::ChannelArguments arguments;
    arguments.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
    arguments.SetMaxReceiveMessageSize(64 << 20);
    arguments.SetMaxSendMessageSize(64 << 20);
    const auto channel = grpc::CreateCustomChannel(address_, grpc::InsecureChannelCredentials(), arguments);
    ASSERT_TRUE(channel->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(20)));
    stub_ = v1::Planner::NewStub(channel);
  }

  std::string address_;
  std::unique_ptr<testing::ServiceProcess> service_;
  std::unique_ptr<v1::Planner::Stub> stub_;
};

TEST_F(NbvServer, InsertsScanFramePointsAndPlans) {
  const Eigen::Isometry3d pose = PlanarPose(2.0, 2.5, 0.7, 1.5);
  v1::InsertScanResponse inserted;
  ASSERT_TRUE(Call(ScanRequest("s1", pose), inserted).ok());
  EXPECT_EQ(inserted.scans_in_map(), 1u);
  ASSERT_TRUE(Call(ScanRequest("s1", pose), inserted).ok());  // the same id again: not inserted twice
  EXPECT_EQ(inserted.scans_in_map(), 1u);

  v1::PlanRequest plan_request;
  plan_request.set_mission_id("m1");
  plan_request.add_map_scan_ids("s1");
  *plan_request.mutable_robot_pose() = ToProto(pose, "mission");
  plan_request.set_phase(v1::PHASE_STRUCTURAL);
  plan_request.set_scanner_height_m(1.5);
  plan_request.set_max_range_m(30.0);
  plan_request.set_after_scan(1);
  v1::PlanResponse planned;
  const grpc::Status status = Call(plan_request, planned);
  ASSERT_TRUE(status.ok()) << status.error_message();
  const v1::Plan& plan = planned.plan();
  EXPECT_FALSE(plan.stop()) << plan.stop_reason();
  EXPECT_EQ(plan.after_scan(), 1u);
  EXPECT_EQ(plan.phase(), v1::PHASE_STRUCTURAL);
  EXPECT_TRUE(nbv::testing::TwoRoomWorld::InsideBuilding({plan.next_pose().x(), plan.next_pose().y()}));
  EXPECT_GT(plan.next_pose().x(), 7.0);  // through the door, as in the library test
  EXPECT_GE(plan.path_size(), 2);
  EXPECT_GT(plan.gain(), 20.0);
  EXPECT_GT(plan.unknown_voxels(), 0u);
  EXPECT_GT(plan.top_candidates_size(), 0);
  EXPECT_LE(plan.top_candidates_size(), 20);
  EXPECT_GT(plan.planning_time_s(), 0.0);
  EXPECT_GT(plan.path_length_m(), 5.0);
  EXPECT_DOUBLE_EQ(plan.scanner_height_m(), 1.5);

  plan_request.add_map_scan_ids("s2");
  plan_request.add_map_scan_ids("s3");
  const grpc::Status missing = Call(plan_request, planned);
  EXPECT_EQ(missing.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  v1::PlanResponse details;
  ASSERT_TRUE(details.ParseFromString(missing.error_details()));
  ASSERT_EQ(details.missing_scan_ids_size(), 2);
  EXPECT_EQ(details.missing_scan_ids(0), "s2");
  EXPECT_NE(missing.error_message().find("s2,s3"), std::string::npos);
}

TEST_F(NbvServer, RejectsBadInput) {
  v1::InsertScanRequest corrupt = ScanRequest("s1", PlanarPose(2.0, 2.5, 0.0, 1.5));
  corrupt.mutable_chunks(0)->set_crc32(corrupt.chunks(0).crc32() ^ 1u);
  v1::InsertScanResponse inserted;
  EXPECT_EQ(Call(corrupt, inserted).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  v1::PlanRequest empty;
  empty.set_mission_id("m1");
  v1::PlanResponse planned;
  EXPECT_EQ(Call(empty, planned).error_code(), grpc::StatusCode::FAILED_PRECONDITION);  // nothing inserted
  empty.clear_mission_id();
  EXPECT_EQ(Call(empty, planned).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

v1::PlanRequest PlanRequestAt(const Eigen::Isometry3d& pose, const std::vector<std::string>& scan_ids,
                              v1::Phase phase) {
  v1::PlanRequest request;
  request.set_mission_id("m1");
  for (const std::string& id : scan_ids) request.add_map_scan_ids(id);
  *request.mutable_robot_pose() = ToProto(pose, "mission");
  request.set_phase(phase);
  request.set_scanner_height_m(1.5);
  request.set_max_range_m(30.0);
  request.set_scan_step_deg(0.5);
  request.set_after_scan(static_cast<std::uint32_t>(scan_ids.size()));
  return request;
}

void ExpectSamePlan(const v1::PlanResponse& a, const v1::PlanResponse& b) {
  EXPECT_EQ(a.plan().stop(), b.plan().stop());
  EXPECT_DOUBLE_EQ(a.plan().next_pose().x(), b.plan().next_pose().x());
  EXPECT_DOUBLE_EQ(a.plan().next_pose().y(), b.plan().next_pose().y());
  EXPECT_DOUBLE_EQ(a.plan().gain(), b.plan().gain());
  EXPECT_EQ(a.plan().unknown_voxels(), b.plan().unknown_voxels());
  ASSERT_EQ(a.plan().path_size(), b.plan().path_size());
  for (int i = 0; i < a.plan().path_size(); ++i) {
    EXPECT_DOUBLE_EQ(a.plan().path(i).x(), b.plan().path(i).x());
    EXPECT_DOUBLE_EQ(a.plan().path(i).y(), b.plan().path(i).y());
  }
  ASSERT_EQ(a.candidates_size(), b.candidates_size());
  for (int i = 0; i < a.candidates_size(); ++i) EXPECT_DOUBLE_EQ(a.candidates(i).score(), b.candidates(i).score());
}

void ExpectSameStats(const v1::MapStats& a, const v1::MapStats& b) {
  EXPECT_DOUBLE_EQ(a.resolution_m(), b.resolution_m());
  EXPECT_EQ(a.occupied_voxels(), b.occupied_voxels());
  EXPECT_EQ(a.free_voxels(), b.free_voxels());
  EXPECT_EQ(a.unknown_voxels(), b.unknown_voxels());
  EXPECT_EQ(a.scans(), b.scans());
}

// The map survives a crash: the caller keeps the snapshot taken after scan 2, the service is killed after scan 3,
// and the restarted one, given the snapshot and scan 3 alone, holds the same map and makes the same plans.
TEST_F(NbvServer, ResumesFromASnapshotAndTheScansAfterItAfterARestart) {
  const Eigen::Isometry3d poses[] = {PlanarPose(2.0, 2.5, 0.0, 1.5), PlanarPose(6.0, 3.5, 0.0, 1.5),
                                     PlanarPose(10.0, 2.5, 0.0, 1.5)};
  const std::vector<std::string> ids{"s1", "s2", "s3"};
  v1::InsertScanResponse inserted;
  ASSERT_TRUE(Call(ScanRequest("s1", poses[0]), inserted).ok());
  ASSERT_TRUE(Call(ScanRequest("s2", poses[1]), inserted).ok());
  const v1::MapSnapshot stored = Snapshot();
  ASSERT_EQ(stored.scan_ids_size(), 2);
  EXPECT_EQ(stored.scan_ids(1), "s2");
  EXPECT_EQ(stored.stats().scans(), 2u);
  ASSERT_TRUE(Call(ScanRequest("s3", poses[2]), inserted).ok());
  v1::PlanResponse structural_before, mep_before;
  ASSERT_TRUE(Call(PlanRequestAt(poses[2], ids, v1::PHASE_STRUCTURAL), structural_before).ok());
  const v1::MapSnapshot before = Snapshot();
  ASSERT_TRUE(Call(PlanRequestAt(poses[2], ids, v1::PHASE_MEP), mep_before).ok());
  const v1::MapStats mep_stats_before = Snapshot().stats();
  std::printf(
      "snapshot after 2 scans: %zu bytes; after 3 scans and a plan (0.4 m + 0.1 m octrees): %zu bytes; "
      "ROI %lu occupied, %lu free, %lu unknown at 0.4 m, %lu unknown at 0.1 m\n",
      stored.data().size(), before.data().size(), static_cast<unsigned long>(before.stats().occupied_voxels()),
      static_cast<unsigned long>(before.stats().free_voxels()),
      static_cast<unsigned long>(before.stats().unknown_voxels()),
      static_cast<unsigned long>(mep_stats_before.unknown_voxels()));

  Restart();
  v1::PlanResponse planned;
  const grpc::Status empty = Call(PlanRequestAt(poses[2], ids, v1::PHASE_STRUCTURAL), planned);
  EXPECT_EQ(empty.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << empty.error_message();  // holds nothing
  v1::LoadMapSnapshotRequest load;
  *load.mutable_snapshot() = stored;
  v1::LoadMapSnapshotResponse loaded;
  ASSERT_TRUE(Call(load, loaded).ok());
  EXPECT_TRUE(loaded.loaded());
  EXPECT_EQ(loaded.scans_in_map(), 2u);
  ExpectSameStats(loaded.stats(), stored.stats());
  // Only the scan after the snapshot is missing now.
  const grpc::Status missing = Call(PlanRequestAt(poses[2], ids, v1::PHASE_STRUCTURAL), planned);
  ASSERT_EQ(missing.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  v1::PlanResponse details;
  ASSERT_TRUE(details.ParseFromString(missing.error_details()));
  ASSERT_EQ(details.missing_scan_ids_size(), 1);
  EXPECT_EQ(details.missing_scan_ids(0), "s3");
  ASSERT_TRUE(Call(ScanRequest("s3", poses[2]), inserted).ok());

  v1::PlanResponse structural_after, mep_after;
  ASSERT_TRUE(Call(PlanRequestAt(poses[2], ids, v1::PHASE_STRUCTURAL), structural_after).ok());
  const v1::MapSnapshot after = Snapshot();
  ASSERT_TRUE(Call(PlanRequestAt(poses[2], ids, v1::PHASE_MEP), mep_after).ok());
  ExpectSameStats(after.stats(), before.stats());
  ExpectSameStats(Snapshot().stats(), mep_stats_before);
  EXPECT_TRUE(after.data() == before.data());  // the same map, byte for byte
  ExpectSamePlan(structural_after, structural_before);
  ExpectSamePlan(mep_after, mep_before);
  EXPECT_FALSE(structural_after.plan().stop());
  EXPECT_EQ(mep_after.phase(), v1::PHASE_MEP);

  // The older snapshot again: the map holds all its scans and more, so it is kept.
  ASSERT_TRUE(Call(load, loaded).ok());
  EXPECT_FALSE(loaded.loaded());
  EXPECT_EQ(loaded.scans_in_map(), 3u);
}

TEST_F(NbvServer, RefusesABadSnapshot) {
  v1::InsertScanResponse inserted;
  ASSERT_TRUE(Call(ScanRequest("s1", PlanarPose(2.0, 2.5, 0.0, 1.5)), inserted).ok());
  v1::GetMapSnapshotRequest unknown;
  unknown.set_mission_id("m2");
  v1::MapSnapshot none;
  EXPECT_EQ(Call(unknown, none).error_code(), grpc::StatusCode::NOT_FOUND);
  v1::LoadMapSnapshotRequest load;
  *load.mutable_snapshot() = Snapshot();
  load.mutable_snapshot()->set_mission_id("m3");
  std::string& data = *load.mutable_snapshot()->mutable_data();
  data[data.size() / 2] = static_cast<char>(data[data.size() / 2] ^ 0x5a);
  v1::LoadMapSnapshotResponse loaded;
  EXPECT_EQ(Call(load, loaded).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  *load.mutable_snapshot() = Snapshot();
  load.mutable_snapshot()->set_mission_id("m3");
  load.mutable_snapshot()->add_scan_ids("s2");  // lists a scan its map does not hold
  EXPECT_EQ(Call(load, loaded).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

}  // namespace
}  // namespace vantage
