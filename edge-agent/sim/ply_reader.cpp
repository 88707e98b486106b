// Stanford PLY, ascii and binary: the vertex positions and the face index lists, everything else skipped.
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/mesh_file.hpp"

namespace vantage::sim {
namespace {

enum class Format { kAscii, kLittle, kBig };

struct Property {
  std::string name;
  std::string type;        // of the value, or of a list's items
  std::string count_type;  // empty unless a list
};

struct Element {
  std::string name;
  long count = 0;
  std::vector<Property> properties;
};

int TypeSize(const std::string& type, const std::string& where) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  throw MeshFileError(where + "unknown property type '" + type + "'");
}

// One binary value of a PLY type as a double.
double Decode(const unsigned char* bytes, const std::string& type, bool swap) {
  unsigned char b[8];
  const int size = TypeSize(type, "");
  for (int i = 0; i < size; ++i) b[i] = swap ? bytes[size - 1 - i] : bytes[i];
  auto as = [&b]<typename T>(T) {
    T value;
    std::memcpy(&value, b, sizeof(T));
    return static_cast<double>(value);
  };
  if (type == "char" || type == "int8") return as(std::int8_t{});
  if (type == "uchar" || type == "uint8") return as(std::uint8_t{});
  if (type == "short" || type == "int16") return as(std::int16_t{});
  if (type == "ushort" || type == "uint16") return as(std::uint16_t{});
  if (type == "int" || type == "int32") return as(std::int32_t{});
  if (type == "uint" || type == "uint32") return as(std::uint32_t{});
  if (type == "float" || type == "float32") return as(float{});
  return as(double{});
}

// Reads the values of one element instance, lists flattened, into `values` (list counts included before items).
class ValueSource {
 public:
  ValueSource(std::ifstream& in, Format format, const std::string& path) : in_(in), format_(format), path_(path) {}

  void ReadInstance(const Element& element, long index, std::vector<double>& values, std::vector<int>& list_offsets) {
    values.clear();
    list_offsets.clear();
    const std::string where = path_ + ": element " + element.name + " " + std::to_string(index) + ": ";
    if (format_ == Format::kAscii) {
      std::string line;
      do {
        if (!std::getline(in_, line)) throw MeshFileError(where + "file ends early");
        ++line_;
      } while (line.find_first_not_of(" \t\r") == std::string::npos);
      std::istringstream tokens(line);
      const std::string at_line =
          path_ + ":" + std::to_string(line_) + ": element " + element.name + " " + std::to_string(index) + ": ";
      auto next = [&]() {
        double value;
        if (!(tokens >> value)) throw MeshFileError(at_line + "missing or bad value");
        return value;
      };
      ReadProperties(element, values, list_offsets, next);
      return;
    }
    auto next_of = [&](const std::string& type) {
      unsigned char bytes[8];
      const int size = TypeSize(type, where);
      if (!in_.read(reinterpret_cast<char*>(bytes), size)) throw MeshFileError(where + "file ends early");
      const bool swap = (format_ == Format::kBig) != (std::endian::native == std::endian::big);
      return Decode(bytes, type, swap);
    };
    for (const Property& property : element.properties) {
      if (property.count_type.empty()) {
        values.push_back(next_of(property.type));
        continue;
      }
      const double count = next_of(property.count_type);
      if (count < 0 || count > 1e6) throw MeshFileError(where + "bad list length " + std::to_string(count));
      list_offsets.push_back(static_cast<int>(values.size()));
      values.push_back(count);
      for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(next_of(property.type));
    }
  }

  long line() const { return line_; }
  void set_line(long line) { line_ = line; }

 private:
  template <typename Next>
  void ReadProperties(const Element& element, std::vector<double>& values, std::vector<int>& list_offsets, Next next) {
    for (const Property& property : element.properties) {
      if (property.count_type.empty()) {
        values.push_back(next());
        continue;
      }
      const double count = next();
      list_offsets.push_back(static_cast<int>(values.size()));
      values.push_back(count);
      for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(next());
    }
  }

  std::ifstream& in_;
  Format format_;
  std::string path_;
  long line_ = 0;
};

}  // namespace

