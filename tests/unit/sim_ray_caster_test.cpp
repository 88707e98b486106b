#include <gtest/gtest.h>

#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {
namespace {

TEST(RayCaster, HitsAKnownWallAtTheAnalyticDistance) {
  TriangleMesh mesh;
  // A wall in the plane x = 4, facing -x, spanning y ∈ [-2, 2], z ∈ [0, 3].
  AddQuad(mesh, {4, 2, 0}, {0, -4, 0}, {0, 0, 3}, SurfaceClass::kWall);
  AddQuad(mesh, {-5, -5, 0}, {10, 0, 0}, {0, 10, 0}, SurfaceClass::kFloor);
  const RayCaster caster(mesh);

  const RayHit straight = caster.Cast({0, 0, 1.5}, {1, 0, 0}, 100);
  ASSERT_TRUE(straight.hit);
  EXPECT_NEAR(straight.distance_m, 4.0, 1e-5);
  EXPECT_EQ(mesh.classes[straight.triangle], SurfaceClass::kWall);
  EXPECT_NEAR(straight.normal.x(), -1.0, 1e-6);

  // 20° to the side: 4 / cos 20°.
  const RayHit slanted = caster.Cast({0, 0, 1.5}, {std::cos(M_PI / 9), std::sin(M_PI / 9), 0}, 100);
  ASSERT_TRUE(slanted.hit);
  EXPECT_NEAR(slanted.distance_m, 4.0 / std::cos(M_PI / 9), 1e-5);

  // Straight down onto the floor from 1.5 m.
  const RayHit down = caster.Cast({1, 1, 1.5}, {0, 0, -1}, 100);
  ASSERT_TRUE(down.hit);
  EXPECT_NEAR(down.distance_m, 1.5, 1e-6);
  EXPECT_EQ(mesh.classes[down.triangle], SurfaceClass::kFloor);

  EXPECT_FALSE(caster.Cast({0, 0, 1.5}, {-1, 0, 0}, 100).hit);  // nothing behind
  EXPECT_FALSE(caster.Cast({0, 0, 1.5}, {1, 0, 0}, 3.9).hit);   // beyond the maximum range
}

TEST(RayCaster, FanAgreesWithSingleRays) {
  const World world = MakeTwoRooms(1);
  const RayCaster caster(world.mesh);
  const Eigen::Vector3d origin(2.0, 2.0, 1.4);
  std::vector<Eigen::Vector3f> directions;
  for (int i = 0; i < 1000; ++i) {
    const double a = i * 0.0123, e = -1.0 + 2.5 * i / 1000.0;
    directions.emplace_back(
        Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)).cast<float>());
  }
  const auto fan = caster.CastFan(origin, directions, 70.0);
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const RayHit single = caster.Cast(origin, directions[i].cast<double>(), 70.0);
    ASSERT_EQ(fan[i].hit, single.hit);
    EXPECT_NEAR(fan[i].distance_m, single.distance_m, 1e-5);
  }
}

}  // namespace
}  // namespace vantage::sim
