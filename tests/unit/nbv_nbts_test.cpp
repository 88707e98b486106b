// NBTS (MoPATD's next best thermal scan) on small analytic maps: the structural surface the map's shape gives, the
// thermal camera's field of view, rooms and doors from the down-projection, and the strategy's room-by-room order.

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vantage/nbv/candidate_scoring.hpp"
#include "vantage/nbv/path.hpp"
#include "vantage/nbv/rooms.hpp"
#include "vantage/nbv/strategy.hpp"
#include "vantage/nbv/structural_surface.hpp"
#include "vantage/nbv/thermal_view.hpp"

namespace vantage::nbv {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A box of `size` voxels of 0.4 m from the origin: floor layer z = 0, ceiling layer z = size.z - 1 and the outer
// walls occupied, free inside.
VoxelGrid Box(const Eigen::Vector3i& size) {
  VoxelGrid grid;
  grid.resolution_m = 0.4;
  grid.size = size;
  grid.states.assign(static_cast<std::size_t>(size.prod()), VoxelState::kFree);
  for (int z = 0; z < size.z(); ++z)
    for (int y = 0; y < size.y(); ++y)
      for (int x = 0; x < size.x(); ++x) {
        const bool shell = z == 0 || z == size.z() - 1 || x == 0 || y == 0 || x == size.x() - 1 || y == size.y() - 1;
        if (shell) grid.states[grid.Index({x, y, z})] = VoxelState::kOccupied;
      }
  return grid;
}

void Fill(VoxelGrid& grid, int x, int y, int z_first, int z_last) {
  for (int z = z_first; z <= z_last; ++z) grid.states[grid.Index({x, y, z})] = VoxelState::kOccupied;
}

TEST(StructuralSurface, FloorCeilingAndWallFacesOfABoxButNotFurnitureOrDucts) {
  VoxelGrid grid = Box({10, 6, 8});  // inside: 8 x 4 columns, layers 1..6
  Fill(grid, 4, 3, 1, 4);            // a shelf, free above it
  Fill(grid, 6, 2, 5, 6);            // a duct under the ceiling, free below it
  const StructuralSurface surface = ClassifyStructuralSurface(grid, 0.75, 1.4);
  EXPECT_EQ(surface.floor_layer, 0);
  EXPECT_EQ(surface.ceiling_layer, 7);
  // Floor and ceiling: 32 inner columns, less the one the shelf stands on and the one the duct hangs in; walls: the
  // inner faces of the four walls over layers 1..6.
  const std::size_t walls = 2 * 4 * 6 + 2 * 8 * 6;
  EXPECT_EQ(surface.face_count, 31 + 31 + walls);
  EXPECT_TRUE(surface.Has(grid.Index({0, 2, 3}), 0)) << "the wall at x = 0 faces +x";
  EXPECT_FALSE(surface.Has(grid.Index({4, 3, 4}), 4)) << "a shelf's top is not floor";
  for (int side = 0; side < 6; ++side) {
    EXPECT_FALSE(surface.Has(grid.Index({4, 3, 2}), side)) << "a shelf's sides are not walls";
    EXPECT_FALSE(surface.Has(grid.Index({6, 2, 5}), side)) << "a duct is not ceiling";
  }
  EXPECT_TRUE(surface.Has(grid.Index({1, 1, 0}), 4));
  EXPECT_TRUE(surface.Has(grid.Index({1, 1, 7}), 5));
}

TEST(ThermalView, ShotsCoverEveryAzimuthWithinTheVerticalFieldOfView) {
  ThermalCameraSettings camera;  // 8 shots of 45 x 37 deg
  for (double azimuth = 0.0; azimuth < 360.0; azimuth += 7.3) {
    const double a = azimuth * kDeg;
    EXPECT_TRUE(InThermalView(camera, {std::cos(a), std::sin(a), 0.0})) << azimuth;
  }
  const auto at = [](double azimuth_deg, double elevation_deg) {
    return Eigen::Vector3d(std::cos(elevation_deg * kDeg) * std::cos(azimuth_deg * kDeg),
                           std::cos(elevation_deg * kDeg) * std::sin(azimuth_deg * kDeg),
                           std::sin(elevation_deg * kDeg));
  };
  EXPECT_TRUE(InThermalView(camera, at(0.0, 18.0)));  // half the vertical field of view is 18.5 deg
  EXPECT_FALSE(InThermalView(camera, at(0.0, 19.0)));
  EXPECT_FALSE(InThermalView(camera, at(0.0, -19.0)));
  camera.tilt_deg = 20.0;
  EXPECT_TRUE(InThermalView(camera, at(0.0, 38.0)));
  EXPECT_FALSE(InThermalView(camera, at(0.0, -5.0)));
  const std::vector<Eigen::Vector3f> rays = ThermalRayDirections(camera, 0.4);
  EXPECT_GT(rays.size(), 8u * 30u * 25u);
  for (const Eigen::Vector3f& ray : rays) ASSERT_TRUE(InThermalView(camera, ray.cast<double>()));
}

TEST(ThermalView, SensesWallsAtCameraHeightAndTheFloorOnlyBeyondTheFieldOfView) {
  const VoxelGrid grid = Box({32, 6, 9});  // 12.8 x 2.4 x 3.6 m
  const StructuralSurface surface = ClassifyStructuralSurface(grid, 0.75, 1.4);
  const ThermalCameraSettings camera;
  const Eigen::Vector3d origin(2.2, 1.2, 1.4);
  const std::vector<std::uint8_t> sensed = SensedStructuralFaces(grid, surface, {origin}, camera);
  const auto sensed_at = [&](const Eigen::Vector3i& voxel, int side) {
    return (sensed[grid.Index(voxel)] >> side & 1u) != 0;
  };
  // The floor layer's top face is 1.0 m below the camera: it comes into view from 1.0 / tan(18.5 deg) = 3.0 m away.
  EXPECT_FALSE(sensed_at({5, 3, 0}, 4));
  EXPECT_FALSE(sensed_at({9, 3, 0}, 4)) << "1.4 to 1.8 m away, below the field of view";
  EXPECT_TRUE(sensed_at({20, 3, 0}, 4)) << "6 m away";
  EXPECT_TRUE(sensed_at({5, 0, 3}, 2)) << "the side wall at camera height, 1.2 m away";
  EXPECT_FALSE(sensed_at({5, 0, 7}, 2)) << "... but not 1.4 m above it";
  EXPECT_TRUE(sensed_at({31, 3, 3}, 1)) << "the far end wall";
  // A second scan from where the first was taken senses nothing new; one from the far end does.
  const std::vector<std::uint32_t> gains = NewlySensedFaces(grid, surface, sensed, {origin, {10.6, 1.2, 1.4}}, camera);
  EXPECT_EQ(gains[0], 0u);
  EXPECT_GT(gains[1], 20u);
}

// A cell grid from a room layout, with traversable and clear marked by exact distance to the nearest obstacle cell,
// as DownProject marks them (half width + margin + diagonal, radius + margin + diagonal).
Grid2D GridOf(const Eigen::Vector2i& size, const std::function<bool(const Eigen::Vector2d&)>& free) {
  Grid2D grid;
  grid.cell_m = 0.1;
  grid.size = size;
  grid.states.resize(grid.cell_count());
  std::vector<Eigen::Vector2d> obstacles;
  for (std::size_t i = 0; i < grid.cell_count(); ++i) {
    const Eigen::Vector2d centre = grid.CentreOf(grid.CellOf(i));
    grid.states[i] = free(centre) ? CellState::kFree : CellState::kOccupied;
    if (grid.states[i] != CellState::kFree) obstacles.push_back(centre);
  }
  grid.traversable.assign(grid.cell_count(), 0);
  grid.clear.assign(grid.cell_count(), 0);
  const double diagonal = 0.1 * std::sqrt(2.0);
  for (std::size_t i = 0; i < grid.cell_count(); ++i) {
    if (grid.states[i] != CellState::kFree) continue;
    const Eigen::Vector2d centre = grid.CentreOf(grid.CellOf(i));
    double nearest = 1e9;
    for (const Eigen::Vector2d& obstacle : obstacles) nearest = std::min(nearest, (obstacle - centre).norm());
    grid.traversable[i] = static_cast<std::uint8_t>(nearest > 0.2325 + diagonal);
    grid.clear[i] = static_cast<std::uint8_t>(nearest > 0.37 + diagonal);
  }
  return grid;
}

// Two rooms, x in [0.4, 5.2] and [5.6, 10.0], y in [0.4, 4.4], the wall between them at x 5.2..5.6 with a 0.8 m
// door at y 2.0..2.8: the voxel map's layout at 0.1 m.
bool TwoRoomsFree(const Eigen::Vector2d& p) {
  const bool inside = p.x() > 0.4 && p.x() < 10.0 && p.y() > 0.4 && p.y() < 4.4;
  const bool wall = p.x() > 5.2 && p.x() < 5.6 && !(p.y() > 2.0 && p.y() < 2.8);
  return inside && !wall;
}

TEST(Rooms, TwoRoomsJoinedByADoorWhereTheRobotCannotTurn) {
  const Grid2D grid = GridOf({104, 48}, TwoRoomsFree);
  const RoomMap rooms = SegmentRooms(grid, 2.0);
  ASSERT_EQ(rooms.room_count(), 2);
  const int left = RoomAt(rooms, grid, {2.0, 2.0}), right = RoomAt(rooms, grid, {8.0, 2.0});
  EXPECT_GE(left, 0);
  EXPECT_GE(right, 0);
  EXPECT_NE(left, right);
  EXPECT_EQ(RoomAt(rooms, grid, {0.45, 0.45}), left) << "a corner cell belongs to the room in front of it";
  ASSERT_EQ(rooms.doors.size(), 1u);
  const Door& door = rooms.doors.front();
  EXPECT_EQ(std::minmax(door.room_a, door.room_b), std::minmax(left, right));
  EXPECT_NEAR(door.centre.x(), 5.4, 0.2);
  EXPECT_NEAR(door.centre.y(), 2.4, 0.15);
  EXPECT_LT(door.width_m, 0.9);
  // Without the partition's door there is one room per side and no door; a nook under min_room_area_m2 is none.
  EXPECT_TRUE(SegmentRooms(grid, 100.0).doors.empty());
  EXPECT_EQ(SegmentRooms(grid, 100.0).room_count(), 0);
}

// The same two rooms as 0.4 m voxels, 3.2 m high.
VoxelGrid TwoRoomVoxels() {
  VoxelGrid grid = Box({26, 12, 9});
  for (int y = 1; y < 11; ++y)
    if (y != 5 && y != 6) Fill(grid, 13, y, 1, 7);
  Fill(grid, 13, 5, 6, 7);  // the lintel over the door
  Fill(grid, 13, 6, 6, 7);
  return grid;
}

struct Planned {
  NbvPlan plan;
  std::vector<ScoredCandidate> scored;
  std::optional<std::string> stop;
  bool admits_left = false, admits_right = false;
};

Planned PlanNbts(const NbvSettings& settings, const std::vector<Eigen::Vector3d>& scans, const Eigen::Vector2d& robot) {
  const VoxelGrid voxels = TwoRoomVoxels();
  const Grid2D grid = GridOf({104, 48}, TwoRoomsFree);
  const DistanceField field = Dijkstra(grid, grid.CellAt(robot), settings.narrow_cost_factor);
  std::vector<ScanViewpoint> viewpoints;
  for (const Eigen::Vector3d& origin : scans) viewpoints.push_back({origin, 70.0, -60.0, 90.0});
  const std::unique_ptr<PlanningStrategy> nbts = MakeStrategy(settings);
  Planned planned;
  nbts->Prepare(voxels, viewpoints, planned.plan);
  const ScoringContext context{voxels, grid, field, robot, settings};
  nbts->Locate(context, planned.plan);
  planned.admits_left = nbts->Admits({2.0, 2.0});
  planned.admits_right = nbts->Admits({8.0, 2.0});
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < grid.cell_count(); ++i) {
    const Eigen::Vector2i cell = grid.CellOf(i);
    if (cell.x() % 4 == 0 && cell.y() % 4 == 0 && grid.clear[i] != 0 && nbts->Admits(grid.CentreOf(cell)) &&
        field.distance_m[i] != DistanceField::kUnreachable)
      cells.push_back(i);
  }
  planned.scored = nbts->Score(context, cells);
  std::sort(planned.scored.begin(), planned.scored.end(),
            [](const ScoredCandidate& a, const ScoredCandidate& b) { return a.score > b.score; });
  planned.stop = nbts->StopReason(planned.scored, planned.plan);
  return planned;
}

