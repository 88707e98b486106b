#include <filesystem>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "agent/spool.hpp"
#include "agent/state_file.hpp"
#include "agent/uuid.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::agent {
namespace {

std::filesystem::path FreshDirectory(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / ("vantage_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  return path;
}

TEST(Spool, RoundTripAndOrder) {
  const auto directory = FreshDirectory("spool");
  const Spool spool(directory);
  PointCloud cloud;
  for (int i = 0; i < 1000; ++i) cloud.points.emplace_back(i * 0.01, 1.0, -0.5);
  CodecSettings codec;
  codec.max_points_per_chunk = 300;
  SpooledScan scan;
  scan.chunks = PackChunks(cloud, codec);
  scan.header.set_scan_id("b");
  scan.header.set_sequence(12);
  scan.header.set_chunk_count(static_cast<std::uint32_t>(scan.chunks.size()));
  const auto later = spool.Write(scan);
  scan.header.set_scan_id("a");
  scan.header.set_sequence(3);
  const auto earlier = spool.Write(scan);

  const auto pending = spool.Pending();
  ASSERT_EQ(pending.size(), 2u);
  EXPECT_EQ(pending[0], earlier);
  EXPECT_EQ(pending[1], later);
  const SpooledScan back = spool.Read(later);
  EXPECT_EQ(back.header.scan_id(), "b");
  EXPECT_EQ(back.header.sequence(), 12u);
  ASSERT_EQ(back.chunks.size(), 4u);
  google::protobuf::RepeatedPtrField<v1::PackedCloud> chunks(back.chunks.begin(), back.chunks.end());
  const PointCloud unpacked = UnpackChunks(chunks);
  ASSERT_EQ(unpacked.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_LT((unpacked.points[i] - cloud.points[i]).norm(), 1e-4);

  spool.Remove(earlier);
  spool.Reject(later);
  EXPECT_TRUE(spool.Pending().empty());
  EXPECT_TRUE(std::filesystem::exists(directory / "rejected" / later.filename()));
  std::filesystem::remove_all(directory);
}

TEST(Spool, TruncatedFileIsDetected) {
  const auto directory = FreshDirectory("spool_truncated");
  const Spool spool(directory);
  PointCloud cloud;
  for (int i = 0; i < 100; ++i) cloud.points.emplace_back(i * 0.01, 1.0, -0.5);
  SpooledScan scan;
  scan.chunks = PackChunks(cloud);
  scan.header.set_scan_id("x");
  scan.header.set_chunk_count(1);
  const auto path = spool.Write(scan);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  EXPECT_THROW(spool.Read(path), std::runtime_error);
  std::filesystem::remove_all(directory);
}

// A scan of `chunk_count` chunks (100 points each) and `shot_count` 4 × 3 shots whose pixel i of shot k reads
// 280 + k + 0.5·i K.
SpooledScan ScanWithShots(std::uint32_t chunk_count, std::uint32_t shot_count) {
  SpooledScan scan;
  for (std::uint32_t c = 0; c < chunk_count; ++c) {
    PointCloud cloud;
    for (int i = 0; i < 100; ++i) cloud.points.emplace_back(c, i * 0.01, 0.5);
    scan.chunks.push_back(PackChunks(cloud).front());
  }
  for (std::uint32_t k = 0; k < shot_count; ++k) {
    thermal_model::ThermalShot shot;
    shot.width_px = 4;
    shot.height_px = 3;
    shot.pan_deg = 120.0 * k;
    shot.time_s = 30.0 + k;
    for (int i = 0; i < 12; ++i) shot.kelvin.push_back(static_cast<float>(280.0 + k + 0.5 * i));
    scan.thermal_shots.push_back(EncodeThermalShot(shot));
  }
  scan.header.set_scan_id("t");
  scan.header.set_chunk_count(chunk_count);
  scan.header.set_thermal_shot_count(shot_count);
  return scan;
}

TEST(Spool, ThermalShotsSurviveOnDiskAfterTheChunks) {
  const auto directory = FreshDirectory("spool_thermal");
  const SpooledScan scan = ScanWithShots(2, 3);
  std::filesystem::path path;
  {
    const Spool spool(directory);
    path = spool.Write(scan);
  }
  const Spool after_restart(directory);
  ASSERT_EQ(after_restart.Pending(), std::vector<std::filesystem::path>{path});
  const SpooledScan back = after_restart.Read(path);
  ASSERT_EQ(back.chunks.size(), 2u);
  ASSERT_EQ(back.thermal_shots.size(), 3u);
  for (std::uint32_t k = 0; k < 3; ++k) {
    const thermal_model::ThermalShot shot = DecodeThermalShot(back.thermal_shots[k]);
    EXPECT_EQ(shot.pan_deg, 120.0 * k);
    EXPECT_EQ(shot.time_s, 30.0 + k);
    ASSERT_EQ(shot.kelvin.size(), 12u);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(shot.kelvin[static_cast<std::size_t>(i)], 280.0 + k + 0.5 * i, 0.006);
  }

  // A file cut inside its shots is not a scan to send.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 5);
  EXPECT_THROW(after_restart.Read(path), std::runtime_error);
  std::filesystem::remove_all(directory);
}

TEST(Spool, TheUploadStreamCarriesTheHeaderFirstThenEveryChunkThenEveryShot) {
  const SpooledScan scan = ScanWithShots(2, 3);
  ASSERT_EQ(UploadMessageCount(scan), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const v1::UploadScanRequest message = UploadMessage(scan, i);
    EXPECT_EQ(message.has_header(), i == 0) << i;
    EXPECT_EQ(message.has_chunk(), i < 2) << i;
    EXPECT_EQ(message.has_thermal_shot(), i >= 2) << i;
    if (i < 2) {
      EXPECT_EQ(message.chunk_index(), i);
      EXPECT_EQ(message.chunk().SerializeAsString(), scan.chunks[i].SerializeAsString());
    } else {
      EXPECT_EQ(message.shot_index(), i - 2);
      EXPECT_EQ(message.thermal_shot().SerializeAsString(), scan.thermal_shots[i - 2].SerializeAsString());
    }
  }
  // Without points the header still goes out, and the shots follow it.
  const SpooledScan no_points = ScanWithShots(0, 2);
  ASSERT_EQ(UploadMessageCount(no_points), 2u);
  EXPECT_TRUE(UploadMessage(no_points, 0).has_header());
  EXPECT_EQ(UploadMessage(no_points, 0).shot_index(), 0u);
  EXPECT_TRUE(UploadMessage(no_points, 0).has_thermal_shot());
  EXPECT_EQ(UploadMessage(no_points, 1).shot_index(), 1u);
  const SpooledScan empty = ScanWithShots(0, 0);
  ASSERT_EQ(UploadMessageCount(empty), 1u);
  EXPECT_TRUE(UploadMessage(empty, 0).has_header());
  EXPECT_FALSE(UploadMessage(empty, 0).has_chunk());
}

TEST(StateFile, SurvivesAReload) {
  const auto directory = FreshDirectory("state");
  {
    StateFile state(directory / "state.txt");
    state.Set("robot_id", "r-17");
    state.Set("last_scan_sequence", "4");
    state.Save();
  }
  const StateFile again(directory / "state.txt");
  EXPECT_EQ(again.Get("robot_id"), "r-17");
  EXPECT_EQ(again.Get("last_scan_sequence"), "4");
  EXPECT_EQ(again.Get("missing", "fallback"), "fallback");
  std::filesystem::remove_all(directory);
}

TEST(Uuid, IsVersionFourAndUnique) {
  std::mt19937_64 rng(1);
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string id = RandomUuid(rng);
    ASSERT_EQ(id.size(), 36u);
    EXPECT_EQ(id[14], '4');
    EXPECT_NE(std::string("89ab").find(id[19]), std::string::npos);
    seen.insert(id);
  }
  EXPECT_EQ(seen.size(), 100u);
}

}  // namespace
}  // namespace vantage::agent
