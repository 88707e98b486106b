#include "vantage/wire/ply.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace vantage {
namespace {

static_assert(std::endian::native == std::endian::little, "the PLY codec assumes a little-endian host");

enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct Property {
  std::string name;
  bool is_list = false;
  Type count_type = Type::kUint8;  // lists only
  Type type = Type::kFloat32;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
};

std::optional<Type> ParseType(const std::string& name) {
  if (name == "char" || name == "int8") return Type::kInt8;
  if (name == "uchar" || name == "uint8") return Type::kUint8;
  if (name == "short" || name == "int16") return Type::kInt16;
  if (name == "ushort" || name == "uint16") return Type::kUint16;
  if (name == "int" || name == "int32") return Type::kInt32;
  if (name == "uint" || name == "uint32") return Type::kUint32;
  if (name == "float" || name == "float32") return Type::kFloat32;
  if (name == "double" || name == "float64") return Type::kFloat64;
  return std::nullopt;
}

std::size_t SizeOf(Type type) {
  switch (type) {
    case Type::kInt8:
    case Type::kUint8:
      return 1;
    case Type::kInt16:
    case Type::kUint16:
      return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 0;
}

template <class T>
T Load(const char* bytes, bool swap) {
  char copy[sizeof(T)];
  std::memcpy(copy, bytes, sizeof(T));
  if (swap) std::reverse(copy, copy + sizeof(T));
  T value;
  std::memcpy(&value, copy, sizeof(T));
  return value;
}

double Decode(const char* bytes, Type type, bool swap) {
  switch (type) {
    case Type::kInt8:
      return static_cast<signed char>(bytes[0]);
    case Type::kUint8:
      return static_cast<unsigned char>(bytes[0]);
    case Type::kInt16:
      return Load<std::int16_t>(bytes, swap);
    case Type::kUint16:
      return Load<std::uint16_t>(bytes, swap);
    case Type::kInt32:
      return Load<std::int32_t>(bytes, swap);
    case Type::kUint32:
      return Load<std::uint32_t>(bytes, swap);
    case Type::kFloat32:
      return Load<float>(bytes, swap);
    case Type::kFloat64:
      return Load<double>(bytes, swap);
  }
  return 0.0;
}

Header ReadHeader(std::istream& in, const std::string& path) {
  std::string line;
  int line_number = 1;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "ply") throw std::runtime_error(path + ": not a PLY file (first line is not 'ply')");
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": header line " + std::to_string(line_number) + ": " + what);
  };
  Header header;
  bool has_format = false;
  while (true) {
    if (!std::getline(in, line)) fail("the header ends without end_header");
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
    if (keyword == "format") {
      std::string format, version;
      words >> format >> version;
      if (format == "ascii") {
        header.format = Format::kAscii;
      } else if (format == "binary_little_endian") {
        header.format = Format::kBinaryLittleEndian;
      } else if (format == "binary_big_endian") {
        header.format = Format::kBinaryBigEndian;
      } else {
        fail("unknown format '" + format + "'");
      }
      has_format = true;
    } else if (keyword == "element") {
      Element element;
      if (!(words >> element.name >> element.count)) fail("an element needs a name and a count");
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("a property before any element");
      Property property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        const auto count = ParseType(count_type), item = ParseType(item_type);
        if (!count || !item) fail("unknown list types '" + count_type + " " + item_type + "'");
        property.is_list = true;
        property.count_type = *count;
        property.type = *item;
      } else {
        const auto parsed = ParseType(type);
        if (!parsed) fail("unknown property type '" + type + "'");
        property.type = *parsed;
      }
      if (!(words >> property.name)) fail("a property without a name");
      header.elements.back().properties.push_back(property);
    } else {
      fail("unknown keyword '" + keyword + "'");
    }
  }
  if (!has_format) throw std::runtime_error(path + ": the header has no format line");
  return header;
}

// Reads one element's records; `on_record` gets the record's scalar values (list items appended in order, after
// their count) with the start index of every property.
class RecordReader {
 public:
  RecordReader(std::istream& in, Format format, const std::string& path) : in_(in), format_(format), path_(path) {}

