// The down-projection on synthetic voxel grids: a 2D cell is free only where the whole floor..robot-height band of
// its column is known, and the footprint keeps off unknown cells as it keeps off obstacles.

#include <memory>

#include <gtest/gtest.h>

#include "vantage/nbv/down_projection.hpp"

namespace vantage::nbv {
namespace {

constexpr DownProjectionSettings kBand{0.1, 1.5, 0.37, 0.23};

// A 4 x 4 m room of 0.4 m voxels, 2 m high (layers 0..4; the band 0.1..1.5 m holds layers 0..3), all seen free.
VoxelGrid OpenRoom() {
  VoxelGrid voxels;
  voxels.resolution_m = 0.4;
  voxels.size = Eigen::Vector3i(10, 10, 5);
  voxels.states.assign(static_cast<std::size_t>(voxels.size.prod()), VoxelState::kFree);
  return voxels;
}

void SetColumn(VoxelGrid& voxels, int x, int y, int z_first, int z_last, VoxelState state) {
  for (int z = z_first; z <= z_last; ++z) voxels.states[voxels.Index({x, y, z})] = state;
}

TEST(NbvDownProjection, AColumnWithAnUnknownLayerIsNotFree) {
  // A table nobody has seen yet: free floor under it (layers 0-1, seen through the legs), its top unknown (layer 2).
  VoxelGrid voxels = OpenRoom();
  SetColumn(voxels, 5, 5, 2, 2, VoxelState::kUnknown);
  // A shelf board above free space, and free space again above it: only the board's layer unknown.
  SetColumn(voxels, 2, 7, 1, 1, VoxelState::kUnknown);
  const Grid2D grid = DownProject(voxels, {}, 0.1, kBand);
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(2.2, 2.2), Eigen::Vector2d(0.9, 2.9)}) {
    const Eigen::Vector2i cell = grid.CellAt(xy);
    EXPECT_EQ(grid.states[grid.Index(cell)], CellState::kUnknown) << xy.transpose();
    EXPECT_FALSE(grid.IsTraversable(cell)) << xy.transpose();
  }
  // Beside them, where every band layer is seen free, the cell is free.
  EXPECT_EQ(grid.states[grid.Index(grid.CellAt({3.5, 0.5}))], CellState::kFree);
  // A layer above the band (layer 4, 1.6..2.0 m) does not matter.
  VoxelGrid high = OpenRoom();
  SetColumn(high, 5, 5, 4, 4, VoxelState::kUnknown);
  EXPECT_EQ(DownProject(high, {}, 0.1, kBand).states[grid.Index(grid.CellAt({2.2, 2.2}))], CellState::kFree);
}

TEST(NbvDownProjection, TheFootprintKeepsOffUnknownCells) {
  // An unknown column (2.0..2.4 m in x and y) in a seen room: centres within the passage radius (0.23 m + a cell
  // diagonal) of it cannot be driven through, within the turning radius (0.37 m + a cell diagonal) not stood at.
  VoxelGrid voxels = OpenRoom();
  SetColumn(voxels, 5, 5, 0, 3, VoxelState::kUnknown);
  const Grid2D grid = DownProject(voxels, {}, 0.1, kBand);
  // The unknown cells are x = 20..23 (0.1 m cells); the nearest to cell 27 is 23, 0.4 m away.
  EXPECT_FALSE(grid.IsTraversable({26, 21}));  // 0.3 m
  EXPECT_TRUE(grid.IsTraversable({27, 21}));   // 0.4 m
  EXPECT_FALSE(grid.IsClear({28, 21}));        // 0.5 m
  EXPECT_TRUE(grid.IsClear({29, 21}));         // 0.6 m
}

TEST(NbvDownProjection, OccupiedLayersAreKnownAndTheirPointsPlaceTheObstacle) {
  // A wall's voxel column is occupied in every layer, but its points lie only in the cells at x = 2.0..2.1 m: the
  // rest of the voxel stays free, so a door next to it keeps its width.
  VoxelGrid voxels = OpenRoom();
  SetColumn(voxels, 5, 2, 0, 3, VoxelState::kOccupied);
  std::unordered_set<Eigen::Vector2i, Hash2i> obstacles;
  for (int y = 8; y < 12; ++y) obstacles.insert({20, y});
  const Grid2D grid = DownProject(voxels, obstacles, 0.1, kBand);
  EXPECT_EQ(grid.states[grid.Index({20, 9})], CellState::kOccupied);
  EXPECT_EQ(grid.states[grid.Index({23, 9})], CellState::kFree);
  EXPECT_TRUE(grid.IsTraversable({24, 9}));  // 0.4 m from the points
}

TEST(NbvDownProjection, UnderTheScannersBlindConeIsWhereTheBaseStood) {
  // The scanner at (2.0, 2.0, 1.5 m) looks down to -60 degrees: the floor layer within ~0.6 m of it is unknown.
  VoxelGrid voxels = OpenRoom();
  for (int x = 4; x <= 5; ++x)
    for (int y = 4; y <= 5; ++y) SetColumn(voxels, x, y, 0, 0, VoxelState::kUnknown);
  ScanViewpoint viewpoint;
  viewpoint.origin = Eigen::Vector3d(2.0, 2.0, 1.5);
  viewpoint.min_elevation_deg = -60.0;
  // Without the scan there, the unknown floor blocks the robot's own cell; with it, the blind cone counts as free.
  EXPECT_FALSE(DownProject(voxels, {}, 0.1, kBand).IsTraversable({20, 20}));
  voxels.viewpoints = {viewpoint};
  const Grid2D grid = DownProject(voxels, {}, 0.1, kBand);
  EXPECT_TRUE(grid.IsClear({20, 20}));
  // A layer the lowest ray did reach there (a table top at 0.8..1.2 m, 0.2 m from the scanner) stays unknown.
  SetColumn(voxels, 5, 5, 2, 2, VoxelState::kUnknown);
  EXPECT_EQ(DownProject(voxels, {}, 0.1, kBand).states[grid.Index({21, 21})], CellState::kUnknown);
}

TEST(NbvDownProjection, FreeSpaceComesFromTheFinerOctreeWhenTheMapKeepsOne) {
  // A shelf fills the north 0.1 m of a 0.4 m voxel no scan has seen inside: rays along the aisle crossed the voxel's
  // south part, so the coarse voxel is free; the 0.1 m band (the MEP octree) knows the shelf's part is unknown.
  VoxelGrid voxels = OpenRoom();
  auto band = std::make_shared<VoxelGrid>();
  band->resolution_m = 0.1;
  band->size = Eigen::Vector3i(40, 40, 16);
  band->states.assign(static_cast<std::size_t>(band->size.prod()), VoxelState::kFree);
  for (int z = 0; z < 16; ++z)
    for (int y = 23; y < 24; ++y)
      for (int x = 20; x < 24; ++x) band->states[band->Index({x, y, z})] = VoxelState::kUnknown;
  EXPECT_TRUE(DownProject(voxels, {}, 0.1, kBand).IsTraversable({21, 22}));  // the coarse voxel alone
  voxels.fine_band = band;
  const Grid2D grid = DownProject(voxels, {}, 0.1, kBand);
  EXPECT_EQ(grid.states[grid.Index({21, 23})], CellState::kUnknown);
  EXPECT_FALSE(grid.IsTraversable({21, 20}));  // 0.3 m from the unknown cells
  EXPECT_TRUE(grid.IsTraversable({21, 19}));   // 0.4 m
}

}  // namespace
}  // namespace vantage::nbv
