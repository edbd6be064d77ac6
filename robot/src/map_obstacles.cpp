#include "bcse/robot/map_obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace bcse::robot {

namespace {

// Marks the lattice cells whose centres lie inside the box.
void mark(const VoxelLattice& L, const OrientedBox3& b, std::vector<char>& flag) {
  const Vec3 half = 0.5 * b.extents;
  const Vec3 reach = b.rotation.cwiseAbs() * half;  // axis-aligned half size
  const Vec3 lo = (b.center - reach - L.origin) / L.voxel, hi = (b.center + reach - L.origin) / L.voxel;
  const int x0 = std::max(0, int(std::floor(lo.x()))), x1 = std::min(L.nx - 1, int(std::floor(hi.x())));
  const int y0 = std::max(0, int(std::floor(lo.y()))), y1 = std::min(L.ny - 1, int(std::floor(hi.y())));
  const int z0 = std::max(0, int(std::floor(lo.z()))), z1 = std::min(L.nz - 1, int(std::floor(hi.z())));
  for (int z = z0; z <= z1; ++z)
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (b.contains(L.center(x, y, z))) flag[std::size_t(L.index(x, y, z))] = 1;
}

}  // namespace

std::vector<char> resting_unknown(const VoxelGrid& grid, double overhang) {
  const VoxelLattice& L = grid.lattice;
  std::vector<char> rest(L.size(), 0);
  if (L.size() == 0 || grid.cells.size() != L.size()) return rest;
  // Up each column: below the first observed cell the support is the map's floor.
  for (int y = 0; y < L.ny; ++y)
    for (int x = 0; x < L.nx; ++x) {
      bool supported = true;
      for (int z = 0; z < L.nz; ++z) {
        const auto i = std::size_t(L.index(x, y, z));
        const Cell c = grid.cells[i];
        if (c == Cell::Free) supported = false;
        else if (c == Cell::Occupied) supported = true;
        else rest[i] = supported ? 1 : 0;
      }
    }
  // Sideways by the overhang, layer by layer (a separable square max filter),
  // into unknown cells only.
  const int r = overhang > 0 ? int(std::ceil(overhang / L.voxel - 1e-9)) : 0;
  if (r == 0) return rest;
  std::vector<char> row(std::size_t(std::max(L.nx, L.ny)));
  std::vector<char> grown = rest;
  for (int z = 0; z < L.nz; ++z) {
    for (int y = 0; y < L.ny; ++y) {  // along x
      for (int x = 0; x < L.nx; ++x) row[std::size_t(x)] = rest[std::size_t(L.index(x, y, z))];
      for (int x = 0, last = -1 - r; x < L.nx; ++x) {  // nearest set cell to the left
        if (row[std::size_t(x)]) last = x;
        if (x - last <= r) grown[std::size_t(L.index(x, y, z))] = 1;
      }
      for (int x = L.nx - 1, next = L.nx + r; x >= 0; --x) {  // and to the right
        if (row[std::size_t(x)]) next = x;
        if (next - x <= r) grown[std::size_t(L.index(x, y, z))] = 1;
      }
    }
    for (int x = 0; x < L.nx; ++x) {  // then along y, from the x-grown layer
      for (int y = 0; y < L.ny; ++y) row[std::size_t(y)] = grown[std::size_t(L.index(x, y, z))];
      for (int y = 0, last = -1 - r; y < L.ny; ++y) {
        if (row[std::size_t(y)]) last = y;
        if (y - last <= r) rest[std::size_t(L.index(x, y, z))] = 1;
      }
      for (int y = L.ny - 1, next = L.ny + r; y >= 0; --y) {
        if (row[std::size_t(y)]) next = y;
        if (next - y <= r) rest[std::size_t(L.index(x, y, z))] = 1;
      }
    }
  }
  for (std::size_t i = 0; i < L.size(); ++i)
    if (grid.cells[i] != Cell::Unknown) rest[i] = 0;
  return rest;
}

MapObstacles map_obstacles(const VoxelGrid& grid, const CollisionPolicy& policy, const MapObstacleOptions& options) {
  MapObstacles out;
  out.unknown_blocks_arm = policy.unknown_blocks_arm;
  const VoxelLattice& L = grid.lattice;
  if (L.size() == 0 || grid.cells.size() != L.size()) return out;
  std::vector<char> free(L.size(), 0), ignored(L.size(), 0);
  for (const auto& b : options.known_free) mark(L, b, free);
  for (const auto& b : options.ignore) mark(L, b, ignored);
  const std::vector<char> resting =
      options.rest_overhang >= 0 ? resting_unknown(grid, options.rest_overhang) : std::vector<char>{};
  std::vector<Vec3> occupied, unknown;
  for (std::size_t i = 0; i < L.size(); ++i) {
    const Cell c = grid.cells[i];
    if (c == Cell::Free || ignored[i] || free[i]) continue;
    const Vec3 p = L.center(std::int64_t(i));
    // Occupied blocks everything; unknown is tested as the gripper sees it.
    if (c == Cell::Occupied) {
      if (policy.blocks(c, p, BodyKind::ArmLink)) occupied.push_back(p);
    } else if ((resting.empty() || resting[i]) && policy.blocks(c, p, BodyKind::Gripper)) {
      unknown.push_back(p);
    }
  }
  out.occupied_cells = occupied.size();
  out.unknown_cells = unknown.size();
  if (!occupied.empty())
    out.objects.push_back({kOccupiedMapSpace, Pose::Identity(), CollisionShape::voxels(std::move(occupied), L.voxel)});
  if (!unknown.empty())
    out.objects.push_back({kUnknownMapSpace, Pose::Identity(), CollisionShape::voxels(std::move(unknown), L.voxel)});
  return out;
}

}  // namespace bcse::robot
