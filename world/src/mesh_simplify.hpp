// Bounded triangle meshes for physics and collision: Bullet's BVH build, convex
// hulls and contact queries grow with the triangle count, the renderer (Embree)
// copes with the full mesh.
#pragma once

#include <bcse/world/geometry.hpp>

#include <cstddef>

namespace bcse::world::detail {

/// Triangles a mesh keeps for physics and collision (docs/scenes.md).
constexpr std::size_t kMaxCollisionTriangles = 20000;

/// Vertex clustering on a uniform grid: vertices in one cell merge into their
/// mean, triangles that collapse or repeat are dropped. The cell starts at a
/// size the triangle budget suggests and grows until the result fits, so the
/// work is linear in the mesh per attempt. Every vertex moves by at most one
/// cell diagonal (the returned `cell`), and the means stay inside the convex
/// hull of the original. A mesh within the budget is returned unchanged; one that
/// collapses (a sheet, a budget under 12) becomes the 12 triangles of its bounds' box.
struct Simplified {
  TriangleMesh mesh;
  double cell = 0;  ///< grid cell edge used, metres; 0 when unchanged
};
Simplified cluster_vertices(const TriangleMesh& mesh, std::size_t max_triangles);

}  // namespace bcse::world::detail
