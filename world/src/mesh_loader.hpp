// Triangle meshes from OBJ, STL and PLY files (assimp).
#pragma once

#include <bcse/world/geometry.hpp>

#include <cstddef>
#include <filesystem>
#include <memory>

namespace bcse::world::detail {

/// Triangles one mesh file may hold.
constexpr std::size_t kMaxMeshTriangles = 2000000;

/// Loads every mesh of the file, triangulated, vertices scaled per axis. Throws std::runtime_error.
std::shared_ptr<TriangleMesh> load_mesh_file(const std::filesystem::path& path, const Vec3& scale);

}  // namespace bcse::world::detail