NbvSettings NbtsSettings() {
  NbvSettings settings;
  settings.strategy = Strategy::kNbts;
  return settings;
}

TEST(NbtsStrategy, RanksByNewlySensedStructuralAreaInTheRobotsRoomFirst) {
  const NbvSettings settings = NbtsSettings();
  const Planned planned = PlanNbts(settings, {{1.8, 2.2, 1.4}}, {1.8, 2.2});
  ASSERT_EQ(planned.plan.room_structural_m2.size(), 2u);
  ASSERT_FALSE(planned.stop) << *planned.stop;
  EXPECT_TRUE(planned.admits_left);
  EXPECT_TRUE(planned.admits_right) << "the next room is a candidate room too, after this one";
  const ScoredCandidate& best = planned.scored.front();
  EXPECT_LT(best.xy.x(), 5.2) << "the room the robot is in is finished first";
  EXPECT_EQ(planned.plan.target_room, planned.plan.robot_room);
  // Ranked by the newly sensed area (faces of 0.16 m²), not decayed by distance.
  for (std::size_t i = 1; i < planned.scored.size(); ++i) {
    if (planned.scored[i].score >= 0.0) {
      EXPECT_LE(planned.scored[i].value, best.value);
    }
  }
  EXPECT_DOUBLE_EQ(best.value, best.gain * 0.16);
  // Away from the first scan, where the floor under it comes into view, rather than next to it.
  EXPECT_GT((best.xy - Eigen::Vector2d(1.8, 2.2)).norm(), 1.5);
}

