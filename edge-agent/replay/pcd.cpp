#include "replay/pcd.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

// PCL's PCD reader knows every variant of the format (ascii, binary, binary_compressed, versions .5 and 0.7); its
// headers are heavy, so they stay in this file.
#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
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

// What the header declares about the size of the data, as far as it needs checking before PCL allocates for it.
struct DeclaredSize {
  std::vector<std::uint64_t> field_bytes;   // SIZE
  std::vector<std::uint64_t> field_counts;  // COUNT
  std::uint64_t width = 0, height = 1, points = 0;
};

std::uint64_t ParseCount(const std::string& word, const std::string& where) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size()) {
    throw std::runtime_error(where + "'" + word + "' is not a count");
  }
  return value;
}

// PCL sizes its buffer from the header before it reads any data, so a few bytes could ask it for terabytes: the
// declared points must fit in the bytes that follow the header. A compressed body is bounded by LZF's best ratio (a
// 3-byte back reference copies at most 264 bytes).
void CheckDeclaredSizeFits(const DeclaredSize& declared, const std::string& kind, std::uint64_t body_bytes,
                           const std::string& path) {
  if (declared.field_bytes.empty()) return;  // PCL names a header without SIZE
  std::uint64_t record_bytes = 0, values = 0;
  for (std::size_t f = 0; f < declared.field_bytes.size(); ++f) {
    const std::uint64_t count = f < declared.field_counts.size() ? declared.field_counts[f] : 1;
    if (declared.field_bytes[f] > 8 || count > (1u << 20)) {
      throw std::runtime_error(path + ": field " + std::to_string(f + 1) + " has SIZE " +
                               std::to_string(declared.field_bytes[f]) + " and COUNT " + std::to_string(count) +
                               " (a value takes 1 to 8 bytes, a field at most 2^20 values)");
    }
    record_bytes += declared.field_bytes[f] * count;
    values += count;
  }
  const bool grid_overflows = declared.width != 0 && declared.height > UINT64_MAX / declared.width;
  const std::uint64_t grid = grid_overflows ? UINT64_MAX : declared.width * declared.height;
  const std::uint64_t points = std::max(declared.points, grid);
  if (points == 0 || record_bytes == 0) return;
  std::uint64_t capacity = 0;  // how many points the body could hold
  if (kind == "ascii") {
    capacity = (body_bytes + 1) / (2 * values);
  } else if (kind == "binary_compressed") {
    capacity = (body_bytes * 88 + 88) / record_bytes;
  } else {
    capacity = body_bytes / record_bytes;
  }
  if (points > capacity) {
    throw std::runtime_error(path + ": the header declares " + std::to_string(points) + " points (" +
                             std::to_string(record_bytes) + " bytes each), more than the " +
                             std::to_string(body_bytes) + " bytes of data can hold");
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
  bool has_point_count = false;
  std::vector<std::string> field_names;
  std::vector<std::string> field_types;
  DeclaredSize declared;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#') continue;
    const std::string where = path + ": header line " + std::to_string(line_number) + ": ";
    if (kKeywords.count(keyword) == 0) throw std::runtime_error(where + "unknown keyword '" + keyword + "'");
    std::string word;
    if (keyword == "FIELDS" || keyword == "COLUMNS") {
      has_fields = true;
      while (words >> word) field_names.push_back(word);
    } else if (keyword == "TYPE") {
      while (words >> word) {
        if (word != "I" && word != "U" && word != "F") {
          throw std::runtime_error(where + "TYPE '" + word + "' is not I, U or F");
        }
        field_types.push_back(word);
      }
    } else if (keyword == "SIZE" || keyword == "COUNT") {
      auto& list = keyword == "SIZE" ? declared.field_bytes : declared.field_counts;
      while (words >> word) list.push_back(ParseCount(word, where));
    } else if (keyword == "WIDTH" || keyword == "HEIGHT" || keyword == "POINTS") {
      if (!(words >> word)) throw std::runtime_error(where + keyword + " without a value");
      const std::uint64_t value = ParseCount(word, where);
      (keyword == "WIDTH" ? declared.width : keyword == "HEIGHT" ? declared.height : declared.points) = value;
      if (keyword != "HEIGHT") has_point_count = true;
    }
    if (keyword == "DATA") {
      if (!has_fields) throw std::runtime_error(where + "DATA before any FIELDS");
      // PCL reads past its buffers on a header whose lists disagree (found by fuzz_pcd_reader), so they must agree
      // before it sees the file.
      const std::size_t fields = field_names.size();
      const auto check_list = [&](const char* name, std::size_t entries) {
        if (entries != fields) {
          throw std::runtime_error(path + ": the header's " + name + " has " + std::to_string(entries) +
                                   " entries for " + std::to_string(fields) + " FIELDS");
        }
      };
      check_list("SIZE", declared.field_bytes.size());
      check_list("TYPE", field_types.size());
      if (!declared.field_counts.empty()) check_list("COUNT", declared.field_counts.size());
      for (const char* axis : {"x", "y", "z"}) {
        if (std::find(field_names.begin(), field_names.end(), axis) == field_names.end()) {
          throw std::runtime_error(path + ": the FIELDS lack x, y or z");
        }
      }
      if (!has_point_count) throw std::runtime_error(path + ": the header has neither WIDTH nor POINTS");
      std::string kind;
      words >> kind;
      if (kind != "ascii" && kind != "binary" && kind != "binary_compressed") {
        throw std::runtime_error(where + "DATA must be ascii, binary or binary_compressed");
      }
      const auto body_start = static_cast<std::uint64_t>(in.tellg());
      const std::uint64_t file_bytes = std::filesystem::file_size(path);
      CheckDeclaredSizeFits(declared, kind, file_bytes > body_start ? file_bytes - body_start : 0, path);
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
  // PCL reports most of what it finds wrong on stderr and returns a code, but some malformed headers make it throw
  // what it is not documented to (std::out_of_range from a field list shorter than a COUNT line, found by
  // fuzz_pcd_reader): both become this reader's one error, naming the file.
  int read = -1;
  try {
    read = reader.read(path, stored);
  } catch (const std::exception& error) {
    throw std::runtime_error(path + ": not a PCD file PCL can read (" + error.what() + ")");
  }
  if (read < 0) {
    throw std::runtime_error(path + ": not a PCD file PCL can read (bad header, or fewer points than it declares)");
  }
  const pcl::PCLPointField* x = Find(stored, "x");
  const pcl::PCLPointField* y = Find(stored, "y");
  const pcl::PCLPointField* z = Find(stored, "z");
  if (!x || !y || !z) throw std::runtime_error(path + ": the FIELDS lack x, y or z");
  const pcl::PCLPointField* intensity = Find(stored, "intensity");

  for (const pcl::PCLPointField* field : {x, y, z, intensity}) {
    if (field == nullptr) continue;
    const std::size_t bytes = pcl::getFieldSize(field->datatype);
    if (bytes == 0 || field->offset + std::uint64_t{bytes} > stored.point_step) {
      throw std::runtime_error(path + ": field '" + field->name + "' lies outside the point's " +
                               std::to_string(stored.point_step) + " bytes");
    }
  }
  // width × height comes from the header; it is compared with the bytes read by division, which cannot overflow.
  const std::uint64_t count = std::uint64_t{stored.width} * stored.height;
  if (count > stored.data.size() / stored.point_step) {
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
