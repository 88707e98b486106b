#include "vantage/registration/ply_io.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vantage::registration {
namespace {

struct Property {
  std::string name;
  std::string type;
  std::size_t offset = 0;
  std::size_t size = 0;
};

std::size_t SizeOf(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  throw std::runtime_error("PLY: unsupported property type " + type);
}

double Decode(const char* bytes, const std::string& type) {
  // Little-endian hosts only (the PLY formats Vantage meets are little-endian too).
  if (type == "float" || type == "float32") {
    float v;
    std::memcpy(&v, bytes, 4);
    return v;
  }
  if (type == "double" || type == "float64") {
    double v;
    std::memcpy(&v, bytes, 8);
    return v;
  }
  if (type == "uchar" || type == "uint8") return static_cast<unsigned char>(bytes[0]);
  if (type == "ushort" || type == "uint16") {
    std::uint16_t v;
    std::memcpy(&v, bytes, 2);
    return v;
  }
  if (type == "int" || type == "int32") {
    std::int32_t v;
    std::memcpy(&v, bytes, 4);
    return v;
  }
  if (type == "uint" || type == "uint32") {
    std::uint32_t v;
    std::memcpy(&v, bytes, 4);
    return v;
  }
  throw std::runtime_error("PLY: cannot decode property type " + type);
}

}  // namespace

PointCloud ReadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("PLY: cannot open " + path);
  std::string line;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) throw std::runtime_error("PLY: not a PLY file: " + path);
  std::string format;
  std::size_t vertex_count = 0;
  std::vector<Property> properties;
  bool in_vertex = false;
  std::size_t stride = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      std::string name;
      words >> name;
      in_vertex = name == "vertex";
      if (in_vertex) words >> vertex_count;
    } else if (keyword == "property" && in_vertex) {
      Property property;
      words >> property.type;
      if (property.type == "list") throw std::runtime_error("PLY: list properties on vertices are not supported");
      words >> property.name;
      property.size = SizeOf(property.type);
      property.offset = stride;
      stride += property.size;
      properties.push_back(property);
    } else if (keyword == "end_header") {
      break;
    }
  }
  const auto find = [&](const std::string& name) -> const Property* {
    for (const Property& property : properties) {
      if (property.name == name) return &property;
    }
    return nullptr;
  };
  const Property* x = find("x");
  const Property* y = find("y");
  const Property* z = find("z");
  const Property* intensity = find("intensity") ? find("intensity") : find("scalar_intensity");
  if (!x || !y || !z) throw std::runtime_error("PLY: vertices lack x y z in " + path);

  PointCloud cloud;
  cloud.points.reserve(vertex_count);
  if (format == "binary_little_endian") {
    std::vector<char> record(stride);
    for (std::size_t i = 0; i < vertex_count; ++i) {
      if (!in.read(record.data(), static_cast<std::streamsize>(stride))) throw std::runtime_error("PLY: truncated");
      cloud.points.emplace_back(Decode(&record[x->offset], x->type), Decode(&record[y->offset], y->type),
                                Decode(&record[z->offset], z->type));
      if (intensity)
        cloud.intensities.push_back(static_cast<float>(Decode(&record[intensity->offset], intensity->type)));
    }
  } else if (format == "ascii") {
    std::vector<double> values(properties.size());
    for (std::size_t i = 0; i < vertex_count; ++i) {
      for (double& value : values) {
        if (!(in >> value)) throw std::runtime_error("PLY: truncated");
      }
      const auto at = [&](const Property* p) { return values[static_cast<std::size_t>(p - properties.data())]; };
      cloud.points.emplace_back(at(x), at(y), at(z));
      if (intensity) cloud.intensities.push_back(static_cast<float>(at(intensity)));
    }
  } else {
    throw std::runtime_error("PLY: unsupported format " + format);
  }
  return cloud;
}

}  // namespace vantage::registration