  void ReadAll(const Element& element,
               const std::function<void(const std::vector<double>&, const std::vector<std::size_t>&)>& on_record) {
    std::vector<double> values;
    std::vector<std::size_t> starts(element.properties.size());
    for (std::size_t r = 0; r < element.count; ++r) {
      values.clear();
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        starts[p] = values.size();
        if (!property.is_list) {
          values.push_back(Next(property.type, element, r));
          continue;
        }
        const double count = Next(property.count_type, element, r);
        // Written so that NaN fails too: a float count type is legal PLY, and casting NaN to an integer is undefined.
        if (!(count >= 0 && count <= 1e6 && count == std::floor(count))) {
          Fail(element, r, "a list of " + std::to_string(count) + " items");
        }
        values.push_back(count);
        for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i)
          values.push_back(Next(property.type, element, r));
      }
      on_record(values, starts);
    }
  }

 private:
  [[noreturn]] void Fail(const Element& element, std::size_t record, const std::string& what) const {
    throw std::runtime_error(path_ + ": element '" + element.name + "' " + std::to_string(record) + " of " +
                             std::to_string(element.count) + ": " + what);
  }

  double Next(Type type, const Element& element, std::size_t record) {
    if (format_ == Format::kAscii) {
      double value;
      if (!(in_ >> value)) Fail(element, record, in_.eof() ? "the file is truncated" : "a value is not a number");
      return value;
    }
    char bytes[8];
    if (!in_.read(bytes, static_cast<std::streamsize>(SizeOf(type)))) Fail(element, record, "the file is truncated");
    return Decode(bytes, type, format_ == Format::kBinaryBigEndian);
  }

  std::istream& in_;
  Format format_;
  const std::string& path_;
};

// The fewest bytes one record of `element` can take: its scalars' sizes in binary (a list at least its count), and in
// ascii a digit and a separator per value.
std::size_t MinimumRecordBytes(const Element& element, Format format) {
  std::size_t bytes = 0;
  for (const Property& property : element.properties) {
    if (format == Format::kAscii) {
      bytes += 2;
    } else {
      bytes += SizeOf(property.is_list ? property.count_type : property.type);
    }
  }
  return bytes;
}

// A header may declare any count; before anything is allocated for it, every element's records must fit in the bytes
// that follow the header.
void CheckCountsFitTheFile(const Header& header, std::uintmax_t body_bytes, const std::string& path) {
  // In ascii the file's last value needs no separator after it.
  const std::uintmax_t available = header.format == Format::kAscii ? body_bytes + 1 : body_bytes;
  std::uintmax_t needed = 0;
  for (const Element& element : header.elements) {
    const std::size_t record_bytes = MinimumRecordBytes(element, header.format);
    if (record_bytes == 0) {
      if (element.count > 0 && element.name == "vertex") {
        throw std::runtime_error(path + ": element 'vertex' has no properties");
      }
      continue;
    }
    const std::uintmax_t room = available - needed;
    if (element.count > room / record_bytes) {
      throw std::runtime_error(path + ": element '" + element.name + "' declares " + std::to_string(element.count) +
                               " records, more than the " + std::to_string(body_bytes) +
                               " bytes after the header can hold (the file is truncated or the header is wrong)");
    }
    needed += element.count * record_bytes;
  }
}

// Binary elements without lists have a fixed stride, so they are read in one block (the common case of big clouds).
bool ReadFixedBlock(std::istream& in, const Header& header, const Element& element, const std::string& path,
                    const std::function<void(const std::vector<double>&, const std::vector<std::size_t>&)>& on_record) {
  if (header.format == Format::kAscii) return false;
  std::size_t stride = 0;
  for (const Property& property : element.properties) {
    if (property.is_list) return false;
    stride += SizeOf(property.type);
  }
  std::vector<char> block(stride * element.count);
  in.read(block.data(), static_cast<std::streamsize>(block.size()));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got != block.size()) {
    throw std::runtime_error(path + ": element '" + element.name + "' " +
                             std::to_string(got / std::max<std::size_t>(stride, 1)) + " of " +
                             std::to_string(element.count) + ": the file is truncated");
  }
  std::vector<double> values(element.properties.size());
  std::vector<std::size_t> starts(element.properties.size());
  for (std::size_t p = 0; p < starts.size(); ++p) starts[p] = p;
  const bool swap = header.format == Format::kBinaryBigEndian;
  for (std::size_t r = 0; r < element.count; ++r) {
    const char* record = block.data() + r * stride;
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      values[p] = Decode(record, element.properties[p].type, swap);
      record += SizeOf(element.properties[p].type);
    }
    on_record(values, starts);
  }
  return true;
}

std::optional<std::size_t> IndexOf(const Element& element, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      if (element.properties[p].name == name) return p;
    }
  }
  return std::nullopt;
}

}  // namespace

