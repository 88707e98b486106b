#include <filesystem>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "agent/spool.hpp"
#include "agent/state_file.hpp"
#include "agent/uuid.hpp"
#include "vantage/wire/codec.hpp"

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
