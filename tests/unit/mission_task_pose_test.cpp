#include <gtest/gtest.h>

#include <cmath>

#include "mission/lib/task_pose.hpp"
#include "vantage/geometry/pose.hpp"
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

}  // namespace
}  // namespace vantage::mission
