// The plane map on analytic rooms: a box room from its centre, an L-shaped room from two scans, a wall with a door
// and a window. Each ground-truth plane is asserted by the wall-climbing paper's indexes (dc, dv, a), its label and
// its area; and no plane is reported that matches nothing.

#include <gtest/gtest.h>

#include "thermal_planes_scenes.hpp"
#include "vantage/thermal_model/plane_map.hpp"

namespace vantage::thermal_model {
namespace {

using test::ScannerPose;
using test::Scene;

std::size_t Count(const std::vector<Plane>& planes, PlaneLabel label) {
  return static_cast<std::size_t>(
      std::count_if(planes.begin(), planes.end(), [&](const Plane& p) { return p.label == label; }));
}

TEST(ThermalPlanesRoom, ABoxRoomFromItsCentreIsSixPlanesWithTheirLabels) {
  Scene scene;
  test::AddBoxRoom(scene, {0, 0, 0}, {6, 4, 3});
  const std::vector<Eigen::Isometry3d> poses = {ScannerPose(3.0, 2.0, 1.4, 20.0)};
  const std::vector<Plane> planes = test::BuildPlanes(scene, poses, 1);
  ASSERT_EQ(planes.size(), 6U);
  EXPECT_EQ(Count(planes, PlaneLabel::kWall), 4U);
  EXPECT_EQ(Count(planes, PlaneLabel::kFloor), 1U);
  EXPECT_EQ(Count(planes, PlaneLabel::kCeiling), 1U);
  test::ExpectPlanesFound(scene, planes, poses, 0.03, 0.02, 0.3);
  for (const Plane& plane : planes) {
    EXPECT_GT(plane.confidence, 0.7);
    EXPECT_LT(plane.rmse_m, 0.01);
    EXPECT_FALSE(plane.triangles.empty());
  }
}

TEST(ThermalPlanesRoom, AnLShapedRoomFromTwoScansIsSixWallsAFloorAndACeiling) {
  Scene scene;
  const int floor = scene.AddPlane(PlaneLabel::kFloor, {0, 0, 1}, "floor");
  const int ceiling = scene.AddPlane(PlaneLabel::kCeiling, {0, 0, -1}, "ceiling");
  for (const int plane : {floor, ceiling}) {
    const double z = plane == floor ? 0.0 : 2.8;
    scene.AddAxisRectangle(plane, 2, z, {0, 0}, {7, 3});
    scene.AddAxisRectangle(plane, 2, z, {0, 3}, {3, 7});
  }
  // The outline (0,0) (7,0) (7,3) (3,3) (3,7) (0,7): six walls facing in.
  scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {0, 1, 0}, "south"), 1, 0.0, {0, 0}, {2.8, 7});
  scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {-1, 0, 0}, "east"), 0, 7.0, {0, 0}, {3, 2.8});
  scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {0, -1, 0}, "inner south"), 1, 3.0, {0, 3}, {2.8, 7});
  scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {-1, 0, 0}, "inner east"), 0, 3.0, {3, 0}, {7, 2.8});
  scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {0, -1, 0}, "north"), 1, 7.0, {0, 0}, {2.8, 3});
  scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {1, 0, 0}, "west"), 0, 0.0, {0, 0}, {7, 2.8});
  const std::vector<Eigen::Isometry3d> poses = {ScannerPose(5.0, 1.5, 1.4, 0.0), ScannerPose(1.5, 5.0, 1.4, 90.0)};
  const std::vector<Plane> planes = test::BuildPlanes(scene, poses, 1);
  EXPECT_EQ(planes.size(), 8U) << test::Describe(planes);
  EXPECT_EQ(Count(planes, PlaneLabel::kWall), 6U);
  EXPECT_EQ(Count(planes, PlaneLabel::kFloor), 1U);
  EXPECT_EQ(Count(planes, PlaneLabel::kCeiling), 1U);
  test::ExpectPlanesFound(scene, planes, poses, 0.05, 0.02, 0.3);
}

TEST(ThermalPlanesRoom, AWallWithADoorAndAWindowIsOnePlaneWithTheWindowAsAHole) {
  Scene scene;
  test::AddBoxRoom(scene, {0, 0, 0}, {5, 4, 3});
  // Replace the x = 5 wall by one with a door (y 0.8..1.7, z 0..2.1) and a window (y 2.3..3.5, z 0.9..2.0).
  scene.rectangles.erase(std::remove_if(scene.rectangles.begin(), scene.rectangles.end(),
                                        [](const test::Rectangle& r) { return r.plane == 1; }),
                         scene.rectangles.end());
  const int wall = 1;
  scene.AddAxisRectangle(wall, 0, 5.0, {0.0, 0.0}, {0.8, 3.0});
  scene.AddAxisRectangle(wall, 0, 5.0, {0.8, 2.1}, {1.7, 3.0});
  scene.AddAxisRectangle(wall, 0, 5.0, {1.7, 0.0}, {2.3, 3.0});
  scene.AddAxisRectangle(wall, 0, 5.0, {2.3, 0.0}, {3.5, 0.9});
  scene.AddAxisRectangle(wall, 0, 5.0, {2.3, 2.0}, {3.5, 3.0});
  scene.AddAxisRectangle(wall, 0, 5.0, {3.5, 0.0}, {4.0, 3.0});
  const std::vector<Eigen::Isometry3d> poses = {ScannerPose(2.0, 2.0, 1.4, 0.0)};
  const std::vector<Plane> planes = test::BuildPlanes(scene, poses, 1);
  EXPECT_EQ(planes.size(), 6U) << test::Describe(planes);
  const std::vector<const Plane*> matches = test::ExpectPlanesFound(scene, planes, poses, 0.05, 0.02, 0.3);
  ASSERT_NE(matches[static_cast<std::size_t>(wall)], nullptr);
  const Plane& door_wall = *matches[static_cast<std::size_t>(wall)];
  // 12 m² less the door's 1.89 m² and the window's 1.32 m².
  EXPECT_NEAR(door_wall.area_m2, 12.0 - 1.89 - 1.32, 0.03 * 8.79);
  ASSERT_EQ(door_wall.holes.size(), 1U);  // the window; the door is a notch in the outline
  for (const Eigen::Vector3d& vertex : door_wall.holes[0]) {
    EXPECT_NEAR(vertex.x(), 5.0, 0.02);
    EXPECT_TRUE(vertex.y() > 2.2 && vertex.y() < 3.6 && vertex.z() > 0.8 && vertex.z() < 2.1) << vertex.transpose();
  }
}

}  // namespace
}  // namespace vantage::thermal_model
