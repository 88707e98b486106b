#include "vantage/wire/codec.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <zlib.h>

#include "zstd_frame.hpp"

namespace vantage {
namespace {

std::uint32_t ZigZag(std::int64_t value) { return static_cast<std::uint32_t>((value << 1) ^ (value >> 63)); }
std::int64_t UnZigZag(std::uint32_t value) {
  return static_cast<std::int64_t>(value >> 1) ^ -static_cast<std::int64_t>(value & 1u);
}

// Byte-shuffles 32-bit words (all first bytes, then all second bytes, ...) so zstd sees long runs of small values.
void AppendShuffled(const std::vector<std::uint32_t>& words, std::string& out) {
  const std::size_t offset = out.size();
  out.resize(offset + words.size() * 4);
  for (int byte = 0; byte < 4; ++byte) {
    char* plane = out.data() + offset + static_cast<std::size_t>(byte) * words.size();
    for (std::size_t i = 0; i < words.size(); ++i) plane[i] = static_cast<char>((words[i] >> (8 * byte)) & 0xffu);
  }
}

std::vector<std::uint32_t> ReadShuffled(const std::string& raw, std::size_t offset, std::size_t count) {
  std::vector<std::uint32_t> words(count, 0);
  for (int byte = 0; byte < 4; ++byte) {
    const auto* plane =
        reinterpret_cast<const unsigned char*>(raw.data() + offset + static_cast<std::size_t>(byte) * count);
    for (std::size_t i = 0; i < count; ++i) words[i] |= static_cast<std::uint32_t>(plane[i]) << (8 * byte);
  }
  return words;
}

std::size_t BytesPerPoint(v1::PackedCloud::Encoding encoding, bool has_intensity) {
  if (encoding == v1::PackedCloud::ENCODING_QUANTIZED_DELTA_ZSTD) return 12 + (has_intensity ? 2 : 0);
  return 12 + (has_intensity ? 4 : 0);
}

void CheckIntensities(const PointCloud& cloud) {
  if (cloud.has_intensity() && cloud.intensities.size() != cloud.points.size()) {
    throw CodecError("cloud has " + std::to_string(cloud.intensities.size()) + " intensities for " +
                     std::to_string(cloud.points.size()) + " points");
  }
}

v1::PackedCloud Finish(v1::PackedCloud::Encoding encoding, const PointCloud& cloud, const std::string& raw,
                       const CodecSettings& settings) {
  v1::PackedCloud packed;
  packed.set_encoding(encoding);
  packed.set_point_count(static_cast<std::uint32_t>(cloud.size()));
  packed.set_quantum_m(settings.quantum_m);
  packed.set_has_intensity(cloud.has_intensity());
  packed.set_data(CompressFrame(raw, settings.zstd_level, "chunk"));
  packed.set_crc32(Crc32(packed.data()));
  return packed;
}

}  // namespace

std::uint32_t Crc32(const std::string& bytes) {
  return static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

v1::PackedCloud PackCloud(const PointCloud& cloud, const CodecSettings& settings) {
  CheckIntensities(cloud);
  const std::size_t n = cloud.size();
  std::string raw;
  raw.reserve(n * BytesPerPoint(v1::PackedCloud::ENCODING_QUANTIZED_DELTA_ZSTD, cloud.has_intensity()));
  const double limit = settings.quantum_m * static_cast<double>(std::numeric_limits<std::int32_t>::max());
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<std::uint32_t> deltas(n);
    std::int64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double value = cloud.points[i][axis];
      if (!std::isfinite(value)) throw CodecError("point " + std::to_string(i) + " has a NaN or infinite coordinate");
      if (std::abs(value) > limit) throw CodecError("point " + std::to_string(i) + " is out of the encodable range");
      const auto quantized = static_cast<std::int64_t>(std::llround(value / settings.quantum_m));
      deltas[i] = ZigZag(quantized - previous);
      previous = quantized;
    }
    AppendShuffled(deltas, raw);
  }
  if (cloud.has_intensity()) {
    const std::size_t offset = raw.size();
    raw.resize(offset + 2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const float clamped = std::clamp(std::isfinite(cloud.intensities[i]) ? cloud.intensities[i] : 0.0f, 0.0f, 1.0f);
      const auto value = static_cast<std::uint16_t>(std::lround(clamped * 65535.0f));
      raw[offset + i] = static_cast<char>(value & 0xffu);
      raw[offset + n + i] = static_cast<char>(value >> 8);
    }
  }
  return Finish(v1::PackedCloud::ENCODING_QUANTIZED_DELTA_ZSTD, cloud, raw, settings);
}

