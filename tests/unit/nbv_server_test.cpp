// Runs the vantage-nbv binary on loopback and drives it through the generated stub.

#include <chrono>
#include <csignal>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "service_process.hpp"
#include "two_room_world.hpp"
#include "vantage/common/codec.hpp"
#include "vantage/common/grpc_server.hpp"
#include "vantage/common/point_cloud_ops.hpp"
#include "vantage/common/pose.hpp"
#include "vantage/v1/planner.grpc.pb.h"

namespace vantage {
namespace {

class NbvServer : public ::testing::Test {
 protected:
  void SetUp() override {
    service_ = std::make_unique<testing::ServiceProcess>(VANTAGE_NBV_BINARY);
    address_ = service_->address();
    stub_ = v1::Planner::NewStub(MakeChannel(address_));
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
    return stub_->InsertScan(&context, request, &response);
  }
  grpc::Status Call(const v1::PlanRequest& request, v1::PlanResponse& response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    return stub_->PlanNextView(&context, request, &response);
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

}  // namespace
}  // namespace vantage
