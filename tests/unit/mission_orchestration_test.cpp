#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "mission/mission_settings.hpp"
#include "mission/rescan_route.hpp"
#include "mission/service_calls.hpp"
#include "mission/task_pose.hpp"
#include "mission/unreached_goals.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/v1/registration.grpc.pb.h"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::mission {
namespace {

// A robot whose odometry has drifted: the odometry frame is the mission frame moved and turned by a fixed error.
struct DriftedRobot {
  Eigen::Isometry3d odom_from_mission = PlanarPose(0.35, -0.2, 0.08, 0.0);
  Eigen::Isometry3d OdometryOf(const Eigen::Isometry3d& mission_pose) const { return odom_from_mission * mission_pose; }
};

TEST(MissionTaskPose, OdomFromMissionRecoversTheOdometryDrift) {
  const DriftedRobot robot;
  const Eigen::Isometry3d truth = PlanarPose(4.0, 2.5, 1.1, 1.4);
  RegisteredScan last;
  last.estimated_pose = ToProto(truth, "mission");
  last.odometry_pose = ToProto(robot.OdometryOf(truth), "odom");
  const Eigen::Isometry3d recovered = ToIsometry(OdomFromMission(last));
  EXPECT_LT(TranslationDistance(recovered, robot.odom_from_mission), 1e-9);
  EXPECT_LT(RotationAngleDeg(recovered, robot.odom_from_mission), 1e-7);
  // A mission-frame waypoint mapped with it lands where the base's odometry will report it.
  const Eigen::Vector3d waypoint(6.0, -1.0, 0.0);
  EXPECT_LT((recovered * waypoint - robot.odom_from_mission * waypoint).norm(), 1e-9);
}

TEST(MissionTaskPose, ThePriorAppliesTheOdometryMotionToThePreviousRefinedPose) {
  const DriftedRobot robot;
  const Eigen::Isometry3d previous_truth = PlanarPose(1.0, 1.0, 0.3, 1.4);
  const Eigen::Isometry3d next_truth = PlanarPose(3.5, 0.5, -0.6, 1.4);
  RegisteredScan previous;
  previous.estimated_pose = ToProto(previous_truth, "mission");
  previous.odometry_pose = ToProto(robot.OdometryOf(previous_truth), "odom");
  // With drift constant over the leg, the prior is exact; the registration then only refines the leg's new drift.
  const Eigen::Isometry3d prior = PriorFromOdometry(previous, ToProto(robot.OdometryOf(next_truth), "odom"));
  EXPECT_LT(TranslationDistance(prior, next_truth), 1e-9);
  EXPECT_LT(RotationAngleDeg(prior, next_truth), 1e-7);

  // Extra drift during the leg (20 cm, 2°) shows up in the prior as exactly that error.
  const Eigen::Isometry3d leg_drift = PlanarPose(0.2, 0.0, 2.0 * M_PI / 180.0, 0.0);
  const Eigen::Isometry3d drifted_odometry = leg_drift * robot.OdometryOf(next_truth);
  const Eigen::Isometry3d drifted_prior = PriorFromOdometry(previous, ToProto(drifted_odometry, "odom"));
  EXPECT_NEAR(RotationAngleDeg(drifted_prior, next_truth), 2.0, 1e-6);
}

v1::Pose2D At(double x, double y) {
  v1::Pose2D pose;
  pose.set_x(x);
  pose.set_y(y);
  return pose;
}

// An L-shaped path of 10 m: 6 m along X, then 4 m along Y.
TEST(MissionRescanRoute, EachFailureRetreatsHalfwayBackAlongThePlannedPath) {
  const std::vector<v1::Pose2D> path = {At(0, 0), At(6, 0), At(6, 4)};
  // First failure: from the path's end back over the corner to 5 m along the path.
  std::vector<v1::Pose2D> route = RetreatAlongPath(path, 1);
  ASSERT_EQ(route.size(), 2u);
  EXPECT_NEAR(route[0].x(), 6.0, 1e-9);
  EXPECT_NEAR(route[0].y(), 0.0, 1e-9);
  EXPECT_NEAR(route[0].yaw_rad(), -M_PI / 2, 1e-9) << "facing back down the second leg";
  EXPECT_NEAR(route[1].x(), 5.0, 1e-9);
  EXPECT_NEAR(route[1].y(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(route[1].yaw_rad()), M_PI, 1e-9);
  // Second failure: from 5 m to 2.5 m, on one leg (no vertex between).
  route = RetreatAlongPath(path, 2);
  ASSERT_EQ(route.size(), 1u);
  EXPECT_NEAR(route[0].x(), 2.5, 1e-9);
  EXPECT_NEAR(route[0].y(), 0.0, 1e-9);
  // A path without length gives no route (the orchestrator then nudges sideways).
  EXPECT_TRUE(RetreatAlongPath({At(1, 1)}, 1).empty());
  EXPECT_TRUE(RetreatAlongPath({}, 1).empty());
}

RegisteredScan ScanAt(std::uint32_t sequence, double x, double y) {
  RegisteredScan scan;
  scan.sequence = sequence;
  scan.estimated_pose.set_x(x);
  scan.estimated_pose.set_y(y);
  return scan;
}

v1::Plan PlanAfter(std::uint32_t scan, double x, double y) {
  v1::Plan plan;
  plan.set_after_scan(scan);
  *plan.mutable_next_pose() = At(x, y);
  return plan;
}

TEST(MissionUnreachedGoals, AGoalIsUnreachedWhenTheNextRegisteredScanIsFarFromIt) {
  // Goal after scan 1 reached within drift; goal after scan 2 not (the base stopped 2 m short); scan 4 failed
  // registration, so the goal after scan 3 is judged by scan 5; the goal after scan 5 has no scan yet.
  const std::vector<v1::Plan> plans = {PlanAfter(1, 5.0, 0.0), PlanAfter(2, 5.0, 4.0), PlanAfter(3, 1.0, 1.0),
                                       PlanAfter(5, 9.0, 9.0)};
  const std::vector<RegisteredScan> registered = {ScanAt(1, 0.0, 0.0), ScanAt(2, 5.3, 0.2), ScanAt(3, 5.1, 2.0),
                                                  ScanAt(5, 1.2, 1.1)};
  const std::vector<v1::Pose2D> unreached = UnreachedGoals(plans, registered, 0.75);
  ASSERT_EQ(unreached.size(), 1u);
  EXPECT_DOUBLE_EQ(unreached[0].x(), 5.0);
  EXPECT_DOUBLE_EQ(unreached[0].y(), 4.0);
  v1::Plan stop = PlanAfter(5, 3.0, 3.0);
  stop.set_stop(true);
  EXPECT_EQ(UnreachedGoals({stop}, {ScanAt(6, 0.0, 0.0)}, 0.75).size(), 0u) << "a stop plan has no goal";
}

TEST(MissionSettings, ThePhaseSetsTheScannerAndPlanner) {
  v1::MissionSettings settings;
  settings.set_scanner_height_m(1.2);
  const v1::ScannerSettings structural = ScannerSettingsFor(settings, v1::PHASE_STRUCTURAL);
  EXPECT_DOUBLE_EQ(structural.fov_min_deg(), -60.0);
  EXPECT_DOUBLE_EQ(structural.fov_max_deg(), 90.0);
  EXPECT_DOUBLE_EQ(structural.scanner_height_m(), 1.2);
  EXPECT_DOUBLE_EQ(structural.horizontal_step_deg(), 0.25);
  const v1::ScannerSettings mep = ScannerSettingsFor(settings, v1::PHASE_MEP);
  EXPECT_DOUBLE_EQ(mep.fov_min_deg(), 30.0);
  EXPECT_DOUBLE_EQ(mep.fov_max_deg(), 90.0);
  EXPECT_DOUBLE_EQ(PlannerSettingsFor(settings, v1::PHASE_MEP).resolution_m(), 0.1);
  EXPECT_DOUBLE_EQ(PlannerSettingsFor(settings, v1::PHASE_STRUCTURAL).resolution_m(), 0.4);

  settings.mutable_planner()->set_max_scans(12);
  const v1::MissionSettings filled = WithDefaults(settings);
  EXPECT_EQ(filled.planner().max_scans(), 12u) << "a set field is kept";
  EXPECT_EQ(filled.planner().stop_unknown_voxels(), 20u);
}

TEST(MissionServiceCalls, MissingScanIdsAreMatchedWhole) {
  const std::vector<std::string> candidates = {"scan-1", "scan-10", "scan-2"};
  const grpc::Status status(grpc::StatusCode::FAILED_PRECONDITION, "the combined map lacks scans: scan-10,scan-2");
  EXPECT_EQ(MissingScanIds(status, {}, candidates), (std::vector<std::string>{"scan-10", "scan-2"}));
  EXPECT_EQ(MissingScanIds(grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, "map is empty"), {"scan-1"}, candidates),
            std::vector<std::string>{"scan-1"});
  EXPECT_TRUE(
      MissingScanIds(grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, "map is empty"), {}, candidates).empty());
}

