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

// What a decoded coordinate may be, in the sender's frame: 100 km holds any building site, and keeps every voxel key
// of the services (voxels down to 0.1 mm) inside a 32-bit integer, so no float-to-integer cast downstream overflows.
inline constexpr double kMaxAbsCoordinateM = 1.0e5;
// The most points one scan may have, everywhere: the gateway refuses a larger upload (and mission and agent settings
// that would sweep more directions), and every service unpacks at most this many. 16.7 M points is a TLS scan at
// 0.06 deg over the whole sphere. Quantized it is ~235 MB raw, and whether that fits the one 64 MiB message that
// carries a scan to the services depends on how well it compresses (not measured at this size), so the gateway
// also caps an upload's bytes (UploadLimits::max_bytes_per_scan).
inline constexpr std::uint64_t kMaxScanPoints = 1u << 24;
// The quantum a chunk may declare: below 1 µm a 32-bit delta spans only metres; above 1 cm it loses the scan.
inline constexpr double kMinQuantumM = 1.0e-6;
inline constexpr double kMaxQuantumM = 0.01;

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

// Unpacks and validates: known encoding, CRC, one zstd frame no bigger than its contents can compress to, exact
// decompressed size, quantum within [kMinQuantumM, kMaxQuantumM], finite coordinates within kMaxAbsCoordinateM, point
// count within `max_points`. Throws CodecError naming the problem.
PointCloud UnpackCloud(const v1::PackedCloud& packed, std::uint64_t max_points = 1u << 24);

// Splits a cloud into chunks of at most `settings.max_points_per_chunk` points, packed.
std::vector<v1::PackedCloud> PackChunks(const PointCloud& cloud, const CodecSettings& settings = {});
// Unpacks and concatenates chunks in order.
PointCloud UnpackChunks(const google::protobuf::RepeatedPtrField<v1::PackedCloud>& chunks,
                        std::uint64_t max_points = kMaxScanPoints);
void Append(PointCloud& into, const PointCloud& more);

std::uint32_t Crc32(const std::string& bytes);

}  // namespace vantage