NamedMesh ReadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshFileError(path + ": cannot open");
  std::string line;
  long line_number = 0;
  auto header_line = [&]() {
    if (!std::getline(in, line)) throw MeshFileError(path + ": header ends early (no end_header)");
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return path + ":" + std::to_string(line_number) + ": ";
  };
  header_line();
  if (line != "ply") throw MeshFileError(path + ":1: not a PLY file (first line must be 'ply')");
  Format format = Format::kAscii;
  std::vector<Element> elements;
  for (;;) {
    const std::string where = header_line();
    std::istringstream tokens(line);
    std::string keyword;
    tokens >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      std::string name;
      tokens >> name;
      if (name == "ascii")
        format = Format::kAscii;
      else if (name == "binary_little_endian")
        format = Format::kLittle;
      else if (name == "binary_big_endian")
        format = Format::kBig;
      else
        throw MeshFileError(where + "unknown format '" + name + "'");
    } else if (keyword == "element") {
      Element element;
      if (!(tokens >> element.name >> element.count) || element.count < 0) {
        throw MeshFileError(where + "an element needs a name and a count");
      }
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty()) throw MeshFileError(where + "a property before any element");
      Property property;
      std::string type;
      tokens >> type;
      if (type == "list") {
        tokens >> property.count_type >> property.type;
        TypeSize(property.count_type, where);
      } else {
        property.type = type;
      }
      TypeSize(property.type, where);
      if (!(tokens >> property.name)) throw MeshFileError(where + "a property needs a name");
      elements.back().properties.push_back(property);
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      throw MeshFileError(where + "unknown header line '" + line + "'");
    }
  }

  NamedMesh result;
  ValueSource source(in, format, path);
  source.set_line(line_number);
  std::vector<double> values;
  std::vector<int> list_offsets;
  for (const Element& element : elements) {
    auto index_of = [&](const std::string& name) {
      for (std::size_t i = 0; i < element.properties.size(); ++i) {
        if (element.properties[i].name == name) return static_cast<int>(i);
      }
      return -1;
    };
    if (element.name == "vertex") {
      const int x = index_of("x"), y = index_of("y"), z = index_of("z");
      if (x < 0 || y < 0 || z < 0) throw MeshFileError(path + ": element vertex has no x, y and z properties");
      for (const Property& property : element.properties) {
        if (!property.count_type.empty()) throw MeshFileError(path + ": element vertex: list properties not supported");
      }
      for (long i = 0; i < element.count; ++i) {
        source.ReadInstance(element, i, values, list_offsets);
        result.mesh.vertices.emplace_back(values[x], values[y], values[z]);
      }
    } else if (element.name == "face") {
      int list = index_of("vertex_indices");
      if (list < 0) list = index_of("vertex_index");
      if (list < 0 || element.properties[list].count_type.empty()) {
        throw MeshFileError(path + ": element face has no vertex_indices list");
      }
      // The list's position among the instance's lists.
      int list_rank = 0;
      for (int p = 0; p < list; ++p) list_rank += element.properties[p].count_type.empty() ? 0 : 1;
      for (long i = 0; i < element.count; ++i) {
        source.ReadInstance(element, i, values, list_offsets);
        const int offset = list_offsets[list_rank];
        const int count = static_cast<int>(values[offset]);
        const std::string where = (format == Format::kAscii ? path + ":" + std::to_string(source.line()) : path) +
                                  ": element face " + std::to_string(i) + ": ";
        if (count < 3) throw MeshFileError(where + "a face needs at least three vertices");
        std::vector<std::uint32_t> polygon;
        for (int k = 0; k < count; ++k) {
          const double index = values[offset + 1 + k];
          if (index < 0 || index >= static_cast<double>(result.mesh.vertices.size()) || index != std::floor(index)) {
            throw MeshFileError(where + "vertex index " + std::to_string(static_cast<long>(index)) + " out of range (" +
                                std::to_string(result.mesh.vertices.size()) + " vertices)");
          }
          polygon.push_back(static_cast<std::uint32_t>(index));
        }
        for (int k = 1; k + 1 < count; ++k) {
          result.mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
          result.mesh.classes.push_back(SurfaceClass::kWall);
          result.labels.push_back({});
        }
      }
    } else {
      for (long i = 0; i < element.count; ++i) source.ReadInstance(element, i, values, list_offsets);
    }
  }
  if (result.mesh.triangles.empty()) throw MeshFileError(path + ": no faces");
  return result;
}

}  // namespace vantage::sim
