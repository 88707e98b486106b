#include <random>

#include <gtest/gtest.h>

#include "support/two_room_world.hpp"
#include "vantage/nbv/gain.hpp"
#include "vantage/nbv/occupancy_map.hpp"

namespace vantage::nbv {
namespace {

// 21^3 voxels of 0.1 m, all free, origin at the centre voxel's centre.
VoxelGrid FreeCube() {
  VoxelGrid grid;
  grid.resolution_m = 0.1;
  grid.min_corner = Eigen::Vector3d(-1.05, -1.05, -1.05);
  grid.size = Eigen::Vector3i(21, 21, 21);
  grid.states.assign(21 * 21 * 21, VoxelState::kFree);
  return grid;
}

void SetBlock(VoxelGrid& grid, const Eigen::Vector3i& first, const Eigen::Vector3i& last, VoxelState state) {
  for (int z = first.z(); z <= last.z(); ++z)
    for (int y = first.y(); y <= last.y(); ++y)
      for (int x = first.x(); x <= last.x(); ++x) grid.states[grid.Index({x, y, z})] = state;
}

GainSettings DenseRays() {
  GainSettings settings;
  settings.ray_step_deg = 0.25;
  return settings;
}

TEST(NbvGain, CountsEachUnknownVoxelOnce) {
  VoxelGrid grid = FreeCube();
  // A 3 x 3 x 3 unknown block 0.8 m ahead: thousands of rays cross it, 27 distinct voxels.
  SetBlock(grid, {17, 9, 9}, {19, 11, 11}, VoxelState::kUnknown);
  GainScratch scratch;
  const std::vector<Eigen::Vector3f> directions = RayDirections(DenseRays(), grid.resolution_m);
  EXPECT_EQ(EstimateView(grid, Eigen::Vector3d::Zero(), directions, DenseRays(), scratch).gain, 27u);
  // The same scratch again must not remember the previous candidate's voxels.
  EXPECT_EQ(EstimateView(grid, Eigen::Vector3d::Zero(), directions, DenseRays(), scratch).gain, 27u);
}

TEST(NbvGain, OccludedOutOfFieldAndTooCloseVoxelsDoNotCount) {
  VoxelGrid grid = FreeCube();
  SetBlock(grid, {17, 9, 9}, {19, 11, 11}, VoxelState::kUnknown);   // 27 ahead ...
  SetBlock(grid, {14, 0, 0}, {14, 20, 20}, VoxelState::kOccupied);  // ... behind a wall
  SetBlock(grid, {9, 9, 0}, {11, 11, 1}, VoxelState::kUnknown);     // 18 straight below: outside -60..90 deg
  SetBlock(grid, {5, 10, 10}, {5, 10, 10}, VoxelState::kUnknown);   // 1 at 0.5 m: closer than the 0.6 m min range
  SetBlock(grid, {10, 2, 10}, {10, 2, 10}, VoxelState::kUnknown);   // 1 at 0.8 m to the side: visible
  const std::vector<ViewEstimate> gains = EstimateViews(grid, {Eigen::Vector3d::Zero()}, DenseRays());
  EXPECT_EQ(gains[0].gain, 1u);
}

TEST(NbvGain, ExpectedOverlapIsTheShareOfRaysEndingOnTheMap) {
  // Walls on every side at 0.8 m: the +y wall is known (occupied), the other five sides are unknown. Rays are
  // spread evenly over the -60..90 deg field, so the +y side takes a share computable by counting directions.
  VoxelGrid grid = FreeCube();
  for (int side = 0; side < 3; ++side) {
    Eigen::Vector3i low(2, 2, 2), high(18, 18, 18);
    low[side] = 2, high[side] = 2;
    SetBlock(grid, low, high, VoxelState::kUnknown);
    low[side] = 18, high[side] = 18;
    SetBlock(grid, low, high, side == 1 ? VoxelState::kOccupied : VoxelState::kUnknown);
  }
  const GainSettings settings = DenseRays();
  const std::vector<Eigen::Vector3f> directions = RayDirections(settings, grid.resolution_m);
  double toward_plus_y = 0;
  for (const Eigen::Vector3f& d : directions) {
    if (d.y() > std::abs(d.x()) && d.y() > std::abs(d.z())) ++toward_plus_y;
  }
  GainScratch scratch;
  const ViewEstimate view = EstimateView(grid, Eigen::Vector3d::Zero(), directions, settings, scratch);
  EXPECT_NEAR(view.expected_overlap(), toward_plus_y / static_cast<double>(directions.size()), 0.02);
  EXPECT_GT(view.rays_into_unknown, view.rays_on_map);
}

TEST(NbvGain, ParallelAgreesWithSerial) {
  VoxelGrid grid = FreeCube();
  std::mt19937 random(7);
  std::uniform_int_distribution<int> pick(0, 9);
  for (VoxelState& state : grid.states) {
    const int value = pick(random);
    state = value == 0 ? VoxelState::kOccupied : value < 4 ? VoxelState::kUnknown : VoxelState::kFree;
  }
  std::vector<Eigen::Vector3d> origins;
  for (int i = 0; i < 16; ++i) origins.emplace_back(-0.8 + 0.1 * i, 0.03 * i, 0.0);
  GainSettings settings;
  EXPECT_EQ(EstimateViews(grid, origins, settings), EstimateViewsParallel(grid, origins, settings));
}

TEST(NbvOccupancyMap, UnknownIsNullAndRegionOfInterestIsTheBuilding) {
  const testing::TwoRoomWorld world;
  OccupancyMap map;
  const Eigen::Vector3d origin(2.0, 2.5, 1.5);
  map.InsertScan(world.Scan(origin), origin, 30.0);
  const octomap::OcTree& tree = map.tree();
  EXPECT_EQ(tree.search(20.0, 2.5, 1.5), nullptr);  // outside the building: never sensed
  ASSERT_NE(tree.search(3.0, 2.5, 1.5), nullptr);   // room A, on the scanner's rays
  EXPECT_FALSE(tree.isNodeOccupied(tree.search(3.0, 2.5, 1.5)));
  const Eigen::Vector3d wall = origin + *world.Cast(origin, -Eigen::Vector3d::UnitX()) * -Eigen::Vector3d::UnitX();
  ASSERT_NE(tree.search(wall.x(), wall.y(), wall.z()), nullptr);  // the west wall
  EXPECT_TRUE(tree.isNodeOccupied(tree.search(wall.x(), wall.y(), wall.z())));

  const RegionOfInterest roi = map.ComputeRegionOfInterest();
  const double slack = map.resolution_m();
  EXPECT_GE(roi.min.x(), -0.2 - slack);
  EXPECT_LE(roi.max.x(), 16.4 + slack);
  EXPECT_GE(roi.min.y(), -0.2 - slack);
  EXPECT_LE(roi.max.y(), 5.2 + slack);
  EXPECT_GE(roi.min.z(), -0.2 - slack);
  EXPECT_LE(roi.max.z(), 3.2 + slack);
  EXPECT_GT(roi.max.x(), 12.0);  // room B's far wall, seen through the door, grows the region

  const VoxelGrid grid = map.Snapshot(roi);
  EXPECT_EQ(grid.size.x(), static_cast<int>(std::lround((roi.max.x() - roi.min.x()) / map.resolution_m())));
  // The snapshot agrees with the octree voxel by voxel.
  for (const Eigen::Vector3d& probe : {Eigen::Vector3d(3.0, 2.5, 1.5), wall, Eigen::Vector3d(12.0, 0.5, 0.5)}) {
    const octomap::OcTreeNode* node = tree.search(probe.x(), probe.y(), probe.z());
    const VoxelState expected = node == nullptr             ? VoxelState::kUnknown
                                : tree.isNodeOccupied(node) ? VoxelState::kOccupied
                                                            : VoxelState::kFree;
    EXPECT_EQ(grid.At(grid.VoxelAt(probe)), expected) << probe.transpose();
  }
}

TEST(NbvOccupancyMap, RebuildsAtAnotherResolutionFromStoredScans) {
  const testing::TwoRoomWorld world;
  OccupancyMap map;
  const Eigen::Vector3d origin(2.0, 2.5, 1.5);
  map.InsertScan(world.Scan(origin), origin, 30.0);
  const std::size_t coarse_leafs = map.tree().getNumLeafNodes();
  map.SetResolution(0.1);
  EXPECT_DOUBLE_EQ(map.tree().getResolution(), 0.1);
  EXPECT_GT(map.tree().getNumLeafNodes(), coarse_leafs);
  const Eigen::Vector3d wall = origin + *world.Cast(origin, -Eigen::Vector3d::UnitX()) * -Eigen::Vector3d::UnitX();
  ASSERT_NE(map.tree().search(wall.x(), wall.y(), wall.z()), nullptr);
  EXPECT_TRUE(map.tree().isNodeOccupied(map.tree().search(wall.x(), wall.y(), wall.z())));
  EXPECT_EQ(map.scan_count(), 1u);
}

TEST(NbvOccupancyMap, APreparedResolutionMatchesARebuild) {
  const testing::TwoRoomWorld world;
  OccupancyMap prepared, rebuilt;
  prepared.PrepareResolution(0.1);
  for (const Eigen::Vector3d& origin : {Eigen::Vector3d(2.0, 2.5, 1.5), Eigen::Vector3d(11.0, 2.5, 1.5)}) {
    const PointCloud scan = world.Scan(origin, 1.0);
    prepared.InsertScan(scan, origin, 30.0);
    rebuilt.InsertScan(scan, origin, 30.0);
  }
  prepared.SetResolution(0.1);
  rebuilt.SetResolution(0.1);
  const RegionOfInterest roi = rebuilt.ComputeRegionOfInterest();
  EXPECT_EQ(prepared.Snapshot(roi).states, rebuilt.Snapshot(roi).states);
  // And back: the structural tree was kept.
  prepared.SetResolution(0.4);
  rebuilt.SetResolution(0.4);
  EXPECT_EQ(prepared.Snapshot(roi).states, rebuilt.Snapshot(roi).states);
}

}  // namespace
}  // namespace vantage::nbv
