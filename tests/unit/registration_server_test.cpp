// Runs the vantage-registration binary on loopback with simulated `lab` scans and drives it through the generated
// stub: sequential registration and commits, RefineMission's pose graph against ground truth, and RegisterScan's NDT
// method with an IMU-style relative-motion guess.

#include <chrono>
#include <csignal>
#include <random>

#include <gtest/gtest.h>

#include "support/registration_sim_sequence.hpp"
#include "support/service_process.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/registration.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage {
namespace {

using registration::testing::SimScan;

class RegistrationServer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registration::testing::SimSequenceSettings settings;
    settings.scans = 4;
    // 1° steps: ≈ 50 k points a scan keeps the RPC round trips to a second; registration itself has its own tests.
    settings.scan.horizontal_step_deg = settings.scan.vertical_step_deg = 1.0;
    const sim::World world = sim::MakeWorld(settings.world, settings.world_seed);
    const sim::RayCaster caster(world.mesh);
    scans_ = new std::vector<SimScan>(registration::testing::MakeSimSequence(world, caster, settings));
  }
  static void TearDownTestSuite() { delete scans_; }

  void SetUp() override {
    service_ = std::make_unique<testing::ServiceProcess>(VANTAGE_REGISTRATION_BINARY);
    address_ = service_->address();
    stub_ = v1::Registration::NewStub(MakeChannel(service_->channel_settings()));
  }

  static std::unique_ptr<grpc::ClientContext> Context() {
    auto context = std::make_unique<grpc::ClientContext>();
    context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    return context;
  }
  grpc::Status Put(const std::string& scan_id, const PointCloud* points, const Eigen::Isometry3d* pose) {
    v1::PutScanRequest request;
    request.set_mission_id("m1");
    request.set_scan_id(scan_id);
    if (pose) *request.mutable_pose() = ToProto(*pose, "mission");
    if (points) {
      for (const v1::PackedCloud& chunk : PackChunks(*points)) *request.add_chunks() = chunk;
    }
    v1::PutScanResponse response;
    return stub_->PutScan(Context().get(), request, &response);
  }
  v1::RegisterScanRequest RegisterRequest(const std::string& scan_id, const SimScan& scan) const {
    v1::RegisterScanRequest request;
    request.set_mission_id("m1");
    request.set_scan_id(scan_id);
    *request.mutable_prior() = ToProto(scan.prior, "mission");
    request.set_scanner_height_m(scan.truth.translation().z());
    for (const v1::PackedCloud& chunk : PackChunks(scan.points)) *request.add_chunks() = chunk;
    return request;
  }
  grpc::Status Register(const v1::RegisterScanRequest& request, v1::RegisterScanResponse& response) {
    return stub_->RegisterScan(Context().get(), request, &response);
  }
  grpc::Status Refine(const std::vector<std::string>& ids, v1::RefineMissionResponse& response) {
    v1::RefineMissionRequest request;
    request.set_mission_id("m1");
    for (const std::string& id : ids) request.add_map_scan_ids(id);
    return stub_->RefineMission(Context().get(), request, &response);
  }

  static std::vector<SimScan>* scans_;
  std::string address_;
  std::unique_ptr<testing::ServiceProcess> service_;
  std::unique_ptr<v1::Registration::Stub> stub_;
};
std::vector<SimScan>* RegistrationServer::scans_ = nullptr;

