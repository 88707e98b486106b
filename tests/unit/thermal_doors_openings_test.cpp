#include <gtest/gtest.h>

#include <cstdio>

#include "thermal_voxels_synthetic.hpp"
#include "vantage/thermal_model/doors.hpp"

namespace vantage::thermal_model {
namespace {

using synthetic::MakePlane;

constexpr double kHeight = 2.7;

// The wall x = x_m facing `facing` (±X) from y 0 to 6 m, with a door notch from y 2.0 to 2.9 m, 2.05 m high.
Plane WallWithDoorNotch(std::uint32_t id, double x_m, double facing,
                        std::vector<std::vector<Eigen::Vector3d>> holes = {}) {
  return MakePlane(id, PlaneLabel::kWall, Eigen::Vector3d(facing, 0, 0),
                   {{x_m, 0, 0},
                    {x_m, 2.0, 0},
                    {x_m, 2.0, 2.05},
                    {x_m, 2.9, 2.05},
                    {x_m, 2.9, 0},
                    {x_m, 6, 0},
                    {x_m, 6, kHeight},
                    {x_m, 0, kHeight}},
                   std::move(holes));
}

std::vector<Eigen::Vector3d> Rectangle(double x_m, double y0, double y1, double z0, double z1) {
  return {{x_m, y0, z0}, {x_m, y1, z0}, {x_m, y1, z1}, {x_m, y0, z1}};
}

TEST(ThermalDoors, AWallWithADoorAndAWindowHasOneDoor) {
  const Plane wall = WallWithDoorNotch(1, 0.0, 1.0, {Rectangle(0.0, 4.0, 5.0, 0.9, 2.1)});  // the window
  const std::vector<Door> doors = FindWallDoors(wall, DoorSettings{});
  ASSERT_EQ(doors.size(), 1u);
  const Door& door = doors.front();
  EXPECT_EQ(door.wall_plane_id, 1u);
  EXPECT_NEAR((door.centre_mission - Eigen::Vector3d(0, 2.45, 1.025)).norm(), 0.0, 0.03);
  EXPECT_NEAR(door.width_m, 0.9, 0.03);
  EXPECT_NEAR(door.height_m, 2.05, 0.03);
  EXPECT_NEAR((door.front_mission - Eigen::Vector3d(0.4, 2.45, 0)).norm(), 0.0, 0.03);
  EXPECT_NEAR((door.back_mission - Eigen::Vector3d(-0.4, 2.45, 0)).norm(), 0.0, 0.03);
}

TEST(ThermalDoors, AHoleReachingTheFloorIsADoorAndTooNarrowOrLowOnesAreNot) {
  // A doorway whose threshold left a 3 cm strip of wall under it, a 40 cm slot (narrower than the robot's 0.565 m)
  // and a 1.2 m hatch at floor level.
  const Plane wall = synthetic::WallAtX(
      1, 0.0, 0.0, 6.0, kHeight,
      {Rectangle(0.0, 0.5, 1.4, 0.03, 2.0), Rectangle(0.0, 2.5, 2.9, 0.0, 2.0), Rectangle(0.0, 4.0, 5.0, 0.03, 1.2)});
  const std::vector<Door> doors = FindWallDoors(wall, DoorSettings{});
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_NEAR((doors.front().centre_mission - Eigen::Vector3d(0, 0.95, 1.0)).norm(), 0.0, 0.03);
  EXPECT_NEAR(doors.front().width_m, 0.9, 0.03);
  EXPECT_NEAR(doors.front().height_m, 2.0, 0.03);
  // A floor, not a wall, has no doors.
  EXPECT_TRUE(FindWallDoors(synthetic::FloorRect(2, 0, 4, 0, 4), DoorSettings{}).empty());
}

// Two 4 × 6 m rooms side by side, the partition at x = 4 (faces at 3.95 and 4.05) with the doorway through both.
std::vector<Plane> TwoRoomPlanes() {
  return {
      synthetic::FloorRect(1, 0.0, 8.0, 0.0, 6.0),
      synthetic::WallAtX(2, 0.0, 0.0, 6.0, kHeight),
      MakePlane(3, PlaneLabel::kWall, -Eigen::Vector3d::UnitX(), Rectangle(8.0, 0.0, 6.0, 0.0, kHeight)),
      MakePlane(4, PlaneLabel::kWall, Eigen::Vector3d::UnitY(),
                {{0, 0, 0}, {8, 0, 0}, {8, 0, kHeight}, {0, 0, kHeight}}),
      MakePlane(5, PlaneLabel::kWall, -Eigen::Vector3d::UnitY(),
                {{0, 6, 0}, {8, 6, 0}, {8, 6, kHeight}, {0, 6, kHeight}}),
      WallWithDoorNotch(6, 3.95, -1.0),
      WallWithDoorNotch(7, 4.05, 1.0),
  };
}

TEST(ThermalDoors, TheDoorwayThroughBothFacesIsOneDoorJoiningTwoRooms) {
  const std::vector<Plane> planes = TwoRoomPlanes();
  const RoomMap rooms = FindRooms(planes, DoorSettings{});
  EXPECT_EQ(rooms.room_count, 2u);
  const std::uint32_t west = rooms.At({2.0, 3.0, 0.0});
  const std::uint32_t east = rooms.At({6.0, 3.0, 0.0});
  EXPECT_NE(west, 0u);
  EXPECT_NE(east, 0u);
  EXPECT_NE(west, east);
  const std::vector<Door> doors = FindDoors(planes, DoorSettings{});
  ASSERT_EQ(doors.size(), 1u);
  const Door& door = doors.front();
  EXPECT_NEAR((door.centre_mission - Eigen::Vector3d(4.0, 2.45, 1.025)).norm(), 0.0, 0.03);
  EXPECT_NEAR(door.width_m, 0.9, 0.03);
  EXPECT_NEAR(door.height_m, 2.05, 0.03);
  EXPECT_EQ(door.wall_plane_id, 6u);
  // The first face (x = 3.95) faces west: its front is the west room.
  EXPECT_EQ(door.front_room, west);
  EXPECT_EQ(door.back_room, east);
}

TEST(ThermalDoors, ARoomsCoverageCountsItsFloorAndTheWallsFacingIntoIt) {
  const std::vector<Plane> planes = TwoRoomPlanes();
  ThermalVoxelModel model;
  model.SetPlanes(planes);
  // One scan in the west room: every point of its floor and walls, none beyond the partition's west face.
  ThermalPoints west;
  for (const Plane& plane : planes) {
    const ThermalPoints all = synthetic::SamplePlane(plane, [](const Eigen::Vector3d&) { return 20.0; }, {});
    for (std::size_t i = 0; i < all.points_mission.size(); ++i) {
      if (all.points_mission[i].x() > 3.97) continue;
      west.points_mission.push_back(all.points_mission[i]);
      west.temperature_c.push_back(all.temperature_c[i]);
      west.weight.push_back(all.weight[i]);
    }
  }
  model.AddScan(1, west);
  const RoomMap rooms = FindRooms(planes, DoorSettings{});
  const std::vector<RoomCoverage> coverage = RoomCoverages(model.Maps(), rooms);
  ASSERT_EQ(coverage.size(), 2u);
  const RoomCoverage& west_room = coverage[rooms.At({2, 3, 0}) - 1];
  const RoomCoverage& east_room = coverage[rooms.At({6, 3, 0}) - 1];
  // Floor 24 m² less the partition's strip, walls 6 + 6 + 4 + 4 m long and 2.7 m high less the door (1.8 m²).
  const double expected_m2 = 4.0 * 6.0 + 20.0 * 2.7 - 0.9 * 2.05;
  EXPECT_NEAR(west_room.area_m2, expected_m2, 0.05 * expected_m2);
  EXPECT_NEAR(east_room.area_m2, expected_m2, 0.05 * expected_m2);
  std::printf("west room %.2f m² (expected %.2f) %.1f %% sensed, east room %.2f m² %.1f %% sensed\n", west_room.area_m2,
              expected_m2, 100 * west_room.Share(), east_room.area_m2, 100 * east_room.Share());
  EXPECT_GT(west_room.Share(), 0.97);
  EXPECT_LT(east_room.Share(), 0.03);
}

TEST(ThermalDoors, SettingsAreChecked) {
  EXPECT_FALSE(DoorSettings{}.Validate());
  EXPECT_NEAR(DoorSettings{}.MinWidthM(), 0.565, 1e-12);
  DoorSettings bad;
  bad.max_width_m = 0.5;
  EXPECT_TRUE(bad.Validate());
  bad = {};
  bad.raster_m = 0.0;
  EXPECT_TRUE(bad.Validate());
}

}  // namespace
}  // namespace vantage::thermal_model
