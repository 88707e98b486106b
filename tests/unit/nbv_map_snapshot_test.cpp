// OccupancyMap::Serialize / Deserialize: a map read back from its snapshot plans as the original does, takes later
// scans as the original does, and rebuilds at another resolution from the scans it carries; bad blobs are refused.

#include <cstdio>

#include <gtest/gtest.h>

#include "support/two_room_world.hpp"
#include "vantage/nbv/phases.hpp"
#include "vantage/nbv/plan_next_view.hpp"

namespace vantage::nbv {
namespace {

void ScanAt(OccupancyMap& map, const Eigen::Vector2d& xy, double fov_min_deg = -60.0) {
  const testing::TwoRoomWorld world;
  const Eigen::Vector3d origin(xy.x(), xy.y(), 1.5);
  map.InsertScan(world.Scan(origin, 0.5, fov_min_deg, 90.0), origin, 30.0);
}

struct Counts {
  std::size_t occupied, free, unknown;
  bool operator==(const Counts&) const = default;
};
Counts CountsOf(const OccupancyMap& map) {
  const VoxelGrid grid = map.Snapshot(map.ComputeRegionOfInterest());
  return {grid.CountState(VoxelState::kOccupied), grid.CountState(VoxelState::kFree),
          grid.CountState(VoxelState::kUnknown)};
}

void ExpectSamePlan(const NbvPlan& a, const NbvPlan& b) {
  EXPECT_EQ(a.stop, b.stop);
  EXPECT_DOUBLE_EQ(a.next_pose.x, b.next_pose.x);
  EXPECT_DOUBLE_EQ(a.next_pose.y, b.next_pose.y);
  EXPECT_EQ(a.gain, b.gain);
  EXPECT_EQ(a.unknown_voxels, b.unknown_voxels);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_TRUE(a.path[i].isApprox(b.path[i]));
}

TEST(NbvMapSnapshot, AMapReadBackPlansAndTakesLaterScansAsTheOriginal) {
  PhasedSettings settings;
  settings.common.max_range_m = 30.0;
  settings.common.scan_step_deg = 0.5;
  OccupancyMap original;
  ScanAt(original, {2.0, 2.5});
  ScanAt(original, {6.0, 3.5});
  const PhasedPlan before = PlanPhased(original, {6.0, 3.5, 0.0}, Phase::kStructural, settings);  // prepares 0.1 m
  const std::string blob = original.Serialize();
  OccupancyMap restored = OccupancyMap::Deserialize(blob);
  std::printf("snapshot of 2 scans at 0.4 m + 0.1 m: %zu bytes compressed; %zu occupied, %zu free, %zu unknown\n",
              blob.size(), CountsOf(original).occupied, CountsOf(original).free, CountsOf(original).unknown);
  EXPECT_EQ(restored.scan_count(), 2u);
  EXPECT_EQ(CountsOf(restored), CountsOf(original));
  EXPECT_EQ(restored.obstacle_cells(), original.obstacle_cells());
  EXPECT_EQ(restored.Serialize(), blob);  // nothing lost or reordered
  ExpectSamePlan(PlanPhased(restored, {6.0, 3.5, 0.0}, Phase::kStructural, settings).plan, before.plan);

  // The scan after the snapshot: inserted into both, the maps stay equal, in both phases.
  ScanAt(original, {10.0, 2.5});
  ScanAt(restored, {10.0, 2.5});
  EXPECT_EQ(CountsOf(restored), CountsOf(original));
  ExpectSamePlan(PlanPhased(restored, {10.0, 2.5, 0.0}, Phase::kStructural, settings).plan,
                 PlanPhased(original, {10.0, 2.5, 0.0}, Phase::kStructural, settings).plan);
  ExpectSamePlan(PlanPhased(restored, {10.0, 2.5, 0.0}, Phase::kMep, settings).plan,
                 PlanPhased(original, {10.0, 2.5, 0.0}, Phase::kMep, settings).plan);
  EXPECT_EQ(restored.Serialize(), original.Serialize());
}

TEST(NbvMapSnapshot, ARebuildAtAnotherResolutionUsesTheScansTheSnapshotCarries) {
  OccupancyMap original;
  ScanAt(original, {2.0, 2.5});
  OccupancyMap restored = OccupancyMap::Deserialize(original.Serialize());
  original.SetResolution(0.2);  // neither map holds a prepared octree at 0.2 m: both rebuild from their scans
  restored.SetResolution(0.2);
  EXPECT_EQ(CountsOf(restored), CountsOf(original));
  EXPECT_GT(CountsOf(restored).occupied, 0u);
}

TEST(NbvMapSnapshot, RefusesBadBlobs) {
  OccupancyMap map;
  ScanAt(map, {2.0, 2.5});
  const std::string blob = map.Serialize();
  EXPECT_THROW(OccupancyMap::Deserialize(""), std::runtime_error);
  EXPECT_THROW(OccupancyMap::Deserialize("not a snapshot at all"), std::runtime_error);
  EXPECT_THROW(OccupancyMap::Deserialize(blob.substr(0, blob.size() / 2)), std::runtime_error);
  std::string flipped = blob;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x5a);
  EXPECT_THROW(OccupancyMap::Deserialize(flipped), std::runtime_error);
  EXPECT_THROW(OccupancyMap::Deserialize(blob, 1000), std::runtime_error);  // above the size limit
}

}  // namespace
}  // namespace vantage::nbv
