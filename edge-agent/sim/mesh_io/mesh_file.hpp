#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/mesh_io/mesh.hpp"

namespace vantage::sim {

// What a file says about each triangle, for classifying it: the OBJ group or object and material, the STL solid.
struct TriangleLabels {
  int group = -1;  // index into NamedMesh::names, -1 when none
  int material = -1;
};

// A triangle mesh as read from a file, before classification (classes are all kWall here).
struct NamedMesh {
  TriangleMesh mesh;
  std::vector<std::string> names;
  std::vector<TriangleLabels> labels;  // per triangle
};

// A file that cannot be read as a mesh; the message names the file and the line (text) or element (binary).
class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads OBJ (v, f with any index form, negative indices, g/o/usemtl), PLY (ascii, binary little and big endian;
// vertex x y z and a face index list, other elements and properties skipped) and STL (ascii with one or more named
// solids, binary) itself, and every other format Assimp knows (IFC, glTF, COLLADA, FBX, ...) through Assimp. The format
// comes from the extension, case-insensitive. Polygons are fanned into triangles.
NamedMesh ReadMeshFile(const std::string& path);

// The project's own readers keep the file's vertex indices and triangle order, which per-triangle data (classes,
// temperatures) and the figures of the mesh worlds depend on, and name the line or element of a broken file.
NamedMesh ReadObj(const std::string& path);
NamedMesh ReadPly(const std::string& path);
NamedMesh ReadStl(const std::string& path);
// Through Assimp: the nodes of the scene become the groups, its materials the materials.
NamedMesh ReadWithAssimp(const std::string& path);
bool IsAssimpFormat(const std::string& lower_case_extension);

// Writes the mesh as OBJ with one group per class (named as SurfaceClassName spells it), so ReadMeshFile gives the
// classes back and other tools show them as layers.
void WriteObj(const std::string& path, const TriangleMesh& mesh);

// True when the path ends in an extension ReadMeshFile knows.
bool IsMeshFilePath(const std::string& path);

}  // namespace vantage::sim
