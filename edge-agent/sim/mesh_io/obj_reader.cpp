// Wavefront OBJ: the subset building models use (vertices, polygonal faces, groups, objects, materials).
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/mesh_io/mesh_file.hpp"

namespace vantage::sim {
namespace {

std::string Where(const std::string& path, long line) { return path + ":" + std::to_string(line) + ": "; }

double ParseDouble(const std::string& token, const std::string& where) {
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    throw MeshFileError(where + "'" + token + "' is not a number");
  }
  return value;
}

}  // namespace

NamedMesh ReadObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MeshFileError(path + ": cannot open");
  NamedMesh result;
  std::map<std::string, int> name_index;
  auto intern = [&](const std::string& name) {
    const auto [it, inserted] = name_index.emplace(name, static_cast<int>(result.names.size()));
    if (inserted) result.names.push_back(name);
    return it->second;
  };
  TriangleLabels current;
  std::string line;
  long line_number = 0;
  std::vector<std::uint32_t> polygon;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream tokens(line);
    std::string keyword;
    if (!(tokens >> keyword) || keyword[0] == '#') continue;
    const std::string where = Where(path, line_number);
    if (keyword == "v") {
      Eigen::Vector3d vertex;
      for (int k = 0; k < 3; ++k) {
        std::string token;
        if (!(tokens >> token)) throw MeshFileError(where + "a vertex needs three coordinates");
        vertex[k] = ParseDouble(token, where);
      }
      result.mesh.vertices.push_back(vertex);
    } else if (keyword == "f") {
      polygon.clear();
      std::string token;
      while (tokens >> token) {
        // v, v/vt, v//vn or v/vt/vn: only the vertex index matters; negative counts back from the latest vertex.
        const std::string index_text = token.substr(0, token.find('/'));
        long index = 0;
        const auto [end, error] = std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
        if (error != std::errc() || end != index_text.data() + index_text.size() || index == 0) {
          throw MeshFileError(where + "'" + token + "' is not a vertex index");
        }
        const long count = static_cast<long>(result.mesh.vertices.size());
        const long resolved = index > 0 ? index - 1 : count + index;
        if (resolved < 0 || resolved >= count) {
          throw MeshFileError(where + "vertex index " + std::to_string(index) + " out of range (" +
                              std::to_string(count) + " vertices so far)");
        }
        polygon.push_back(static_cast<std::uint32_t>(resolved));
      }
      if (polygon.size() < 3) throw MeshFileError(where + "a face needs at least three vertices");
      for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
        result.mesh.triangles.push_back({polygon[0], polygon[i], polygon[i + 1]});
        result.mesh.classes.push_back(SurfaceClass::kWall);
        result.labels.push_back(current);
      }
    } else if (keyword == "g" || keyword == "o") {
      std::string name;
      std::getline(tokens >> std::ws, name);
      current.group = name.empty() ? -1 : intern(name);
    } else if (keyword == "usemtl") {
      std::string name;
      std::getline(tokens >> std::ws, name);
      current.material = name.empty() ? -1 : intern(name);
    }
    // vt, vn, s, mtllib, l, p and the rest say nothing about the surface.
  }
  if (result.mesh.triangles.empty()) throw MeshFileError(path + ": no faces");
  return result;
}

}  // namespace vantage::sim
