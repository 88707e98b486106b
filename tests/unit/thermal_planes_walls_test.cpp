// Walls close together stay apart: two parallel wall faces 10 cm apart seen from one room, and the two faces of a
// 10 cm partition wall seen from the rooms on either side; the outer walls, floor and ceiling the two rooms share are
// one plane each. Coplanar surfaces of two rooms that a 20 cm partition separates stay two planes each.

#include <gtest/gtest.h>

#include "thermal_planes_scenes.hpp"
#include "vantage/thermal_model/plane_map.hpp"

namespace vantage::thermal_model {
namespace {

using test::ScannerPose;
using test::Scene;

TEST(ThermalPlanesWalls, TwoParallelWallFaces10CmApartStayTwoPlanes) {
  // A 6 × 4 × 3 m room whose x = 6 wall steps 10 cm back for y > 2 (a recess), joined by a 10 cm return.
  Scene scene;
  test::AddBoxRoom(scene, {0, 0, 0}, {6, 4, 3});
  const int east = 1;
  scene.rectangles.erase(std::remove_if(scene.rectangles.begin(), scene.rectangles.end(),
                                        [&](const test::Rectangle& r) { return r.plane == east; }),
                         scene.rectangles.end());
  scene.AddAxisRectangle(east, 0, 6.0, {0.0, 0.0}, {2.0, 3.0});
  const int recess = scene.AddPlane(PlaneLabel::kWall, {-1, 0, 0}, "recess");
  scene.AddAxisRectangle(recess, 0, 6.1, {2.0, 0.0}, {4.0, 3.0});
  const int step = scene.AddPlane(PlaneLabel::kOther, {0, 1, 0}, "return");
  scene.AddAxisRectangle(step, 1, 2.0, {0.0, 6.0}, {3.0, 6.1});
  // The floor and ceiling reach into the recess.
  const int floor_strip = 4;
  scene.AddAxisRectangle(floor_strip, 2, 0.0, {6.0, 2.0}, {6.1, 4.0});
  scene.AddAxisRectangle(floor_strip + 1, 2, 3.0, {6.0, 2.0}, {6.1, 4.0});
  const std::vector<Eigen::Isometry3d> poses = {ScannerPose(3.0, 2.0, 1.4, 0.0)};
  const std::vector<Plane> planes = test::BuildPlanes(scene, poses, 7);
  SCOPED_TRACE(test::Describe(planes));
  const std::vector<const Plane*> matches = test::ExpectPlanesFound(scene, planes, poses, 0.05, 0.02, 0.3);
  ASSERT_NE(matches[east], nullptr);
  ASSERT_NE(matches[static_cast<std::size_t>(recess)], nullptr);
  EXPECT_NE(matches[east], matches[static_cast<std::size_t>(recess)]);
  EXPECT_NEAR(matches[static_cast<std::size_t>(recess)]->offset_m - matches[east]->offset_m, -0.1, 0.005);
  // Four walls, the recess, floor, ceiling, and perhaps the 10 cm return (0.3 m²).
  EXPECT_GE(planes.size(), 7U) << test::Describe(planes);
  EXPECT_LE(planes.size(), 8U) << test::Describe(planes);
}

TEST(ThermalPlanesWalls, APartitionWallsTwoFacesSeenFromTwoRoomsAreTwoPlanes) {
  // Rooms x 0..3 and 3.1..6.1 (y 0..4, z 0..3) behind a 10 cm partition; each scanned from its centre.
  Scene scene;
  const int floor = scene.AddPlane(PlaneLabel::kFloor, {0, 0, 1}, "floor");
  const int ceiling = scene.AddPlane(PlaneLabel::kCeiling, {0, 0, -1}, "ceiling");
  const int south = scene.AddPlane(PlaneLabel::kWall, {0, 1, 0}, "south");
  const int north = scene.AddPlane(PlaneLabel::kWall, {0, -1, 0}, "north");
  const int west = scene.AddPlane(PlaneLabel::kWall, {1, 0, 0}, "west");
  const int east = scene.AddPlane(PlaneLabel::kWall, {-1, 0, 0}, "east");
  const int face_a = scene.AddPlane(PlaneLabel::kWall, {-1, 0, 0}, "partition, room A side");
  const int face_b = scene.AddPlane(PlaneLabel::kWall, {1, 0, 0}, "partition, room B side");
  for (const auto& [x0, x1] : {std::pair{0.0, 3.0}, std::pair{3.1, 6.1}}) {
    scene.AddAxisRectangle(floor, 2, 0.0, {x0, 0.0}, {x1, 4.0});
    scene.AddAxisRectangle(ceiling, 2, 3.0, {x0, 0.0}, {x1, 4.0});
    scene.AddAxisRectangle(south, 1, 0.0, {0.0, x0}, {3.0, x1});
    scene.AddAxisRectangle(north, 1, 4.0, {0.0, x0}, {3.0, x1});
  }
  scene.AddAxisRectangle(west, 0, 0.0, {0.0, 0.0}, {4.0, 3.0});
  scene.AddAxisRectangle(east, 0, 6.1, {0.0, 0.0}, {4.0, 3.0});
  scene.AddAxisRectangle(face_a, 0, 3.0, {0.0, 0.0}, {4.0, 3.0});
  scene.AddAxisRectangle(face_b, 0, 3.1, {0.0, 0.0}, {4.0, 3.0});
  const std::vector<Eigen::Isometry3d> poses = {ScannerPose(1.5, 2.0, 1.4, 10.0), ScannerPose(4.6, 2.0, 1.4, -30.0)};
  const std::vector<Plane> planes = test::BuildPlanes(scene, poses, 7);
  SCOPED_TRACE(test::Describe(planes));
  const std::vector<const Plane*> matches = test::ExpectPlanesFound(scene, planes, poses, 0.05, 0.02, 0.3);
  ASSERT_NE(matches[static_cast<std::size_t>(face_a)], nullptr);
  ASSERT_NE(matches[static_cast<std::size_t>(face_b)], nullptr);
  EXPECT_NE(matches[static_cast<std::size_t>(face_a)], matches[static_cast<std::size_t>(face_b)]);
  EXPECT_NEAR(matches[static_cast<std::size_t>(face_a)]->offset_m, -3.0, 0.005);
  EXPECT_NEAR(matches[static_cast<std::size_t>(face_b)]->offset_m, 3.1, 0.005);
  // The shared floor, ceiling, south and north walls are one plane each across the partition: 8 planes.
  EXPECT_EQ(planes.size(), 8U) << test::Describe(planes);
}

TEST(ThermalPlanesWalls, CoplanarWallsOfTwoRoomsAcrossA20CmPartitionStayTwoPlanes) {
  // Rooms x 0..4 and 4.2..8.2 (y 0..4, z 0..3) behind a 20 cm partition (the basement's walls), no door: each room's
  // floor, ceiling, south and north walls are coplanar with the other's but nothing joins them, so each is its own
  // plane, its polygon its own room's (the area check of ExpectPlanesFound fails for a polygon spanning both).
  Scene scene;
  std::vector<int> own_room_planes;
  for (const auto& [x0, x1] : {std::pair{0.0, 4.0}, std::pair{4.2, 8.2}}) {
    const int floor = scene.AddPlane(PlaneLabel::kFloor, {0, 0, 1}, "floor");
    const int ceiling = scene.AddPlane(PlaneLabel::kCeiling, {0, 0, -1}, "ceiling");
    const int south = scene.AddPlane(PlaneLabel::kWall, {0, 1, 0}, "south");
    const int north = scene.AddPlane(PlaneLabel::kWall, {0, -1, 0}, "north");
    const int west = scene.AddPlane(PlaneLabel::kWall, {1, 0, 0}, "west");
    const int east = scene.AddPlane(PlaneLabel::kWall, {-1, 0, 0}, "east");
    scene.AddAxisRectangle(floor, 2, 0.0, {x0, 0.0}, {x1, 4.0});
    scene.AddAxisRectangle(ceiling, 2, 3.0, {x0, 0.0}, {x1, 4.0});
    scene.AddAxisRectangle(south, 1, 0.0, {0.0, x0}, {3.0, x1});
    scene.AddAxisRectangle(north, 1, 4.0, {0.0, x0}, {3.0, x1});
    scene.AddAxisRectangle(west, 0, x0, {0.0, 0.0}, {4.0, 3.0});
    scene.AddAxisRectangle(east, 0, x1, {0.0, 0.0}, {4.0, 3.0});
    own_room_planes.insert(own_room_planes.end(), {floor, ceiling, south, north});
  }
  const std::vector<Eigen::Isometry3d> poses = {ScannerPose(2.0, 2.0, 1.4, 10.0), ScannerPose(6.2, 2.0, 1.4, -30.0)};
  const std::vector<Plane> planes = test::BuildPlanes(scene, poses, 11);
  SCOPED_TRACE(test::Describe(planes));
  const std::vector<const Plane*> matches = test::ExpectPlanesFound(scene, planes, poses, 0.05, 0.02, 0.3);
  // Room A's floor, ceiling, south and north are not room B's.
  for (std::size_t k = 0; k < 4; ++k) {
    const auto a = static_cast<std::size_t>(own_room_planes[k]);
    const auto b = static_cast<std::size_t>(own_room_planes[k + 4]);
    ASSERT_NE(matches[a], nullptr);
    ASSERT_NE(matches[b], nullptr);
    EXPECT_NE(matches[a], matches[b]) << scene.planes[a].name;
    for (const Eigen::Vector3d& vertex : matches[a]->vertices) EXPECT_LE(vertex.x(), 4.0 + 0.05);
    for (const Eigen::Vector3d& vertex : matches[b]->vertices) EXPECT_GE(vertex.x(), 4.2 - 0.05);
  }
  EXPECT_EQ(planes.size(), 12U) << test::Describe(planes);
}

}  // namespace
}  // namespace vantage::thermal_model
