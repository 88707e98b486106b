#include <gtest/gtest.h>

#include <cmath>

#include "mission/lib/rescan_route.hpp"
#include "vantage/common/pose.hpp"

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

}  // namespace
}  // namespace vantage::mission
