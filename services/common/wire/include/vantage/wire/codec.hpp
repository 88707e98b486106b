#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/v1/geometry.pb.h"

namespace vantage {

// Thrown for any cloud that cannot be packed or unpacked; the message says what is wrong.
struct CodecError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CodecSettings {
  double quantum_m = 0.0001;  // 0.1 mm, a tenth of the scanner's range noise
  int zstd_level = 3;
  std::uint32_t max_points_per_chunk = 262144;
};

// Packs points (and intensities, if any) with the quantized delta encoding. Throws on NaN/Inf or out-of-range points.
v1::PackedCloud PackCloud(const PointCloud& cloud, const CodecSettings& settings = {});
// Packs with the plain float32 encoding (no range limit, no quantization); still refuses nothing: it is the
// receiver's decoder that validates.
v1::PackedCloud PackCloudFloat32(const PointCloud& cloud, const CodecSettings& settings = {});

// Unpacks and validates: known encoding, CRC, exact decompressed size, finite coordinates, point count within
// `max_points`. Throws CodecError naming the problem.
PointCloud UnpackCloud(const v1::PackedCloud& packed, std::uint64_t max_points = 1u << 24);

// Splits a cloud into chunks of at most `settings.max_points_per_chunk` points, packed.
std::vector<v1::PackedCloud> PackChunks(const PointCloud& cloud, const CodecSettings& settings = {});
// Unpacks and concatenates chunks in order.
PointCloud UnpackChunks(const google::protobuf::RepeatedPtrField<v1::PackedCloud>& chunks,
                        std::uint64_t max_points = 1u << 26);
void Append(PointCloud& into, const PointCloud& more);

std::uint32_t Crc32(const std::string& bytes);

}  // namespace vantage