v1::PackedCloud PackCloudFloat32(const PointCloud& cloud, const CodecSettings& settings) {
  CheckIntensities(cloud);
  std::string raw;
  raw.reserve(cloud.size() * BytesPerPoint(v1::PackedCloud::ENCODING_FLOAT32_ZSTD, cloud.has_intensity()));
  for (const Eigen::Vector3d& point : cloud.points) {
    const float xyz[3] = {static_cast<float>(point.x()), static_cast<float>(point.y()), static_cast<float>(point.z())};
    raw.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  }
  for (const float intensity : cloud.intensities) raw.append(reinterpret_cast<const char*>(&intensity), sizeof(float));
  return Finish(v1::PackedCloud::ENCODING_FLOAT32_ZSTD, cloud, raw, settings);
}

PointCloud UnpackCloud(const v1::PackedCloud& packed, std::uint64_t max_points) {
  const auto encoding = packed.encoding();
  if (encoding != v1::PackedCloud::ENCODING_QUANTIZED_DELTA_ZSTD &&
      encoding != v1::PackedCloud::ENCODING_FLOAT32_ZSTD) {
    throw CodecError("unknown point cloud encoding " + std::to_string(static_cast<int>(encoding)));
  }
  const std::size_t n = packed.point_count();
  if (n > max_points) {
    throw CodecError("chunk has " + std::to_string(n) + " points, more than the limit of " +
                     std::to_string(max_points));
  }
  if (Crc32(packed.data()) != packed.crc32()) throw CodecError("chunk CRC mismatch: the data is truncated or corrupt");
  const bool has_intensity = packed.has_intensity();
  const std::string raw = DecompressFrame(packed.data(), n * BytesPerPoint(encoding, has_intensity), "chunk");

  PointCloud cloud;
  cloud.points.resize(n);
  if (encoding == v1::PackedCloud::ENCODING_QUANTIZED_DELTA_ZSTD) {
    if (!(packed.quantum_m() > 0.0) || !std::isfinite(packed.quantum_m()))
      throw CodecError("chunk has no valid quantum_m");
    for (int axis = 0; axis < 3; ++axis) {
      const std::vector<std::uint32_t> deltas = ReadShuffled(raw, static_cast<std::size_t>(axis) * 4 * n, n);
      std::int64_t value = 0;
      for (std::size_t i = 0; i < n; ++i) {
        value += UnZigZag(deltas[i]);
        cloud.points[i][axis] = static_cast<double>(value) * packed.quantum_m();
      }
    }
    if (has_intensity) {
      cloud.intensities.resize(n);
      const auto* bytes = reinterpret_cast<const unsigned char*>(raw.data() + 12 * n);
      for (std::size_t i = 0; i < n; ++i) {
        cloud.intensities[i] = static_cast<float>(bytes[i] | (bytes[n + i] << 8)) / 65535.0f;
      }
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      float xyz[3];
      std::memcpy(xyz, raw.data() + 12 * i, sizeof(xyz));
      for (int axis = 0; axis < 3; ++axis) {
        if (!std::isfinite(xyz[axis])) {
          throw CodecError("point " + std::to_string(i) + " has a NaN or infinite coordinate");
        }
        cloud.points[i][axis] = xyz[axis];
      }
    }
    if (has_intensity) {
      cloud.intensities.resize(n);
      std::memcpy(cloud.intensities.data(), raw.data() + 12 * n, 4 * n);
    }
  }
  return cloud;
}

std::vector<v1::PackedCloud> PackChunks(const PointCloud& cloud, const CodecSettings& settings) {
  std::vector<v1::PackedCloud> chunks;
  const std::size_t step = std::max<std::size_t>(1, settings.max_points_per_chunk);
  for (std::size_t begin = 0; begin < cloud.size() || (begin == 0 && cloud.empty()); begin += step) {
    const std::size_t end = std::min(cloud.size(), begin + step);
    PointCloud part;
    part.points.assign(cloud.points.begin() + static_cast<std::ptrdiff_t>(begin),
                       cloud.points.begin() + static_cast<std::ptrdiff_t>(end));
    if (cloud.has_intensity()) {
      part.intensities.assign(cloud.intensities.begin() + static_cast<std::ptrdiff_t>(begin),
                              cloud.intensities.begin() + static_cast<std::ptrdiff_t>(end));
    }
    chunks.push_back(PackCloud(part, settings));
    if (cloud.empty()) break;
  }
  return chunks;
}

void Append(PointCloud& into, const PointCloud& more) {
  const bool keep_intensity = (into.empty() || into.has_intensity()) && more.has_intensity();
  if (!keep_intensity) into.intensities.clear();
  into.points.insert(into.points.end(), more.points.begin(), more.points.end());
  if (keep_intensity) into.intensities.insert(into.intensities.end(), more.intensities.begin(), more.intensities.end());
}

PointCloud UnpackChunks(const google::protobuf::RepeatedPtrField<v1::PackedCloud>& chunks, std::uint64_t max_points) {
  PointCloud cloud;
  for (const v1::PackedCloud& chunk : chunks) {
    Append(cloud, UnpackCloud(chunk, max_points));
    if (cloud.size() > max_points)
      throw CodecError("scan exceeds the limit of " + std::to_string(max_points) + " points");
  }
  return cloud;
}

}  // namespace vantage
