#include "mesh_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace bcse::world::detail {

std::shared_ptr<TriangleMesh> load_mesh_file(const std::filesystem::path& path, const Vec3& scale) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                              aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode) throw std::runtime_error(importer.GetErrorString());
  // Bounded work downstream (rendering BVH, physics, collision): documented in docs/scenes.md.
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces > kMaxMeshTriangles) {
    throw std::runtime_error(std::to_string(faces) + " triangles, more than the limit of " +
                             std::to_string(kMaxMeshTriangles));
  }
  auto mesh = std::make_shared<TriangleMesh>();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(mesh->vertices.size());
    for (unsigned i = 0; i < am->mNumVertices; ++i) {
      const aiVector3D& v = am->mVertices[i];
      // NaN or inf would poison the bounds, the BVH and the vertex clustering.
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw std::runtime_error("vertex " + std::to_string(mesh->vertices.size()) + " is not finite");
      mesh->vertices.emplace_back(static_cast<float>(v.x * scale.x()), static_cast<float>(v.y * scale.y()),
                                  static_cast<float>(v.z * scale.z()));
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      mesh->triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                   base + static_cast<int>(face.mIndices[2]));
    }
  }
  if (mesh->triangles.empty()) throw std::runtime_error("no triangles in the file");
  return mesh;
}

}  // namespace bcse::world::detail
