// Triangle meshes from files (STL, OBJ, DAE... through assimp).
#pragma once

#include <bcse/types.hpp>

#include <string>
#include <vector>

namespace bcse::robot::detail {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/// Loads all meshes of a file into one, vertices scaled per axis. Throws
/// std::runtime_error naming the file when it cannot be read.
TriangleMesh load_mesh(const std::string& path, const Vec3& scale);

}  // namespace bcse::robot::detail
