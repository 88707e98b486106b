// Every mesh format Assimp reads beyond the three the project reads itself (IFC, the BIM exchange format, glTF,
// COLLADA, FBX, 3DS...): the scene's nodes become groups, its materials materials, for the same classification.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <map>

#include "sim/mesh_io/mesh_file.hpp"

namespace vantage::sim {
namespace {

class SceneFlattener {
 public:
  SceneFlattener(const aiScene& scene, NamedMesh& result) : scene_(scene), result_(result) {}

  // Depth first, in the file's order, each mesh in its node's world transform.
  void Add(const aiNode& node, const aiMatrix4x4& parent_transform) {
    const aiMatrix4x4 transform = parent_transform * node.mTransformation;
    const int group = node.mName.length > 0 ? Intern(node.mName.C_Str()) : -1;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) AddMesh(*scene_.mMeshes[node.mMeshes[m]], transform, group);
    for (unsigned c = 0; c < node.mNumChildren; ++c) Add(*node.mChildren[c], transform);
  }

 private:
  void AddMesh(const aiMesh& mesh, const aiMatrix4x4& transform, int group) {
    TriangleLabels labels{group, -1};
    if (mesh.mMaterialIndex < scene_.mNumMaterials) {
      const aiString name = scene_.mMaterials[mesh.mMaterialIndex]->GetName();
      if (name.length > 0) labels.material = Intern(name.C_Str());
    }
    const auto first = static_cast<std::uint32_t>(result_.mesh.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D vertex = transform * mesh.mVertices[v];
      result_.mesh.vertices.emplace_back(vertex.x, vertex.y, vertex.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines: no surface
      result_.mesh.triangles.push_back({first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
      result_.mesh.classes.push_back(SurfaceClass::kWall);
      result_.labels.push_back(labels);
    }
  }

  int Intern(const std::string& name) {
    const auto [it, inserted] = index_.emplace(name, static_cast<int>(result_.names.size()));
    if (inserted) result_.names.push_back(name);
    return it->second;
  }

  const aiScene& scene_;
  NamedMesh& result_;
  std::map<std::string, int> index_;
};

}  // namespace

bool IsAssimpFormat(const std::string& lower_case_extension) {
  return !lower_case_extension.empty() && Assimp::Importer().IsExtensionSupported(lower_case_extension);
}

NamedMesh ReadWithAssimp(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw MeshFileError(path + ": " + importer.GetErrorString());
  }
  NamedMesh result;
  SceneFlattener(*scene, result).Add(*scene->mRootNode, aiMatrix4x4());
  if (result.mesh.triangles.empty()) throw MeshFileError(path + ": no faces");
  return result;
}

}  // namespace vantage::sim
