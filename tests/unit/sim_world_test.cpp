#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "sim/mesh_io/surface_sampling.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/world.hpp"
#include "support/mesh_areas.hpp"

namespace vantage::sim {
namespace {

using testing::AreaByClass;

TEST(TwoRooms, ExposedAreaMatchesTheLayout) {
  const World world = MakeWorld("two_rooms", 3);
  auto area = AreaByClass(world.mesh);
  // Per room: two 7 × 3 walls, one 5 × 3 wall, the door wall 5 × 3 less the 1 × 2.1 opening.
  EXPECT_NEAR(area[SurfaceClass::kWall], 2 * (2 * 21.0 + 15.0 + 15.0 - 2.1), 1e-9);
  // Floors of both rooms and the threshold, less what the column and furniture stand on.
  EXPECT_NEAR(area[SurfaceClass::kFloor], 70.0 + 0.2 - 0.16 - 0.96 - 1.28 - 0.5, 1e-9);
  EXPECT_NEAR(area[SurfaceClass::kCeiling], 70.0 - 0.16, 1e-9);
  EXPECT_NEAR(area[SurfaceClass::kColumn], 4 * 0.4 * 3.0, 1e-9);
  EXPECT_NEAR(area[SurfaceClass::kDoor], 0.2 + 2 * 0.2 * 2.1, 1e-9);
  EXPECT_NEAR(area[SurfaceClass::kFurniture], 3.96 + 4.88 + 5.9, 1e-9);
}

TEST(TwoRooms, SeedMovesObjectsButNotTheRooms) {
  const World a = MakeTwoRooms(1), b = MakeTwoRooms(2), a_again = MakeTwoRooms(1);
  EXPECT_EQ(a.mesh.vertices, a_again.mesh.vertices);
  EXPECT_NE(a.mesh.vertices, b.mesh.vertices);
  EXPECT_NEAR(TotalArea(a.mesh), TotalArea(b.mesh), 1e-9);
}

TEST(TwoRooms, MeshIsClosedSeenFromInside) {
  const World world = MakeTwoRooms(5);
  const RayCaster caster(world.mesh);
  const Eigen::Vector3d origin(world.default_start.x, world.default_start.y, 1.4);
  int escaped = 0;
  for (int i = 0; i < 2000; ++i) {
    const double azimuth = i * 0.7, elevation = std::asin(-1.0 + 2.0 * ((i * 0.618034) - std::floor(i * 0.618034)));
    const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                    std::sin(elevation));
    if (!caster.Cast(origin, direction, 100.0).hit) ++escaped;
  }
  EXPECT_EQ(escaped, 0);
}

TEST(TwoRooms, FootprintQueries) {
  const World world = MakeTwoRooms(7);
  const auto& start = world.default_start;
  EXPECT_TRUE(FootprintFree(world, start.x, start.y, start.yaw_rad));
  EXPECT_TRUE(IsFreeInterior(world, 10.0, 0.5));
  EXPECT_FALSE(IsFreeInterior(world, 7.1, 0.5));      // inside the dividing wall
  EXPECT_FALSE(IsFreeInterior(world, -0.1, 2.0));     // outside
  EXPECT_FALSE(FootprintFree(world, 0.2, 2.5, 0.0));  // overlaps the outer wall
  EXPECT_TRUE(FootprintFree(world, 0.3, 2.5, 0.0));
  EXPECT_FALSE(FootprintFree(world, 0.3, 2.5, M_PI / 4));  // the same spot turned: the corners reach the wall
  // The door is 1 m wide: the base drives through it lengthwise.
  double door_y = -1;
  for (double y = 0.5; y < 4.5; y += 0.01) {
    if (IsFreeInterior(world, 7.1, y)) {
      door_y = y + 0.5;
      break;
    }
  }
  ASSERT_GT(door_y, 0);
  EXPECT_TRUE(FootprintFree(world, 7.1, door_y, 0.0));
  EXPECT_FALSE(FootprintFree(world, 7.1, door_y + 0.4, 0.0));  // off-centre: a side hits the jamb
}

TEST(SurfaceSampling, WeightsAddUpToTheArea) {
  const World world = MakeTwoRooms(3);
  const auto samples = SampleSurface(world.mesh, 0.1);
  double area = 0;
  for (const auto& sample : samples) area += sample.area_m2;
  EXPECT_NEAR(area, TotalArea(world.mesh), 1e-6);
  EXPECT_NEAR(static_cast<double>(samples.size()), TotalArea(world.mesh) / 0.01,
              0.02 * static_cast<double>(samples.size()));
}

}  // namespace
}  // namespace vantage::sim
