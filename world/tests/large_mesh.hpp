// A generated mesh of a given size: a UV sphere (a ball on the table), written as
// binary PLY. For the tests and benchmarks of large meshes.
#pragma once

#include <bcse/world/geometry.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

namespace bcse::world::test {

/// Closed UV sphere of `radius` with about 2 * stacks * slices triangles.
inline TriangleMesh uv_sphere(double radius, int stacks, int slices) {
  TriangleMesh m;
  m.vertices.emplace_back(0.f, 0.f, static_cast<float>(radius));
  for (int i = 1; i < stacks; ++i) {
    const double th = std::numbers::pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double ph = 2 * std::numbers::pi * j / slices;
      m.vertices.emplace_back(static_cast<float>(radius * std::sin(th) * std::cos(ph)),
                              static_cast<float>(radius * std::sin(th) * std::sin(ph)),
                              static_cast<float>(radius * std::cos(th)));
    }
  }
  m.vertices.emplace_back(0.f, 0.f, static_cast<float>(-radius));
  const int south = static_cast<int>(m.vertices.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) m.triangles.emplace_back(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      m.triangles.emplace_back(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      m.triangles.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (int j = 0; j < slices; ++j) m.triangles.emplace_back(south, ring(stacks - 1, j + 1), ring(stacks - 1, j));
  return m;
}

/// Binary little-endian PLY (x86) of the mesh.
inline void write_ply(const TriangleMesh& m, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << m.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) out.write(reinterpret_cast<const char*>(v.data()), 3 * sizeof(float));
  for (const auto& t : m.triangles) {
    const unsigned char three = 3;
    out.write(reinterpret_cast<const char*>(&three), 1);
    const std::int32_t idx[3] = {t.x(), t.y(), t.z()};
    out.write(reinterpret_cast<const char*>(idx), sizeof idx);
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

/// A scene folder holding `ball.ply` (about `triangles` triangles, radius 4 cm) and
/// `scene.yaml` with it as a movable object beside a box, an event moving it, and a query.
inline std::filesystem::path write_large_mesh_scene(const std::filesystem::path& dir, int triangles) {
  std::filesystem::create_directories(dir);
  const int stacks = static_cast<int>(std::sqrt(triangles / 4.0));
  write_ply(uv_sphere(0.04, stacks, 2 * stacks), dir / "ball.ply");
  std::ofstream y(dir / "scene.yaml");
  // The built-in scene's camera: a pose the arm reaches.
  y << "name: large_mesh\nseed: 3\n"
       "camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0.0, 0.0]}\n"
       "objects:\n"
       "  - {name: ball, type: mesh, file: ball.ply, position: [0.42, 0.06, 0.04]}\n"
       "  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.5, -0.12]}\n"
       "events:\n"
       "  - {action: move, object: ball, to: [0.36, -0.05]}\n"
       "queries:\n"
       "  - {id: q1, instruction: pick up the ball that was moved, target: ball, expect: visible}\n";
  return dir / "scene.yaml";
}

}  // namespace bcse::world::test