// Scans registered and committed one by one (one of them committed 2 cm / 0.2° off, as a weak registration would
// leave it); RefineMission returns every pose within survey accuracy of the truth and moves the cached scans there.
TEST_F(RegistrationServer, RefineMissionReturnsPosesAtGroundTruthAndRegistersEachPairOnce) {
  const std::vector<SimScan>& scans = *scans_;
  ASSERT_GE(scans.size(), 4u);
  ASSERT_TRUE(Put("s0", &scans[0].points, &scans[0].truth).ok());
  std::vector<std::string> ids = {"s0"};
  std::mt19937_64 random(3);
  for (std::size_t i = 1; i < scans.size(); ++i) {
    std::string id = "s";  // not "s" + to_string: GCC 12's -Wrestrict misfires on it
    id += std::to_string(i);
    v1::RegisterScanRequest request = RegisterRequest(id, scans[i]);
    for (const std::string& earlier : ids) request.add_map_scan_ids(earlier);
    v1::RegisterScanResponse registered;
    const grpc::Status status = Register(request, registered);
    ASSERT_TRUE(status.ok()) << status.error_message();
    EXPECT_TRUE(registered.quality().passed()) << id << ": " << registered.quality().reason();
    EXPECT_LE(TranslationDistance(ToIsometry(registered.pose()), scans[i].truth), 0.005) << id;
    if (i == 2) {
      const Eigen::Isometry3d off = registration::testing::WithOdometryError(scans[i].truth, 0.02, 0.2, random);
      ASSERT_TRUE(Put(id, nullptr, &off).ok());  // the registered points, at the wrong pose
    } else {
      ASSERT_TRUE(Put(id, nullptr, nullptr).ok());  // at the registered pose
    }
    ids.push_back(id);
  }

  v1::RefineMissionResponse refined;
  grpc::Status status = Refine(ids, refined);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(refined.poses_size(), static_cast<int>(scans.size()));
  EXPECT_EQ(refined.new_pairs(), scans.size() * (scans.size() - 1) / 2);
  EXPECT_GE(refined.edges(), scans.size());      // more than a chain
  EXPECT_GE(refined.largest_change_m(), 0.015);  // the scan committed off moved back
  for (int i = 0; i < refined.poses_size(); ++i) {
    const v1::ScanPose& pose = refined.poses(i);
    EXPECT_EQ(pose.scan_id(), ids[static_cast<std::size_t>(i)]);
    EXPECT_LE(TranslationDistance(ToIsometry(pose.pose()), scans[static_cast<std::size_t>(i)].truth), 0.005)
        << pose.scan_id();
    EXPECT_LE(RotationAngleDeg(ToIsometry(pose.pose()), scans[static_cast<std::size_t>(i)].truth), 0.05)
        << pose.scan_id();
  }
  EXPECT_LE(TranslationDistance(ToIsometry(refined.poses(0).pose()), scans[0].truth), 1e-9);  // the reference

  // Again: every pair is cached and the scans already sit at the optimum.
  v1::RefineMissionResponse again;
  ASSERT_TRUE(Refine(ids, again).ok());
  EXPECT_EQ(again.new_pairs(), 0u);
  EXPECT_LE(again.largest_change_m(), 1e-4);

  v1::RefineMissionResponse missing;
  status = Refine({"s0", "nope"}, missing);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(status.error_message().find("nope"), std::string::npos);
}

// method = "ndt" with a relative motion from a mapped scan: the guess is that scan's pose times the motion, and the
// `prior` (here metres off) is ignored.
TEST_F(RegistrationServer, NdtFromARelativeMotionGuess) {
  const std::vector<SimScan>& scans = *scans_;
  ASSERT_TRUE(Put("s0", &scans[0].points, &scans[0].truth).ok());
  std::mt19937_64 random(4);
  const Eigen::Isometry3d imu_end = registration::testing::WithOdometryError(scans[1].truth, 0.2, 0.2, random);
  v1::RegisterScanRequest request = RegisterRequest("s1", scans[1]);
  *request.mutable_prior() = ToProto(PlanarPose(-30.0, 40.0, 2.0, 1.4), "mission");
  request.set_method(v1::REGISTRATION_METHOD_NDT);
  *request.mutable_relative_motion() = ToProto(scans[0].truth.inverse() * imu_end, "s0");
  request.set_motion_from_scan_id("s0");
  v1::RegisterScanResponse registered;
  grpc::Status status = Register(request, registered);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_TRUE(registered.quality().passed()) << registered.quality().reason();
  EXPECT_LE(TranslationDistance(ToIsometry(registered.pose()), scans[1].truth), 0.005);
  EXPECT_LE(RotationAngleDeg(ToIsometry(registered.pose()), scans[1].truth), 0.05);

  request.set_motion_from_scan_id("unknown");
  status = Register(request, registered);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  request.set_motion_from_scan_id("s0");
  request.set_method(static_cast<v1::RegistrationMethod>(7));  // a method this build does not know
  status = Register(request, registered);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("unknown method 7"), std::string::npos) << status.error_message();
}

}  // namespace
}  // namespace vantage
