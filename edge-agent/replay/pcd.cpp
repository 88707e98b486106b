#include "replay/pcd.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

// PCL's PCD reader knows every variant of the format (ascii, binary, binary_compressed, versions .5 and 0.7); its
// headers are heavy, so they stay in this file.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

namespace vantage::replay {
namespace {

template <class Value>
double Load(const std::uint8_t* bytes) {
  Value value;
  std::memcpy(&value, bytes, sizeof value);
  return static_cast<double>(value);
}

double Decode(const std::uint8_t* bytes, std::uint8_t datatype) {
  using Type = pcl::PCLPointField::PointFieldTypes;
  switch (datatype) {
    case Type::INT8:
      return Load<std::int8_t>(bytes);
    case Type::UINT8:
      return Load<std::uint8_t>(bytes);
    case Type::INT16:
      return Load<std::int16_t>(bytes);
    case Type::UINT16:
      return Load<std::uint16_t>(bytes);
    case Type::INT32:
      return Load<std::int32_t>(bytes);
    case Type::UINT32:
      return Load<std::uint32_t>(bytes);
    case Type::INT64:
      return Load<std::int64_t>(bytes);
    case Type::UINT64:
      return Load<std::uint64_t>(bytes);
    case Type::FLOAT32:
      return Load<float>(bytes);
    case Type::FLOAT64:
      return Load<double>(bytes);
    default:
      throw std::runtime_error("PCD field of unknown type " + std::to_string(datatype));
  }
}

// PCL reads a value it cannot parse in an ascii PCD as 0 without a word (atof), so every value is checked here to be
// a number, NaN included (as the format writes a missing point).
void CheckAsciiValues(std::istream& in, const std::string& path, std::size_t line_number) {
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream values(line);
    std::string value;
    while (values >> value) {
      double number = 0.0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
      if (error != std::errc() || end != value.data() + value.size()) {
        throw std::runtime_error(path + ": line " + std::to_string(line_number) + ": '" + value + "' is not a number");
      }
    }
  }
}

// PCL 1.13's reader crashes on a header without FIELDS (any text file, say) and skips unknown keywords silently, so
// the header's keywords are checked here first; PCL then parses the header and the data.
void CheckHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  static const std::set<std::string> kKeywords = {"VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
                                                  "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  bool has_fields = false;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#') continue;
    const std::string where = path + ": header line " + std::to_string(line_number) + ": ";
    if (kKeywords.count(keyword) == 0) throw std::runtime_error(where + "unknown keyword '" + keyword + "'");
    if (keyword == "FIELDS" || keyword == "COLUMNS") has_fields = true;
    if (keyword == "DATA") {
      if (!has_fields) throw std::runtime_error(where + "DATA before any FIELDS");
      std::string kind;
      words >> kind;
      if (kind == "ascii") CheckAsciiValues(in, path, line_number);
      return;
    }
  }
  throw std::runtime_error(path + ": the header ends without a DATA line (not a PCD file?)");
}

const pcl::PCLPointField* Find(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

}  // namespace

PointCloud ReadPcd(const std::string& path) {
  CheckHeader(path);
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 stored;
  // PCL reports what it found wrong on stderr and only returns a code; the message here names the file.
  if (reader.read(path, stored) < 0) {
    throw std::runtime_error(path + ": not a PCD file PCL can read (bad header, or fewer points than it declares)");
  }
  const pcl::PCLPointField* x = Find(stored, "x");
  const pcl::PCLPointField* y = Find(stored, "y");
  const pcl::PCLPointField* z = Find(stored, "z");
  if (!x || !y || !z) throw std::runtime_error(path + ": the FIELDS lack x, y or z");
  const pcl::PCLPointField* intensity = Find(stored, "intensity");

  const std::size_t count = static_cast<std::size_t>(stored.width) * stored.height;
  if (stored.data.size() < count * stored.point_step) {
    throw std::runtime_error(path + ": the file is truncated (" + std::to_string(count) + " points declared)");
  }
  PointCloud cloud;
  cloud.points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* record = stored.data.data() + i * stored.point_step;
    const Eigen::Vector3d point(Decode(record + x->offset, x->datatype), Decode(record + y->offset, y->datatype),
                                Decode(record + z->offset, z->datatype));
    if (!point.allFinite()) continue;  // the holes of organized clouds
    cloud.points.push_back(point);
    if (intensity) {
      cloud.intensities.push_back(static_cast<float>(Decode(record + intensity->offset, intensity->datatype)));
    }
  }
  return cloud;
}

}  // namespace vantage::replay
