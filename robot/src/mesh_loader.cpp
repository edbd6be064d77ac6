#include "mesh_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <stdexcept>

namespace bcse::robot::detail {

TriangleMesh load_mesh(const std::string& path, const Vec3& scale) {
  Assimp::Importer importer;
  // Node transforms are ignored on purpose: URDF meshes are in their file frame.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) {
    throw std::runtime_error("cannot read mesh '" + path + "': " + importer.GetErrorString());
  }
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      out.vertices.emplace_back(v.x * scale.x(), v.y * scale.y(), v.z * scale.z());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no volume
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  if (out.vertices.empty()) throw std::runtime_error("mesh '" + path + "' has no vertices");
  return out;
}

}  // namespace bcse::robot::detail
