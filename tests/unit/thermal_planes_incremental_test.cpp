// The incremental map equals a build from scratch: the same scans added one by one, in another order, or first at a
// wrong pose and then moved by UpdatePoses, give the same planes; a scan moved less than pose_follow_* changes nothing.

#include <gtest/gtest.h>

#include "thermal_planes_scenes.hpp"
#include "vantage/thermal_model/plane_map.hpp"

namespace vantage::thermal_model {
namespace {

using test::ScannerPose;

// Two rooms joined by a door (x 0..5 and 5.1..9, y 0..4, z 0..2.8; door y 1.5..2.4, z 0..2.1 in the 10 cm
// partition), scanned from three positions.
struct TwoRooms {
  test::Scene scene;
  std::vector<Eigen::Isometry3d> poses = {ScannerPose(2.5, 2.0, 1.4, 0.0), ScannerPose(4.0, 1.0, 1.4, 45.0),
                                          ScannerPose(7.0, 2.5, 1.4, -120.0)};
  std::vector<PointCloud> scans;

  TwoRooms() {
    const int floor = scene.AddPlane(PlaneLabel::kFloor, {0, 0, 1}, "floor");
    const int ceiling = scene.AddPlane(PlaneLabel::kCeiling, {0, 0, -1}, "ceiling");
    const int south = scene.AddPlane(PlaneLabel::kWall, {0, 1, 0}, "south");
    const int north = scene.AddPlane(PlaneLabel::kWall, {0, -1, 0}, "north");
    for (const auto& [x0, x1] : {std::pair{0.0, 5.0}, std::pair{5.1, 9.0}}) {
      scene.AddAxisRectangle(floor, 2, 0.0, {x0, 0.0}, {x1, 4.0});
      scene.AddAxisRectangle(ceiling, 2, 2.8, {x0, 0.0}, {x1, 4.0});
      scene.AddAxisRectangle(south, 1, 0.0, {0.0, x0}, {2.8, x1});
      scene.AddAxisRectangle(north, 1, 4.0, {0.0, x0}, {2.8, x1});
    }
    scene.AddAxisRectangle(floor, 2, 0.0, {5.0, 1.5}, {5.1, 2.4});  // the door's threshold
    scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {1, 0, 0}, "west"), 0, 0.0, {0, 0}, {4, 2.8});
    scene.AddAxisRectangle(scene.AddPlane(PlaneLabel::kWall, {-1, 0, 0}, "east"), 0, 9.0, {0, 0}, {4, 2.8});
    for (const auto& [x, normal] : {std::pair{5.0, -1.0}, std::pair{5.1, 1.0}}) {
      const int face = scene.AddPlane(PlaneLabel::kWall, {normal, 0, 0}, "partition face");
      scene.AddAxisRectangle(face, 0, x, {0.0, 0.0}, {1.5, 2.8});
      scene.AddAxisRectangle(face, 0, x, {1.5, 2.1}, {2.4, 2.8});
      scene.AddAxisRectangle(face, 0, x, {2.4, 0.0}, {4.0, 2.8});
    }
    for (std::size_t i = 0; i < poses.size(); ++i) {
      test::ScannerSettings scanner;
      scanner.seed = 11 + i;
      scanner.step_deg = 0.4;
      scans.push_back(test::ScanScene(scene, poses[i], scanner));
    }
  }
};

const TwoRooms& Rooms() {
  static const TwoRooms rooms;
  return rooms;
}

// Planes equal up to their ids (and order): the same geometry to the last bit of rounding.
void ExpectSamePlanes(const std::vector<Plane>& a, const std::vector<Plane>& b) {
  ASSERT_EQ(a.size(), b.size()) << test::Describe(a) << "----\n" << test::Describe(b);
  for (const Plane& plane : a) {
    const Plane* twin = nullptr;
    for (const Plane& other : b) {
      if ((other.centroid - plane.centroid).norm() < 1e-9 && other.normal.dot(plane.normal) > 1.0 - 1e-12) {
        twin = &other;
      }
    }
    ASSERT_NE(twin, nullptr) << test::Describe({plane});
    EXPECT_NEAR(twin->offset_m, plane.offset_m, 1e-12);
    EXPECT_EQ(twin->label, plane.label);
    EXPECT_NEAR(twin->area_m2, plane.area_m2, 1e-9);
    EXPECT_EQ(twin->points, plane.points);
    ASSERT_EQ(twin->vertices.size(), plane.vertices.size());
    for (std::size_t v = 0; v < plane.vertices.size(); ++v) {
      EXPECT_LT((twin->vertices[v] - plane.vertices[v]).norm(), 1e-9);
    }
    EXPECT_EQ(twin->holes.size(), plane.holes.size());
  }
}