TEST(NbtsStrategy, GoesThroughTheDoorOnceTheRoomIsFinishedAndStopsWhenEveryRoomIs) {
  NbvSettings settings = NbtsSettings();
  const std::vector<Eigen::Vector3d> scans = {{1.4, 1.4, 1.4}, {4.2, 3.4, 1.4}, {1.4, 3.4, 1.4}, {4.2, 1.4, 1.4}};
  const Planned first = PlanNbts(settings, scans, {4.2, 1.4});
  ASSERT_EQ(first.plan.room_sensed_m2.size(), 2u);
  const int left = first.plan.robot_room, right = 1 - left;
  const double left_share = first.plan.room_sensed_m2[left] / first.plan.room_structural_m2[left];
  const double right_share = first.plan.room_sensed_m2[right] / first.plan.room_structural_m2[right];
  ASSERT_GT(left_share, right_share) << "the scans were all taken in the robot's room";
  // Finished by its sensed share: the next room, through the door.
  settings.room_sensed_share = (left_share + right_share) / 2;
  const Planned next = PlanNbts(settings, scans, {4.2, 1.4});
  ASSERT_FALSE(next.stop) << *next.stop;
  EXPECT_FALSE(next.admits_left);
  EXPECT_TRUE(next.admits_right);
  EXPECT_EQ(next.plan.target_room, right);
  EXPECT_GT(next.scored.front().xy.x(), 5.6);
  EXPECT_EQ(next.plan.doors.size(), 1u);
  // Finished by gain: no view senses room_min_gain_share of either room.
  settings = NbtsSettings();
  settings.room_min_gain_share = 1.0;
  const Planned done = PlanNbts(settings, scans, {4.2, 1.4});
  ASSERT_TRUE(done.stop);
  EXPECT_NE(done.stop->find("every room the robot can reach is finished: 2 rooms"), std::string::npos) << *done.stop;
  EXPECT_EQ(done.plan.target_room, -1);
}

TEST(NbtsStrategy, IsRegisteredWithoutAnMepPhaseAndItsCameraIsValidated) {
  EXPECT_EQ(ParseStrategy("nbts"), Strategy::kNbts);
  EXPECT_FALSE(PlansMepPhase(Strategy::kNbts));
  EXPECT_TRUE(PlansMepPhase(Strategy::kVantage));
  NbvSettings settings = NbtsSettings();
  EXPECT_EQ(settings.Validate(), std::nullopt);
  settings.thermal_shots = 7;  // 7 x 45 deg leaves a gap
  ASSERT_TRUE(settings.Validate());
  EXPECT_NE(settings.Validate()->find("360"), std::string::npos);
  settings = NbtsSettings();
  settings.thermal_vertical_fov_deg = std::nan("");
  EXPECT_TRUE(settings.Validate());
}

}  // namespace
}  // namespace vantage::nbv