TEST(MissionServiceCalls, AnUnreachableServiceIsRetriedWithBackoffThenReported) {
  // Nothing listens on this port (bound and released), so every attempt is UNAVAILABLE.
  int port = 0;
  {
    const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof(address);
    ASSERT_EQ(bind(socket_fd, reinterpret_cast<sockaddr*>(&address), length), 0);
    ASSERT_EQ(getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
    port = ntohs(address.sin_port);
    close(socket_fd);
  }
  ASSERT_NE(port, 0);
  auto stub = v1::Registration::NewStub(
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
  RetrySettings retry{.max_attempts = 3,
                      .initial_backoff = std::chrono::milliseconds(50),
                      .max_backoff = std::chrono::milliseconds(100)};
  CallCanceller canceller;
  int attempts = 0;
  const auto started = std::chrono::steady_clock::now();
  EXPECT_THROW(CallWithRetry("Registration.PutScan", std::chrono::milliseconds(500), retry, canceller,
                             [&](grpc::ClientContext& context) {
                               ++attempts;
                               v1::PutScanRequest request;
                               v1::PutScanResponse response;
                               return stub->PutScan(&context, request, &response);
                             }),
               ServiceUnavailable);
  EXPECT_EQ(attempts, 3);
  EXPECT_GE(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(150)) << "50 + 100 ms of backoff";
}

TEST(MissionServiceCalls, ErrorsRetryingCannotFixAreReturnedAtOnce) {
  RetrySettings retry;
  CallCanceller canceller;
  int attempts = 0;
  const grpc::Status status =
      CallWithRetry("x", std::chrono::milliseconds(100), retry, canceller, [&](grpc::ClientContext&) {
        ++attempts;
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "bad scan");
      });
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(attempts, 1);
}

TEST(MissionServiceCalls, ShuttingDownCutsABackoffShort) {
  RetrySettings retry{.max_attempts = 100,
                      .initial_backoff = std::chrono::milliseconds(2000),
                      .max_backoff = std::chrono::milliseconds(2000)};
  CallCanceller canceller;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    canceller.CancelAll();
  });
  const auto started = std::chrono::steady_clock::now();
  EXPECT_THROW(CallWithRetry("x", std::chrono::milliseconds(100), retry, canceller,
                             [&](grpc::ClientContext&) { return grpc::Status(grpc::StatusCode::UNAVAILABLE, "down"); }),
               ServiceUnavailable);
  stopper.join();
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(1000));
  int attempts = 0;
  EXPECT_THROW(CallWithRetry("y", std::chrono::milliseconds(100), retry, canceller,
                             [&](grpc::ClientContext&) {
                               ++attempts;
                               return grpc::Status::OK;
                             }),
               ServiceUnavailable);
  EXPECT_EQ(attempts, 0) << "no call starts after shutdown";
}

}  // namespace
}  // namespace vantage::mission
