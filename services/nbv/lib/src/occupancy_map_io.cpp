// OccupancyMap::Serialize / Deserialize: the whole map as one zstd-compressed blob, so a restarted nbv service
// resumes from a stored snapshot plus the scans after it instead of re-inserting every scan.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>

#include <zstd.h>

#include "vantage/nbv/occupancy_map.hpp"

namespace vantage::nbv {
namespace {

constexpr char kMagic[8] = {'V', 'N', 'B', 'V', 'M', 'A', 'P', '1'};

class Writer {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void PutBytes(const std::string& bytes) {
    Put<std::uint64_t>(bytes.size());
    out_ += bytes;
  }
  // 32-bit words byte-plane shuffled (all first bytes, then all second bytes, ...): coordinates of one scan share
  // their high bytes, which zstd then sees as long runs.
  void PutShuffled(const std::vector<float>& values) {
    Put<std::uint64_t>(values.size());
    const std::size_t offset = out_.size();
    out_.resize(offset + values.size() * 4);
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::uint32_t word;
      std::memcpy(&word, &values[i], 4);
      for (int byte = 0; byte < 4; ++byte)
        out_[offset + static_cast<std::size_t>(byte) * values.size() + i] =
            static_cast<char>((word >> (8 * byte)) & 0xffu);
    }
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : in_(bytes) {}
  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>);
    Need(sizeof(T));
    T value;
    std::memcpy(&value, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string GetBytes() {
    const auto size = Get<std::uint64_t>();
    Need(size);
    std::string bytes = in_.substr(at_, size);
    at_ += size;
    return bytes;
  }
  std::vector<float> GetShuffled() {
    const auto count = Get<std::uint64_t>();
    if (count > (in_.size() - at_) / 4) throw std::runtime_error("map snapshot is truncated");
    std::vector<float> values(count);
    for (std::size_t i = 0; i < count; ++i) {
      std::uint32_t word = 0;
      for (int byte = 0; byte < 4; ++byte)
        word |= static_cast<std::uint32_t>(
                    static_cast<unsigned char>(in_[at_ + static_cast<std::size_t>(byte) * count + i]))
                << (8 * byte);
      std::memcpy(&values[i], &word, 4);
    }
    at_ += count * 4;
    return values;
  }
  bool AtEnd() const { return at_ == in_.size(); }

 private:
  void Need(std::uint64_t size) const {
    if (size > in_.size() - at_) throw std::runtime_error("map snapshot is truncated");
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

// The octree in OctoMap's full format (every node's log-odds, as in .ot files, not only the binary occupied/free of
// .bt), so scans inserted after a reload update exactly the values they would have updated before.
std::string WriteTree(const octomap::OcTree& tree) {
  std::ostringstream out(std::ios::binary);
  if (!tree.writeData(out)) throw std::runtime_error("octree serialization failed");
  return out.str();
}

std::unique_ptr<octomap::OcTree> ReadTree(double resolution_m, const std::string& bytes) {
  try {
    CheckResolution(resolution_m);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(std::string("map snapshot holds an octree of ") + error.what());
  }
  auto tree = std::make_unique<octomap::OcTree>(resolution_m);
  std::istringstream in(bytes, std::ios::binary);
  if (!tree->readData(in)) throw std::runtime_error("map snapshot's octree is corrupt");
  if (in.tellg() != static_cast<std::streamoff>(bytes.size()))
    throw std::runtime_error("map snapshot's octree is corrupt");
  return tree;
}

// Decompresses into a buffer that doubles as the frame produces bytes, so memory follows what the frame really
// holds: a few bytes can declare any content size.
std::string DecompressBounded(const std::string& bytes, std::uint64_t max_raw_bytes) {
  const unsigned long long declared = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR || declared == ZSTD_CONTENTSIZE_UNKNOWN)
    throw std::runtime_error("map snapshot is not a zstd frame");
  if (declared > max_raw_bytes) throw std::runtime_error("map snapshot is larger than the limit");
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context(ZSTD_createDCtx(), ZSTD_freeDCtx);
  ZSTD_inBuffer in{bytes.data(), bytes.size(), 0};
  std::string raw;
  std::size_t produced = 0;
  while (true) {
    if (produced == raw.size()) {
      // One byte beyond the declared size, so a frame that holds more is caught rather than cut.
      if (raw.size() > declared) throw std::runtime_error("map snapshot holds more than its frame declares");
      raw.resize(static_cast<std::size_t>(
          std::min<unsigned long long>(declared + 1, std::max<std::size_t>(1u << 20, 2 * raw.size()))));
    }
    ZSTD_outBuffer out{raw.data(), raw.size(), produced};
    const std::size_t hint = ZSTD_decompressStream(context.get(), &out, &in);
    if (ZSTD_isError(hint))
      throw std::runtime_error(std::string("map snapshot is corrupt: ") + ZSTD_getErrorName(hint));
    produced = out.pos;
    if (hint == 0) break;  // the frame is decoded, checksum included
    if (in.pos == in.size && out.pos < out.size) throw std::runtime_error("map snapshot is truncated");
  }
  if (produced != declared) throw std::runtime_error("map snapshot holds other than its frame declares");
  if (in.pos != in.size) throw std::runtime_error("map snapshot has bytes after its frame");
  raw.resize(produced);
  return raw;
}

void CheckFiniteWithin(double value, double limit, const char* what) {
  if (!(std::isfinite(value) && std::abs(value) <= limit)) {
    throw std::runtime_error(std::string("map snapshot holds a scan whose ") + what + " is " + std::to_string(value));
  }
}

}  // namespace

std::string OccupancyMap::Serialize() const {
  Writer writer;
  writer.Put(kMagic);
  writer.Put<std::uint32_t>(sizeof(OccupancyMapSettings));  // a snapshot from a build with other settings is refused
  writer.Put(settings_);
  writer.PutBytes(WriteTree(*tree_));
  writer.Put<std::uint8_t>(prepared_ ? 1 : 0);
  if (prepared_) {
    writer.Put(prepared_resolution_m_);
    writer.PutBytes(WriteTree(*prepared_));
  }
  writer.Put<std::uint64_t>(scans_.size());
  for (const StoredScan& scan : scans_) {
    writer.Put(scan.origin.x());
    writer.Put(scan.origin.y());
    writer.Put(scan.origin.z());
    writer.Put(scan.max_range_m);
    writer.Put(scan.min_elevation_deg);
    writer.Put(scan.max_elevation_deg);
    std::vector<float> coordinates;
    coordinates.reserve(scan.points.size() * 3);
    for (const octomap::point3d& point : scan.points)
      for (int axis = 0; axis < 3; ++axis) coordinates.push_back(point(axis));
    writer.PutShuffled(coordinates);
  }
  // Sorted, so the same map gives the same bytes whatever order the hash set holds its cells in.
  std::vector<Eigen::Vector2i> cells(obstacle_cells_.begin(), obstacle_cells_.end());
  std::sort(cells.begin(), cells.end(), [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return std::tie(a.x(), a.y()) < std::tie(b.x(), b.y());
  });
  writer.Put<std::uint64_t>(cells.size());
  for (const Eigen::Vector2i& cell : cells) {
    writer.Put<std::int32_t>(cell.x());
    writer.Put<std::int32_t>(cell.y());
  }

  const std::string& raw = writer.bytes();
  // With zstd's content checksum, so a blob damaged in storage is refused rather than read as another map.
  std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> context(ZSTD_createCCtx(), ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_compressionLevel, 3);
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_checksumFlag, 1);
  std::string compressed(ZSTD_compressBound(raw.size()), '\0');
  const std::size_t size = ZSTD_compress2(context.get(), compressed.data(), compressed.size(), raw.data(), raw.size());
  if (ZSTD_isError(size))
    throw std::runtime_error(std::string("map snapshot compression failed: ") + ZSTD_getErrorName(size));
  compressed.resize(size);
  return compressed;
}

OccupancyMap OccupancyMap::Deserialize(const std::string& bytes, std::uint64_t max_raw_bytes) {
  const std::string raw = DecompressBounded(bytes, max_raw_bytes);

  Reader reader(raw);
  const auto magic = reader.Get<std::array<char, 8>>();
  if (!std::equal(magic.begin(), magic.end(), kMagic)) throw std::runtime_error("not a Vantage map snapshot");
  if (reader.Get<std::uint32_t>() != sizeof(OccupancyMapSettings))
    throw std::runtime_error("map snapshot was written with other map settings");
  const auto settings = reader.Get<OccupancyMapSettings>();
  if (const auto error = settings.Validate()) throw std::runtime_error("map snapshot's settings: " + *error);
  OccupancyMap map(settings);
  map.tree_ = ReadTree(map.settings_.resolution_m, reader.GetBytes());
  if (reader.Get<std::uint8_t>() != 0) {
    map.prepared_resolution_m_ = reader.Get<double>();
    map.prepared_ = ReadTree(map.prepared_resolution_m_, reader.GetBytes());
  }
  const auto scan_count = reader.Get<std::uint64_t>();
  for (std::uint64_t i = 0; i < scan_count; ++i) {
    StoredScan scan;
    const auto x = reader.Get<float>(), y = reader.Get<float>(), z = reader.Get<float>();
    scan.origin = octomap::point3d(x, y, z);
    scan.max_range_m = reader.Get<double>();
    scan.min_elevation_deg = reader.Get<double>();
    scan.max_elevation_deg = reader.Get<double>();
    // The limits of the codec (100 km) and of a scanner (10 km; -1 is InsertScan's "no limit").
    for (int axis = 0; axis < 3; ++axis) CheckFiniteWithin(scan.origin(axis), 1e5, "origin");
    if (scan.max_range_m != -1.0) CheckFiniteWithin(scan.max_range_m, 1e4, "max_range_m");
    if (!(scan.max_range_m == -1.0 || scan.max_range_m > 0.0))
      throw std::runtime_error("map snapshot holds a scan whose max_range_m is " + std::to_string(scan.max_range_m));
    CheckFiniteWithin(scan.min_elevation_deg, 90.0, "min_elevation_deg");
    CheckFiniteWithin(scan.max_elevation_deg, 90.0, "max_elevation_deg");
    if (scan.min_elevation_deg > scan.max_elevation_deg)
      throw std::runtime_error("map snapshot holds a scan whose elevations are reversed");
    const std::vector<float> coordinates = reader.GetShuffled();
    if (coordinates.size() % 3 != 0) throw std::runtime_error("map snapshot holds a partial point");
    for (const float coordinate : coordinates) CheckFiniteWithin(coordinate, 1e5, "point coordinate");
    scan.points.reserve(coordinates.size() / 3);
    for (std::size_t k = 0; k < coordinates.size(); k += 3)
      scan.points.push_back(coordinates[k], coordinates[k + 1], coordinates[k + 2]);
    map.scans_.push_back(std::move(scan));
  }
  const auto cell_count = reader.Get<std::uint64_t>();
  for (std::uint64_t i = 0; i < cell_count; ++i) {
    const auto x = reader.Get<std::int32_t>();
    map.obstacle_cells_.insert(Eigen::Vector2i(x, reader.Get<std::int32_t>()));
  }
  if (!reader.AtEnd()) throw std::runtime_error("map snapshot has trailing bytes");
  return map;
}

}  // namespace vantage::nbv
