// STL, ascii (one or more named solids) and binary (80-byte header, a count, 50 bytes per triangle).
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/mesh_io/mesh_file.hpp"

namespace vantage::sim {
namespace {

std::uint32_t SwapBytes(std::uint32_t value) {
  return (value >> 24) | ((value >> 8) & 0xFF00u) | ((value << 8) & 0xFF0000u) | (value << 24);
}

NamedMesh ReadBinaryStl(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[84];
  if (!in.read(reinterpret_cast<char*>(header), 84)) throw MeshFileError(path + ": shorter than a binary STL header");
  std::uint32_t count;
  std::memcpy(&count, header + 80, 4);
  if constexpr (std::endian::native == std::endian::big) count = SwapBytes(count);
  if (size != 84 + 50ull * count) {
    throw MeshFileError(path + ": binary STL of " + std::to_string(size) + " bytes cannot hold the " +
                        std::to_string(count) + " triangles its header announces (" +
                        std::to_string(84 + 50ull * count) + " bytes)");
  }
  NamedMesh result;
  result.mesh.vertices.reserve(3ull * count);
  unsigned char record[50];
  for (std::uint32_t t = 0; t < count; ++t) {
    if (!in.read(reinterpret_cast<char*>(record), 50)) {
      throw MeshFileError(path + ": triangle " + std::to_string(t) + ": file ends early");
    }
    const auto base = static_cast<std::uint32_t>(result.mesh.vertices.size());
    for (int v = 0; v < 3; ++v) {
      float xyz[3];
      std::memcpy(xyz, record + 12 + 12 * v, 12);  // after the facet normal
      if constexpr (std::endian::native == std::endian::big) {
        for (float& value : xyz) value = std::bit_cast<float>(SwapBytes(std::bit_cast<std::uint32_t>(value)));
      }
      for (float value : xyz) {
        if (!std::isfinite(value))
          throw MeshFileError(path + ": triangle " + std::to_string(t) + ": not a finite coordinate");
      }
      result.mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    result.mesh.triangles.push_back({base, base + 1, base + 2});
    result.mesh.classes.push_back(SurfaceClass::kWall);
    result.labels.push_back({});
  }
  return result;
}

NamedMesh ReadAsciiStl(const std::string& path) {
  std::ifstream in(path);
  NamedMesh result;
  std::map<std::string, int> name_index;
  TriangleLabels current;
  std::string line;
  long line_number = 0;
  int loop_vertices = -1;  // -1 outside a loop
  bool in_solid = false;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream tokens(line);
    std::string keyword;
    if (!(tokens >> keyword)) continue;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (keyword == "solid") {
      if (in_solid) throw MeshFileError(where + "'solid' inside a solid");
      in_solid = true;
      std::string name;
      std::getline(tokens >> std::ws, name);
      if (!name.empty() && name.back() == '\r') name.pop_back();
      current.group = -1;
      if (!name.empty()) {
        const auto [it, inserted] = name_index.emplace(name, static_cast<int>(result.names.size()));
        if (inserted) result.names.push_back(name);
        current.group = it->second;
      }
    } else if (keyword == "endsolid") {
      in_solid = false;
    } else if (keyword == "facet" || keyword == "endfacet") {
      if (!in_solid) throw MeshFileError(where + "'" + keyword + "' outside a solid");
    } else if (keyword == "outer") {
      if (!in_solid) throw MeshFileError(where + "'outer loop' outside a solid");
      loop_vertices = 0;
    } else if (keyword == "vertex") {
      if (loop_vertices < 0) throw MeshFileError(where + "'vertex' outside a loop");
      Eigen::Vector3d vertex;
      if (!(tokens >> vertex.x() >> vertex.y() >> vertex.z()))
        throw MeshFileError(where + "a vertex needs three numbers");
      result.mesh.vertices.push_back(vertex);
      ++loop_vertices;
    } else if (keyword == "endloop") {
      if (loop_vertices != 3) {
        throw MeshFileError(where + "a facet has " + std::to_string(loop_vertices) + " vertices, not 3");
      }
      const auto base = static_cast<std::uint32_t>(result.mesh.vertices.size() - 3);
      result.mesh.triangles.push_back({base, base + 1, base + 2});
      result.mesh.classes.push_back(SurfaceClass::kWall);
      result.labels.push_back(current);
      loop_vertices = -1;
    } else {
      throw MeshFileError(where + "unexpected '" + keyword + "'");
    }
  }
  if (loop_vertices >= 0) throw MeshFileError(path + ":" + std::to_string(line_number) + ": file ends inside a facet");
  return result;
}

}  // namespace

NamedMesh ReadStl(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw MeshFileError(path + ": cannot open");
  // Binary files may start with "solid" too; one whose size fits its triangle count is binary.
  std::ifstream in(path, std::ios::binary);
  char start[84] = {};
  in.read(start, 84);
  bool binary = std::strncmp(start, "solid", 5) != 0;
  if (!binary && in.gcount() == 84) {
    std::uint32_t count;
    std::memcpy(&count, start + 80, 4);
    binary = size == 84 + 50ull * count;
  }
  NamedMesh result = binary ? ReadBinaryStl(path, size) : ReadAsciiStl(path);
  if (result.mesh.triangles.empty()) throw MeshFileError(path + ": no faces");
  return result;
}

}  // namespace vantage::sim
