#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "vantage/thermal_model/plane_projection.hpp"

namespace vantage::thermal_model {
namespace {

void ExpectRightHandedOnPlane(const PlaneFrame& frame, const Eigen::Vector3d& normal, double offset_m) {
  EXPECT_NEAR(frame.axis_u.norm(), 1.0, 1e-12);
  EXPECT_NEAR(frame.axis_v.norm(), 1.0, 1e-12);
  EXPECT_NEAR(frame.axis_u.dot(frame.axis_v), 0.0, 1e-12);
  EXPECT_NEAR((frame.axis_u.cross(frame.axis_v) - frame.normal).norm(), 0.0, 1e-12);
  EXPECT_NEAR((frame.normal - normal.normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(frame.normal.dot(frame.origin), offset_m, 1e-12);
}

TEST(PlaneProjection, WallFramesReadUpright) {
  // The wall x = 2 seen from −x (normal −X, offset −2).
  const Eigen::Vector3d normal(-1, 0, 0);
  const PlaneFrame frame = FrameOnPlane(normal, -2.0, {5, 1, 1});
  ExpectRightHandedOnPlane(frame, normal, -2.0);
  EXPECT_NEAR(frame.axis_u.z(), 0.0, 1e-12);
  EXPECT_NEAR(frame.axis_v.z(), 1.0, 1e-12);
  EXPECT_NEAR((frame.origin - Eigen::Vector3d(2, 1, 1)).norm(), 0.0, 1e-12);
  // A wall tilted 10° off vertical keeps u horizontal and v upwards.
  const Eigen::Vector3d tilted(std::cos(10 * M_PI / 180), 0, std::sin(10 * M_PI / 180));
  const PlaneFrame leaning = FrameOnPlane(tilted, 1.0, Eigen::Vector3d::Zero());
  ExpectRightHandedOnPlane(leaning, tilted, 1.0);
  EXPECT_NEAR(leaning.axis_u.z(), 0.0, 1e-12);
  EXPECT_GT(leaning.axis_v.z(), 0.9);
}

TEST(PlaneProjection, FloorAndCeilingFramesFollowWorldX) {
  const PlaneFrame floor = FrameOnPlane({0, 0, 1}, 0.0, {1, 2, 3});
  ExpectRightHandedOnPlane(floor, {0, 0, 1}, 0.0);
  EXPECT_NEAR((floor.axis_u - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  const PlaneFrame ceiling = FrameOnPlane({0, 0, -2}, -5.0, {1, 2, 3});  // an unnormalised normal: z = 2.5
  ExpectRightHandedOnPlane(ceiling, {0, 0, -1}, -2.5);
  EXPECT_NEAR(ceiling.origin.z(), 2.5, 1e-12);
}

TEST(PlaneProjection, ProjectionDropsTheNormalComponentAndLiftInvertsIt) {
  const Eigen::Vector3d normal = Eigen::Vector3d(1, 2, 0.5).normalized();
  const PlaneFrame frame = FrameOnPlane(normal, 3.0, {1, 1, 1});
  const std::vector<Eigen::Vector3d> on_plane{frame.origin, frame.origin + 2 * frame.axis_u - frame.axis_v};
  std::vector<Eigen::Vector3d> scattered;
  for (const auto& point : on_plane) scattered.push_back(point + 0.04 * normal);
  const auto uv = ProjectOntoPlane(scattered, frame);
  ASSERT_EQ(uv.size(), 2u);
  EXPECT_NEAR((uv[0] - Eigen::Vector2d(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((uv[1] - Eigen::Vector2d(2, -1)).norm(), 0.0, 1e-12);
  for (std::size_t i = 0; i < uv.size(); ++i) {
    EXPECT_NEAR((LiftFromPlane(uv[i], frame) - on_plane[i]).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace vantage::thermal_model
