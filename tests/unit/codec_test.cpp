#include "vantage/wire/codec.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace vantage {
namespace {

PointCloud RandomCloud(std::size_t n, bool with_intensity) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-30.0, 30.0);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng) / 10.0);
    if (with_intensity) cloud.intensities.push_back(static_cast<float>(i % 100) / 100.0f);
  }
  return cloud;
}

TEST(Codec, QuantizedRoundTripIsWithinHalfAQuantum) {
  const PointCloud cloud = RandomCloud(5000, true);
  const CodecSettings settings;
  const PointCloud back = UnpackCloud(PackCloud(cloud, settings));
  ASSERT_EQ(back.size(), cloud.size());
  ASSERT_EQ(back.intensities.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_LE((back.points[i] - cloud.points[i]).cwiseAbs().maxCoeff(), settings.quantum_m / 2 + 1e-12);
    EXPECT_NEAR(back.intensities[i], cloud.intensities[i], 1.0 / 65535.0);
  }
}

TEST(Codec, Float32RoundTrip) {
  const PointCloud cloud = RandomCloud(1000, false);
  const PointCloud back = UnpackCloud(PackCloudFloat32(cloud));
  ASSERT_EQ(back.size(), cloud.size());
  EXPECT_FALSE(back.has_intensity());
  for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_LT((back.points[i] - cloud.points[i]).norm(), 1e-5);
}

TEST(Codec, SmoothScanCompressesWellBelowRawFloats) {
  // A scan line sweeping a wall: consecutive points are close, which is what the delta coding exploits.
  PointCloud cloud;
  for (int i = 0; i < 100000; ++i) {
    const double angle = i * 0.0005;
    cloud.points.emplace_back(5.0 * std::cos(angle), 5.0 * std::sin(angle), 1.0 + 0.001 * (i % 7));
  }
  const v1::PackedCloud packed = PackCloud(cloud);
  EXPECT_LT(static_cast<double>(packed.data().size()), 0.4 * 12.0 * static_cast<double>(cloud.size()));
}

TEST(Codec, TruncatedChunkIsRejected) {
  v1::PackedCloud packed = PackCloud(RandomCloud(1000, false));
  packed.mutable_data()->resize(packed.data().size() / 2);
  EXPECT_THROW(UnpackCloud(packed), CodecError);
  packed.set_crc32(Crc32(packed.data()));  // even with a matching CRC the size check catches it
  EXPECT_THROW(UnpackCloud(packed), CodecError);
}

TEST(Codec, NanPointsAreRejectedOnBothSides) {
  PointCloud cloud = RandomCloud(10, false);
  cloud.points[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PackCloud(cloud), CodecError);
  EXPECT_THROW(UnpackCloud(PackCloudFloat32(cloud)), CodecError);
}

TEST(Codec, OversizedChunkIsRejected) { EXPECT_THROW(UnpackCloud(PackCloud(RandomCloud(100, false)), 50), CodecError); }

std::string SkippableFrame(std::size_t payload_bytes) {
  std::string frame = {'\x50', '\x2a', '\x4d', '\x18'};  // a skippable frame's magic, little endian
  for (int byte = 0; byte < 4; ++byte) frame.push_back(static_cast<char>((payload_bytes >> (8 * byte)) & 0xffu));
  frame.append(payload_bytes, 'x');
  return frame;
}

TEST(Codec, HostileChunksAreRefusedWithTheirReason) {
  const auto error_of = [](const v1::PackedCloud& packed) -> std::string {
    try {
      UnpackCloud(packed);
    } catch (const CodecError& error) {
      return error.what();
    }
    return "";
  };
  const v1::PackedCloud one_point = PackCloud(RandomCloud(1, false));
  ASSERT_EQ(error_of(one_point), "");

  // A huge quantum turns every delta into an infinity (and voxel keys into undefined casts downstream).
  v1::PackedCloud packed = one_point;
  packed.set_quantum_m(1e308);
  EXPECT_NE(error_of(packed).find("quantum_m"), std::string::npos) << error_of(packed);
  packed.set_quantum_m(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(error_of(packed).find("quantum_m"), std::string::npos) << error_of(packed);

  // A legal quantum that scales legal deltas beyond any building site.
  PointCloud far;
  far.points = {{50000.0, 0.0, 0.0}};
  packed = PackCloud(far);
  ASSERT_EQ(error_of(packed), "");
  packed.set_quantum_m(kMaxQuantumM);
  EXPECT_NE(error_of(packed).find("beyond the codec's"), std::string::npos) << error_of(packed);
  far.points[0].x() = 2 * kMaxAbsCoordinateM;
  EXPECT_NE(error_of(PackCloudFloat32(far)).find("beyond the codec's"), std::string::npos);
  EXPECT_THROW(PackCloud(far), CodecError);

  // Skippable frames after (or before) the real one: a one-point chunk carrying a megabyte.
  packed = one_point;
  packed.mutable_data()->append(SkippableFrame(1 << 20));
  packed.set_crc32(Crc32(packed.data()));
  EXPECT_NE(error_of(packed).find("more than 12 bytes of contents can compress to"), std::string::npos)
      << error_of(packed);
  packed = one_point;
  packed.mutable_data()->append(SkippableFrame(4));
  packed.set_crc32(Crc32(packed.data()));
  EXPECT_NE(error_of(packed).find("more than one zstd frame"), std::string::npos) << error_of(packed);
  packed = one_point;
  packed.set_data(SkippableFrame(4) + one_point.data());
  packed.set_crc32(Crc32(packed.data()));
  EXPECT_NE(error_of(packed), "");

  CodecSettings settings;
  settings.quantum_m = 0.0;
  EXPECT_THROW(PackCloud(RandomCloud(3, false), settings), CodecError);
}

TEST(Codec, ChunksConcatenateInOrder) {
  const PointCloud cloud = RandomCloud(1000, true);
  CodecSettings settings;
  settings.max_points_per_chunk = 300;
  const std::vector<v1::PackedCloud> chunks = PackChunks(cloud, settings);
  ASSERT_EQ(chunks.size(), 4u);
  google::protobuf::RepeatedPtrField<v1::PackedCloud> repeated(chunks.begin(), chunks.end());
  const PointCloud back = UnpackChunks(repeated);
  ASSERT_EQ(back.size(), cloud.size());
  EXPECT_LT((back.points[999] - cloud.points[999]).norm(), 1e-4);
}

}  // namespace
}  // namespace vantage
