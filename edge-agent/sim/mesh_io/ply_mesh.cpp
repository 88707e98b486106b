// PLY meshes through the project's one PLY reader; this file only turns its faces into classified triangles.
#include <stdexcept>

#include "sim/mesh_io/mesh_file.hpp"
#include "vantage/wire/ply.hpp"

namespace vantage::sim {

NamedMesh ReadPly(const std::string& path) {
  PlyData data;
  try {
    data = ReadPlyData(path);
  } catch (const std::runtime_error& error) {
    throw MeshFileError(error.what());  // already names the file and the header line or element
  }
  NamedMesh result;
  result.mesh.vertices = std::move(data.vertices.points);
  for (std::size_t f = 0; f < data.faces.size(); ++f) {
    const std::vector<std::uint32_t>& polygon = data.faces[f];
    if (polygon.size() < 3) {
      throw MeshFileError(path + ": element 'face' " + std::to_string(f) + ": a face needs at least three vertices");
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      result.mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
      result.mesh.classes.push_back(SurfaceClass::kWall);
      result.labels.push_back({});
    }
  }
  if (result.mesh.triangles.empty()) throw MeshFileError(path + ": no faces");
  return result;
}

}  // namespace vantage::sim
