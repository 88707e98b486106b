// OccupancyMap::Serialize / Deserialize: a map read back from its snapshot plans as the original does, takes later
// scans as the original does, and rebuilds at another resolution from the scans it carries; bad blobs are refused.

#include <sys/resource.h>
#include <zstd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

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

std::string Decompress(const std::string& blob) {
  std::string raw(ZSTD_getFrameContentSize(blob.data(), blob.size()), '\0');
  raw.resize(ZSTD_decompress(raw.data(), raw.size(), blob.data(), blob.size()));
  return raw;
}
std::string Compress(const std::string& raw) {
  std::string blob(ZSTD_compressBound(raw.size()), '\0');
  blob.resize(ZSTD_compress(blob.data(), blob.size(), raw.data(), raw.size(), 1));
  return blob;
}
std::string ErrorOf(const std::string& blob) {
  try {
    OccupancyMap::Deserialize(blob);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

// A snapshot's contents are checked like any outside input: its settings, its scans' origins, ranges and points.
TEST(NbvMapSnapshot, RefusesContentsOutOfRange) {
  OccupancyMap map;
  ScanAt(map, {2.0, 2.5});
  const std::string raw = Decompress(map.Serialize());
  ASSERT_EQ(ErrorOf(Compress(raw)), "");
  const std::size_t settings_at = 8 + 4;  // after the magic and the settings' size
  auto with_double_at = [&](std::size_t offset, double value) {
    std::string changed = raw;
    std::memcpy(changed.data() + offset, &value, sizeof value);
    return Compress(changed);
  };
  EXPECT_NE(ErrorOf(with_double_at(settings_at, std::nan(""))).find("settings: resolution_m is nan"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with_double_at(settings_at, 1e-9)).find("resolution_m is 1e-09"), std::string::npos);
  EXPECT_NE(ErrorOf(with_double_at(settings_at + 8, -1.0)).find("stored_point_voxel_m is -1"), std::string::npos);
  // The first scan's fields follow the second octree flag: find them from the end of the first octree.
  std::uint64_t tree_bytes = 0;
  std::memcpy(&tree_bytes, raw.data() + settings_at + sizeof(OccupancyMapSettings), 8);
  const std::size_t flag_at = settings_at + sizeof(OccupancyMapSettings) + 8 + tree_bytes;
  ASSERT_EQ(raw[flag_at], 0) << "the map has no second octree";
  const std::size_t scan_at = flag_at + 1 + 8;  // after the flag and the scan count
  auto with_float_at = [&](std::size_t offset, float value) {
    std::string changed = raw;
    std::memcpy(changed.data() + offset, &value, sizeof value);
    return Compress(changed);
  };
  EXPECT_NE(ErrorOf(with_float_at(scan_at, std::numeric_limits<float>::infinity())).find("origin is inf"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with_double_at(scan_at + 12, 1e300)).find("max_range_m is"), std::string::npos);
  EXPECT_NE(ErrorOf(with_double_at(scan_at + 20, -400.0)).find("min_elevation_deg is -400"), std::string::npos);
  EXPECT_NE(ErrorOf(with_double_at(scan_at + 28, -89.0)).find("elevations are reversed"), std::string::npos);
}

// A frame header can declare any size in a few bytes; what is allocated must follow what the frame holds.
TEST(NbvMapSnapshot, AFrameDeclaringGigabytesAllocatesWhatItHolds) {
  std::string frame = {'\x28', '\xb5', '\x2f', '\xfd'};  // zstd's magic
  frame.push_back('\xc0');                               // an 8-byte content size, no single segment
  frame.push_back('\x50');                               // a 1 MiB window
  const std::uint64_t declared = 1536ull << 20;
  for (int byte = 0; byte < 8; ++byte) frame.push_back(static_cast<char>((declared >> (8 * byte)) & 0xffu));
  frame += std::string{'\x51', '\x00', '\x00'} + std::string(10, 'x');  // a last raw block of 10 bytes
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  EXPECT_NE(ErrorOf(frame), "");
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 256 * 1024) << "kB of peak memory for a 27-byte snapshot";
}

}  // namespace
}  // namespace vantage::nbv