TEST(ThermalPlanesIncremental, ScansAddedOneByOneInAnyOrderGiveTheSamePlanes) {
  const TwoRooms& rooms = Rooms();
  PlaneMap forward;
  for (std::size_t i = 0; i < rooms.poses.size(); ++i)
    forward.AddScan(std::to_string(i), rooms.poses[i], rooms.scans[i]);
  PlaneMap backward;
  for (std::size_t i = rooms.poses.size(); i-- > 0;)
    backward.AddScan(std::to_string(i), rooms.poses[i], rooms.scans[i]);
  ExpectSamePlanes(forward.Planes(), backward.Planes());
  // And they are right: the floor, ceiling, south and north walls across both rooms, west, east, two partition faces.
  EXPECT_EQ(forward.Planes().size(), 8U) << test::Describe(forward.Planes());
  test::ExpectPlanesFound(rooms.scene, forward.Planes(), rooms.poses, 0.05, 0.02, 0.3);
  EXPECT_EQ(forward.ScanIds(), (std::vector<std::string>{"0", "1", "2"}));
}

TEST(ThermalPlanesIncremental, PlanesThatPersistKeepTheirIds) {
  const TwoRooms& rooms = Rooms();
  PlaneMap map;
  map.AddScan("0", rooms.poses[0], rooms.scans[0]);
  const std::vector<Plane> before = map.Planes();
  // A scan of room B from beside the door, which cannot see room A's west wall through it.
  const Eigen::Isometry3d beside_door = ScannerPose(5.6, 0.5, 1.4, 0.0);
  map.AddScan("3", beside_door, test::ScanScene(rooms.scene, beside_door));
  // Room A's west wall is not touched by that scan: same id, same plane.
  for (const Plane& plane : before) {
    if (plane.normal.x() < 0.99 || std::abs(plane.offset_m) > 0.01) continue;
    bool found = false;
    for (const Plane& after : map.Planes()) found |= after.id == plane.id && after.centroid == plane.centroid;
    EXPECT_TRUE(found) << test::Describe({plane});
  }
}

TEST(ThermalPlanesIncremental, UpdatePosesFollowsAMovedScanAndIgnoresATinyMove) {
  const TwoRooms& rooms = Rooms();
  PlaneMap reference;
  for (std::size_t i = 0; i < rooms.poses.size(); ++i) {
    reference.AddScan(std::to_string(i), rooms.poses[i], rooms.scans[i]);
  }
  // Scan 1 first registered 25 cm and 3° off, then corrected by the pose graph.
  PlaneMap map;
  Eigen::Isometry3d wrong = rooms.poses[1];
  wrong.translation() += Eigen::Vector3d(0.2, -0.15, 0.0);
  wrong.linear() = Eigen::AngleAxisd(Radians(3.0), Eigen::Vector3d::UnitZ()) * wrong.linear();
  map.AddScan("0", rooms.poses[0], rooms.scans[0]);
  map.AddScan("1", wrong, rooms.scans[1]);
  map.AddScan("2", rooms.poses[2], rooms.scans[2]);
  std::vector<std::string> missing;
  const PlaneUpdateStats moved = map.UpdatePoses({{"1", rooms.poses[1]}, {"ghost", rooms.poses[0]}}, &missing);
  EXPECT_EQ(missing, std::vector<std::string>{"ghost"});
  EXPECT_GT(moved.planes_changed, 0U);
  ExpectSamePlanes(map.Planes(), reference.Planes());

  // A move below pose_follow_m (2 mm) and pose_follow_deg is not followed: nothing changes.
  const std::vector<Plane> before = map.Planes();
  Eigen::Isometry3d nudged = rooms.poses[2];
  nudged.translation() += Eigen::Vector3d(0.001, 0.0, 0.0);
  const PlaneUpdateStats tiny = map.UpdatePoses({{"2", nudged}});
  EXPECT_EQ(tiny.planes_changed, 0U);
  ExpectSamePlanes(map.Planes(), before);
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(map.Planes()[i].id, before[i].id);
}

TEST(ThermalPlanesIncremental, ReAddingAScanReplacesIt) {
  const TwoRooms& rooms = Rooms();
  PlaneMap reference;
  reference.AddScan("0", rooms.poses[0], rooms.scans[0]);
  PlaneMap map;
  map.AddScan("0", rooms.poses[2], rooms.scans[2]);  // the wrong scan under this id, then the right one
  map.AddScan("0", rooms.poses[0], rooms.scans[0]);
  ExpectSamePlanes(map.Planes(), reference.Planes());
  EXPECT_EQ(map.ScanIds(), std::vector<std::string>{"0"});
}

}  // namespace
}  // namespace vantage::thermal_model
