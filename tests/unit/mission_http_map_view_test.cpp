// The map's wire format: the 32-byte head, float32 points, even decimation.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "mission/http/map_view.hpp"

namespace vantage::mission::http {
namespace {

TEST(EncodeMap, HeadPointsAndEvenDecimation) {
  MapSnapshot snapshot;
  snapshot.scans = 3;
  snapshot.voxel_m = 0.05;
  for (int i = 0; i < 10; ++i) {
    snapshot.xyz.insert(snapshot.xyz.end(), {static_cast<float>(i), 2.0f * static_cast<float>(i), -1.0f});
    snapshot.intensity.push_back(0.1f * static_cast<float>(i));
  }
  const std::string whole = EncodeMap(snapshot, 100);
  ASSERT_EQ(whole.size(), 32u + 10 * 16);
  EXPECT_EQ(whole.substr(0, 4), "VPC1");
  const auto u32 = [](const std::string& bytes, std::size_t offset) {
    std::uint32_t value = 0;
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
  };
  const auto f32 = [](const std::string& bytes, std::size_t offset) {
    float value = 0;
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
  };
  EXPECT_EQ(u32(whole, 4), 10u);
  EXPECT_EQ(u32(whole, 8), 1u);  // intensities follow
  EXPECT_EQ(u32(whole, 12), 10u);
  EXPECT_EQ(u32(whole, 16), 3u);
  EXPECT_FLOAT_EQ(f32(whole, 20), 0.05f);
  EXPECT_EQ(f32(whole, 32 + 12 * 7 + 4), 14.0f);        // point 7's y
  EXPECT_FLOAT_EQ(f32(whole, 32 + 120 + 4 * 7), 0.7f);  // point 7's intensity

  const std::string half = EncodeMap(snapshot, 5);
  ASSERT_EQ(half.size(), 32u + 5 * 16);
  EXPECT_EQ(u32(half, 4), 5u);
  EXPECT_EQ(u32(half, 12), 10u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(f32(half, 32 + 12 * k), 2.0f * static_cast<float>(k)) << "every second point";

  snapshot.intensity.clear();
  const std::string plain = EncodeMap(snapshot, 3);
  EXPECT_EQ(plain.size(), 32u + 3 * 12);
  EXPECT_EQ(u32(plain, 8), 0u);
}

}  // namespace
}  // namespace vantage::mission::http
