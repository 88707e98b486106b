#include <gtest/gtest.h>

#include <cmath>

#include "mission/lib/rescan_route.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::mission {
namespace {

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

TEST(MissionRescanRoute, WithoutAPathTheRobotStepsSidewaysAlternatingSides) {
  // Facing +Y at (2, 1): the first failure steps to its left (-X), the second to its right (+X).
  const Eigen::Isometry3d prior = PlanarPose(2.0, 1.0, M_PI / 2, 1.4);
  const v1::Pose2D left = Sidestep(prior, 1, 0.3);
  EXPECT_NEAR(left.x(), 1.7, 1e-9);
  EXPECT_NEAR(left.y(), 1.0, 1e-9);
  EXPECT_NEAR(left.yaw_rad(), M_PI / 2, 1e-9) << "still facing the way the scan faced";
  const v1::Pose2D right = Sidestep(prior, 2, 0.3);
  EXPECT_NEAR(right.x(), 2.3, 1e-9);
  EXPECT_NEAR(right.y(), 1.0, 1e-9);
}

TEST(MissionRescanRoute, ARouteIsAsLongAsItsLegs) {
  EXPECT_DOUBLE_EQ(RouteLength({At(0, 0), At(6, 0), At(6, 4)}), 10.0);
  EXPECT_DOUBLE_EQ(RouteLength({At(1, 1)}), 0.0);
  EXPECT_DOUBLE_EQ(RouteLength({}), 0.0);
}

TEST(MissionRescanRoute, ARescanPlanRetreatsAlongAnNbvPathElseSidesteps) {
  v1::Mission mission;
  mission.set_phase(v1::PHASE_MEP);
  mission.mutable_settings()->set_scanner_height_m(1.2);
  LastRegistration failed;
  failed.header.set_sequence(4);
  // Odometry says the failed scan stood at (2, 1) facing +Y; the last registered scan's odometry and pose agree.
  *failed.header.mutable_odometry_pose() = ToProto(PlanarPose(2.0, 1.0, M_PI / 2, 1.4), "odom");
  RegisteredScan previous;
  previous.sequence = 3;
  previous.odometry_pose = ToProto(PlanarPose(0.0, 0.0, 0.0, 1.4), "odom");
  previous.estimated_pose = ToProto(PlanarPose(0.0, 0.0, 0.0, 1.4), "mission");
  StoredPlan away;
  away.kind = "nbv";
  for (const v1::Pose2D& waypoint : {At(0, 0), At(6, 0), At(6, 4)}) *away.plan.add_path() = waypoint;

  const RescanPlan back = PlanRescan(mission, failed, {previous}, away, 1, 0.3);
  EXPECT_TRUE(back.retreats);
  EXPECT_EQ(back.plan.after_scan(), 4u);
  EXPECT_EQ(back.plan.phase(), v1::PHASE_MEP);
  EXPECT_DOUBLE_EQ(back.plan.scanner_height_m(), 1.2);
  ASSERT_EQ(back.plan.path_size(), 2);
  EXPECT_NEAR(back.plan.next_pose().x(), 5.0, 1e-9);
  EXPECT_NEAR(back.plan.path_length_m(), 1.0, 1e-9) << "over the route's own waypoints, (6,0) -> (5,0)";

  // A rescan plan is no path to retreat along: sidestep from the odometry pose instead.
  away.kind = "rescan";
  const RescanPlan aside = PlanRescan(mission, failed, {previous}, away, 1, 0.3);
  EXPECT_FALSE(aside.retreats);
  ASSERT_EQ(aside.plan.path_size(), 1);
  EXPECT_NEAR(aside.plan.next_pose().x(), 1.7, 1e-9);
  EXPECT_NEAR(aside.plan.next_pose().y(), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(aside.plan.path_length_m(), 0.3);
  EXPECT_FALSE(PlanRescan(mission, failed, {previous}, std::nullopt, 1, 0.3).retreats);

  // Nothing registered yet: rescan where the robot stands.
  const RescanPlan stay = PlanRescan(mission, failed, {}, std::nullopt, 1, 0.3);
  EXPECT_FALSE(stay.retreats);
  EXPECT_EQ(stay.plan.path_size(), 0);
  EXPECT_FALSE(stay.plan.has_next_pose());
}

}  // namespace
}  // namespace vantage::mission