PlyData ReadPlyData(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const Header header = ReadHeader(in, path);
  const auto body_start = static_cast<std::uintmax_t>(in.tellg());
  const std::uintmax_t file_bytes = std::filesystem::file_size(path);
  CheckCountsFitTheFile(header, file_bytes > body_start ? file_bytes - body_start : 0, path);
  PlyData data;
  bool has_vertices = false;
  RecordReader reader(in, header.format, path);
  for (const Element& element : header.elements) {
    using Record = std::function<void(const std::vector<double>&, const std::vector<std::size_t>&)>;
    Record on_record = [](const std::vector<double>&, const std::vector<std::size_t>&) {};
    if (element.name == "vertex") {
      has_vertices = true;
      const auto x = IndexOf(element, {"x"}), y = IndexOf(element, {"y"}), z = IndexOf(element, {"z"});
      if (!x || !y || !z) throw std::runtime_error(path + ": element 'vertex' lacks x, y or z");
      for (std::size_t p : {*x, *y, *z}) {
        if (element.properties[p].is_list) throw std::runtime_error(path + ": vertex x, y and z must be scalars");
      }
      auto intensity = IndexOf(element, {"intensity", "scalar_intensity"});
      if (intensity && element.properties[*intensity].is_list) intensity.reset();
      data.vertices.points.reserve(element.count);
      if (intensity) data.vertices.intensities.reserve(element.count);
      on_record = [&, x = *x, y = *y, z = *z, intensity](const std::vector<double>& values,
                                                         const std::vector<std::size_t>& starts) {
        data.vertices.points.emplace_back(values[starts[x]], values[starts[y]], values[starts[z]]);
        if (intensity) data.vertices.intensities.push_back(static_cast<float>(values[starts[*intensity]]));
      };
    } else if (element.name == "face") {
      const auto indices = IndexOf(element, {"vertex_indices", "vertex_index"});
      if (!indices || !element.properties[*indices].is_list) {
        throw std::runtime_error(path + ": element 'face' lacks a vertex_indices list");
      }
      data.faces.reserve(element.count);
      on_record = [&, indices = *indices](const std::vector<double>& values, const std::vector<std::size_t>& starts) {
        const std::size_t start = starts[indices];
        const auto count = static_cast<std::size_t>(values[start]);
        std::vector<std::uint32_t>& face = data.faces.emplace_back();
        for (std::size_t i = 0; i < count; ++i) {
          const double index = values[start + 1 + i];
          // Checked before the cast, which is undefined for a negative, huge or NaN value.
          if (!(index >= 0 && index < 4294967296.0 && index == std::floor(index))) {
            throw std::runtime_error(path + ": element 'face' " + std::to_string(data.faces.size() - 1) +
                                     ": vertex index " + std::to_string(index) + " is not a vertex number");
          }
          face.push_back(static_cast<std::uint32_t>(index));
        }
      };
    }
    if (!ReadFixedBlock(in, header, element, path, on_record)) reader.ReadAll(element, on_record);
  }
  if (!has_vertices) throw std::runtime_error(path + ": no vertex element");
  for (std::size_t f = 0; f < data.faces.size(); ++f) {
    for (std::uint32_t index : data.faces[f]) {
      if (index >= data.vertices.size()) {
        throw std::runtime_error(path + ": element 'face' " + std::to_string(f) + ": vertex index " +
                                 std::to_string(index) + " is out of range (" + std::to_string(data.vertices.size()) +
                                 " vertices)");
      }
    }
  }
  return data;
}

PointCloud ReadPly(const std::string& path) { return ReadPlyData(path).vertices; }

void WritePly(const std::string& path, const PointCloud& cloud, const std::string& comment) {
  const bool with_intensity = cloud.intensities.size() == cloud.size() && !cloud.empty();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "ply\nformat binary_little_endian 1.0\n";
  if (!comment.empty()) out << "comment " << comment << "\n";
  out << "element vertex " << cloud.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (with_intensity) out << "property float intensity\n";
  out << "end_header\n";
  const std::size_t width = with_intensity ? 4 : 3;
  std::vector<float> buffer;
  buffer.reserve(cloud.size() * width);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k) buffer.push_back(static_cast<float>(cloud.points[i][k]));
    if (with_intensity) buffer.push_back(cloud.intensities[i]);
  }
  out.write(reinterpret_cast<const char*>(buffer.data()), static_cast<std::streamsize>(buffer.size() * sizeof(float)));
  if (!out) throw std::runtime_error(path + ": short write");
}

}  // namespace vantage
