#include <cmath>

#include <gtest/gtest.h>

#include "vantage/nbv/connectivity.hpp"
#include "vantage/nbv/down_projection.hpp"
#include "vantage/nbv/path.hpp"

namespace vantage::nbv {
namespace {

Grid2D OpenGrid(int width, int height, double cell_m = 1.0) {
  Grid2D grid;
  grid.cell_m = cell_m;
  grid.size = Eigen::Vector2i(width, height);
  grid.states.assign(grid.cell_count(), CellState::kFree);
  grid.traversable.assign(grid.cell_count(), 1);
  return grid;
}

void Block(Grid2D& grid, const Eigen::Vector2i& cell) {
  grid.states[grid.Index(cell)] = CellState::kOccupied;
  grid.traversable[grid.Index(cell)] = 0;
}

TEST(NbvPath, DijkstraLengthsOnAnOpenGrid) {
  const Grid2D grid = OpenGrid(5, 5);
  const DistanceField field = Dijkstra(grid, {0, 0});
  EXPECT_DOUBLE_EQ(field.distance_m[grid.Index({4, 0})], 4.0);
  EXPECT_NEAR(field.distance_m[grid.Index({4, 4})], 4.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(field.distance_m[grid.Index({4, 2})], 2.0 + 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(NbvPath, DijkstraGoesAroundAWallWithoutCuttingCorners) {
  // Wall at x = 2 for y = 0..3; the only gap is (2, 4). Shortest: (0,0)->(1,4) = 3 + sqrt2, (1,4)->(3,4) = 2,
  // (3,4)->(4,0) = 3 + sqrt2; the diagonals into and out of the gap would cut the wall's corner.
  Grid2D grid = OpenGrid(5, 5);
  for (int y = 0; y <= 3; ++y) Block(grid, {2, y});
  const DistanceField field = Dijkstra(grid, {0, 0});
  EXPECT_NEAR(field.distance_m[grid.Index({4, 0})], 8.0 + 2.0 * std::sqrt(2.0), 1e-12);

  const std::vector<Eigen::Vector2d> path = TracePath(grid, field, {4, 0});
  ASSERT_FALSE(path.empty());
  EXPECT_TRUE(path.front().isApprox(grid.CentreOf({0, 0})));
  EXPECT_TRUE(path.back().isApprox(grid.CentreOf({4, 0})));
  EXPECT_NEAR(PathLength(path), 8.0 + 2.0 * std::sqrt(2.0), 1e-12);
  for (const Eigen::Vector2d& waypoint : path) EXPECT_TRUE(grid.IsTraversable(grid.CellAt(waypoint)));

  const std::vector<Eigen::Vector2d> corners = SimplifyPath(grid, path);
  EXPECT_LT(corners.size(), path.size());
  EXPECT_LE(PathLength(corners), PathLength(path) + 1e-9);
  EXPECT_TRUE(corners.back().isApprox(path.back()));
  for (std::size_t i = 1; i < corners.size(); ++i) EXPECT_TRUE(SegmentTraversable(grid, corners[i - 1], corners[i]));
}

TEST(NbvConnectivity, OnlyTheConnectedRegionIsReachable) {
  Grid2D grid = OpenGrid(7, 3);
  for (int y = 0; y < 3; ++y) Block(grid, {3, y});
  EXPECT_EQ(ReachableCells(grid, {0, 0}).size(), 9u);
  EXPECT_EQ(Dijkstra(grid, {0, 0}).distance_m[grid.Index({5, 1})], DistanceField::kUnreachable);
  // A start inside an obstacle snaps to the nearest traversable cell.
  const std::optional<Eigen::Vector2i> start = StartCell(grid, grid.CentreOf({3, 1}), 1.0);
  ASSERT_TRUE(start.has_value());
  EXPECT_EQ(std::abs(start->x() - 3), 1);
  EXPECT_FALSE(StartCell(grid, grid.CentreOf({3, 1}), 0.5).has_value());
}

TEST(NbvDownProjection, InflatesObstaclesByTheFootprint) {
  VoxelGrid voxels;
  voxels.resolution_m = 0.4;
  voxels.min_corner = Eigen::Vector3d(0.0, 0.0, 0.0);
  voxels.size = Eigen::Vector3i(10, 10, 5);
  voxels.states.assign(500, VoxelState::kFree);
  // An unknown column: the 2D cells under it are unknown.
  for (int z = 0; z < 5; ++z) voxels.states[voxels.Index({0, 0, z})] = VoxelState::kUnknown;
  std::unordered_set<Eigen::Vector2i, Hash2i> obstacles{{20, 20}};  // 0.1 m cell at (2.0..2.1, 2.0..2.1)
  const Grid2D grid = DownProject(voxels, obstacles, 0.1, {0.1, 1.5, 0.37, 0.23});
  EXPECT_EQ(grid.size, Eigen::Vector2i(40, 40));
  EXPECT_EQ(grid.states[grid.Index({20, 20})], CellState::kOccupied);
  EXPECT_EQ(grid.states[grid.Index({0, 0})], CellState::kUnknown);
  EXPECT_FALSE(grid.IsTraversable({0, 0}));
  // Centres within 0.37 m + a cell diagonal (0.51 m) of the obstacle's centre are not clear (no turning there);
  // farther ones are.
  EXPECT_FALSE(grid.IsClear({25, 20}));  // 0.5 m
  EXPECT_TRUE(grid.IsClear({26, 20}));   // 0.6 m
  EXPECT_FALSE(grid.IsClear({23, 23}));  // 0.42 m
  EXPECT_TRUE(grid.IsClear({24, 24}));   // 0.57 m
  // Driving straight needs only the half width + margin (0.23 m + a cell diagonal: 0.37 m).
  EXPECT_FALSE(grid.IsTraversable({23, 20}));  // 0.3 m
  EXPECT_TRUE(grid.IsTraversable({24, 20}));   // 0.4 m
  EXPECT_TRUE(grid.IsTraversable({25, 20}));
}

TEST(NbvPath, ANarrowDoorIsPassedStraightAndCornersAreWhereTheRobotCanTurn) {
  // Two open areas joined by a door 0.7 m wide: traversable (half width) but nowhere clear (circumscribed radius).
  VoxelGrid voxels;
  voxels.resolution_m = 0.4;
  voxels.size = Eigen::Vector3i(20, 10, 5);
  voxels.states.assign(static_cast<std::size_t>(voxels.size.prod()), VoxelState::kFree);
  std::unordered_set<Eigen::Vector2i, Hash2i> obstacles;
  for (int y = 0; y < 40; ++y)
    if (y < 16 || y > 22) obstacles.insert({40, y});  // wall at x = 4.0..4.1 m, door y = 1.6..2.3 m
  const Grid2D grid = DownProject(voxels, obstacles, 0.1, {0.1, 1.5, 0.37, 0.23});
  const DistanceField field = Dijkstra(grid, grid.CellAt({1.0, 0.5}), 3.0);
  const Eigen::Vector2i goal = grid.CellAt({7.0, 3.5});
  ASSERT_NE(field.distance_m[grid.Index(goal)], DistanceField::kUnreachable);
  const std::vector<Eigen::Vector2d> path = SimplifyPath(grid, TracePath(grid, field, goal));
  ASSERT_GE(path.size(), 3u);
  for (std::size_t i = 1; i + 1 < path.size(); ++i)
    EXPECT_TRUE(grid.IsClear(grid.CellAt(path[i]))) << path[i].transpose();
  for (std::size_t i = 1; i < path.size(); ++i) EXPECT_TRUE(SegmentTraversable(grid, path[i - 1], path[i]));
}

// After drift the base may stand where it can drive but not turn (near a wall): the path starts at the nearest cell
// where it can turn and that it reaches driving straight, not at its own cell, and not through a wall to a closer one.
TEST(NbvConnectivity, ThePathStartsWhereTheBaseCanTurn) {
  VoxelGrid voxels;
  voxels.resolution_m = 0.4;
  voxels.size = Eigen::Vector3i(10, 10, 5);
  voxels.states.assign(static_cast<std::size_t>(voxels.size.prod()), VoxelState::kFree);
  std::unordered_set<Eigen::Vector2i, Hash2i> obstacles;
  for (int y = 0; y < 40; ++y) obstacles.insert({20, y});  // wall at x = 2.0..2.1 m
  const Grid2D grid = DownProject(voxels, obstacles, 0.1, {0.1, 1.5, 0.37, 0.23});
  const Eigen::Vector2d robot(1.55, 2.05);  // 0.45 m from the wall: traversable, not clear
  ASSERT_TRUE(grid.IsTraversable(grid.CellAt(robot)));
  ASSERT_FALSE(grid.IsClear(grid.CellAt(robot)));
  const std::optional<Eigen::Vector2i> start = StartCell(grid, robot, 1.0);
  ASSERT_TRUE(start.has_value());
  EXPECT_TRUE(grid.IsClear(*start));
  EXPECT_LT(grid.CentreOf(*start).x(), 2.0);  // on the robot's side of the wall
  EXPECT_LE((grid.CentreOf(*start) - robot).norm(), 0.15);
  EXPECT_TRUE(SegmentTraversable(grid, robot, grid.CentreOf(*start)));
  // A cell where it can turn already is its own start.
  EXPECT_EQ(*StartCell(grid, {1.0, 2.05}, 1.0), grid.CellAt({1.0, 2.05}));
}

}  // namespace
}  // namespace vantage::nbv
