#include "sim/mesh_io/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "vantage/geometry/file_names.hpp"

namespace vantage::sim {

bool IsMeshFilePath(const std::string& path) {
  const std::string extension = LowerCaseExtension(path);
  return extension == ".obj" || extension == ".ply" || extension == ".stl" || IsAssimpFormat(extension);
}

NamedMesh ReadMeshFile(const std::string& path) {
  const std::string extension = LowerCaseExtension(path);
  if (extension == ".obj") return ReadObj(path);
  if (extension == ".ply") return ReadPly(path);
  if (extension == ".stl") return ReadStl(path);
  if (IsAssimpFormat(extension)) {
    if (!std::filesystem::exists(path)) throw MeshFileError(path + ": cannot open");
    return ReadWithAssimp(path);
  }
  throw MeshFileError(path + ": unknown mesh format '" + extension +
                      "' (known: .obj, .ply, .stl and Assimp's formats)");
}

void WriteObj(const std::string& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  if (!out) throw MeshFileError(path + ": cannot write");
  out.precision(17);
  for (const Eigen::Vector3d& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (int c = 0; c < kSurfaceClassCount; ++c) {
    const auto surface_class = static_cast<SurfaceClass>(c);
    bool any = false;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      if (mesh.classes[t] != surface_class) continue;
      if (!any) out << "g " << SurfaceClassName(surface_class) << '\n';
      any = true;
      const auto& tri = mesh.triangles[t];
      out << "f " << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1 << '\n';
    }
  }
  if (!out) throw MeshFileError(path + ": write failed");
}

}  // namespace vantage::sim
